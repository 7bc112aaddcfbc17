# Fuzz targets (docs/reliability.md). With MEXI_FUZZ=ON (clang, preset `fuzz`) each is a
# libFuzzer binary and a ctest `fuzz.<target>` (label fuzz) fuzzes it for MEXI_FUZZ_SECONDS.
# In every other build each target is linked to replay_main.cc instead and a ctest
# `fuzz_replay.<target>` (label regression) runs its seed corpus and regression inputs once.
set(MEXI_FUZZ_SECONDS 30 CACHE STRING "seconds each fuzz target runs under ctest -L fuzz")

set(fuzz_scenario_deps mexi_scenario)
# scenario inputs may grow to 64 KiB (long lists of actors, keyframes, expectations; the seeds
# long_*.yaml are 10-42 KB); every seed must stay under it (test fuzz_corpus.scenario_size)
set(fuzz_scenario_max_len 65536)
set(fuzz_firmware_deps mexi_firmware)
set(fuzz_calibration_deps mexi_hardware)

foreach(target scenario firmware calibration)
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
  set(dict ${CMAKE_CURRENT_SOURCE_DIR}/${target}.dict)
  if(NOT EXISTS ${dict})
    set(dict "")
  endif()
  if(NOT EXISTS ${regressions})
    set(regressions "")
  endif()
  if(MEXI_FUZZ)
    add_executable(fuzz_${target} ${target}_fuzz.cc)
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${target} PRIVATE ${fuzz_${target}_deps} mexi_warnings)
    add_test(NAME fuzz.${target}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:fuzz_${target}> ${MEXI_FUZZ_SECONDS}
                     ${corpus} "${regressions}" ${CMAKE_CURRENT_BINARY_DIR}/artifacts/${target} "${dict}" "${fuzz_${target}_max_len}")
    math(EXPR fuzz_timeout "${MEXI_FUZZ_SECONDS} + 120")
    set_tests_properties(fuzz.${target} PROPERTIES LABELS fuzz TIMEOUT ${fuzz_timeout})
  else()
    add_executable(fuzz_${target}_replay ${target}_fuzz.cc replay_main.cc)
    target_link_libraries(fuzz_${target}_replay PRIVATE ${fuzz_${target}_deps} mexi_warnings)
    mexi_keep_libraries_loaded(fuzz_${target}_replay)
    add_test(NAME fuzz_replay.${target} COMMAND fuzz_${target}_replay ${corpus} ${regressions})
    set_tests_properties(fuzz_replay.${target} PROPERTIES LABELS regression TIMEOUT 120)
  endif()
endforeach()

# the seeds stay under the scenario target's -max_len (a longer one would be cut, not fuzzed)
add_test(NAME fuzz_corpus.scenario_size
         COMMAND sh -c "big=$(find '${CMAKE_CURRENT_SOURCE_DIR}/corpus/scenario' -type f -size +${fuzz_scenario_max_len}c); [ -z \"$big\" ] || { echo \"over ${fuzz_scenario_max_len} bytes: $big\"; exit 1; }")
set_tests_properties(fuzz_corpus.scenario_size PROPERTIES LABELS regression)
