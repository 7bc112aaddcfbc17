# a real single-node Slurm runs the job array of docs/batch.md (tools/sweep.sbatch) and matches
# `mexi batch` on one machine; skipped (77) where Slurm or munge is not installed
add_test(NAME cluster.slurm_array
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_array_test.sh $<TARGET_FILE:mexi> ${PROJECT_SOURCE_DIR})
set_tests_properties(cluster.slurm_array PROPERTIES LABELS cluster TIMEOUT 300 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
