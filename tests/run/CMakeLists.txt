# runs of whole scenarios: the runner, the expectations, batches, the start-up's stages
mexi_add_test(run_test
  SOURCES expectations_test.cc runner_test.cc batch_test.cc startup_test.cc
  NO_UNITY batch_test.cc
  DEPS mexi_run opencv_videoio nlohmann_json::nlohmann_json
  MEXI)

# how runs end: signals mid-run, MuJoCo warnings, the limit check (each runs `mexi`)
mexi_add_test(run_endings_test
  SOURCES run_endings_test.cc
  DEPS nlohmann_json::nlohmann_json opencv_videoio
  LABELS integration
  MEXI)

# sound and mouth in step: the Speak behaviour's first mouth frame in the tick its sound starts
mexi_add_test(lip_sync_test
  SOURCES lip_sync_test.cc
  DEPS mexi_run nlohmann_json::nlohmann_json
  LABELS speech)

# faults a run must not hide: a full disk (RLIMIT_FSIZE), failed starts, stale outputs, a servo
# controller killed mid-run over a real pty (real time: alone on the machine)
mexi_add_test(run_faults_test
  SOURCES run_faults_test.cc
  DEPS nlohmann_json::nlohmann_json opencv_videoio opencv_imgproc
  LABELS integration
  RUN_SERIAL
  MEXI)

# a write that fails with ENOSPC, injected from outside `mexi` (LD_PRELOAD) into whichever writer
# opens a file of the name the test gives (tests/test_utils/fail_writes_shim.cc)
add_library(mexi_fail_writes SHARED ${PROJECT_SOURCE_DIR}/tests/test_utils/fail_writes_shim.cc)
target_link_libraries(mexi_fail_writes PRIVATE ${CMAKE_DL_LIBS})
# loaded before an ASan build's runtime (the tests set verify_asan_link_order=0): no sanitizer of its own
target_compile_options(mexi_fail_writes PRIVATE -fno-sanitize=all)
target_link_options(mexi_fail_writes PRIVATE -fno-sanitize=all)
set_target_properties(mexi_fail_writes PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# a run's folder holds one run: SIGKILL at every point of a run, two writers into one folder,
# a write failure in every writer (each runs `mexi`)
mexi_add_test(run_folder_test
  SOURCES run_folder_test.cc write_failures_test.cc
  NO_UNITY run_folder_test.cc write_failures_test.cc
  DEPS nlohmann_json::nlohmann_json opencv_videoio opencv_imgproc
  LABELS integration
  MEXI)
if(TARGET run_folder_test)
  add_dependencies(run_folder_test mexi_fail_writes)
  target_compile_definitions(run_folder_test PRIVATE MEXI_FAIL_WRITES_SHIM="$<TARGET_FILE:mexi_fail_writes>")
endif()
