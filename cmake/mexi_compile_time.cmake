# Compile time (docs/performance.md#ci-time-step-by-step), for the targets defined in src/
# (included after it). The test executables are unity builds (cmake/mexi_helpers.cmake).
option(MEXI_PCH "Precompile the heavy third-party headers of each library" ON)
option(MEXI_UNITY_MEXI "Build `mexi`'s subcommands as two unity sources" ON)

# Precompiled headers: the heavy third-party headers that most files of a library include,
# directly or through the project's own headers, parsed once per library instead of once per
# file. Libraries of one to three files gain nothing and have none; the firmware uses none; the
# fuzz build (two small libraries, clang) has none.
set(mexi_pch_std <algorithm> <filesystem> <map> <memory> <string> <vector>)
set(mexi_pch_yaml <yaml-cpp/yaml.h> <fmt/format.h>)
set(mexi_pch_log ${mexi_pch_yaml} <spdlog/spdlog.h>)
set(mexi_pch_cv <opencv2/core.hpp> <opencv2/imgproc.hpp>)
set(mexi_pch_sim <mujoco/mujoco.h> <Eigen/Core> <Eigen/Geometry>)
set(mexi_pch_mexi_common ${mexi_pch_yaml})
set(mexi_pch_mexi_hardware ${mexi_pch_log})
set(mexi_pch_mexi_behavior ${mexi_pch_log})
set(mexi_pch_mexi_speech ${mexi_pch_yaml})
set(mexi_pch_mexi_sim ${mexi_pch_log} ${mexi_pch_cv} ${mexi_pch_sim})
set(mexi_pch_mexi_perception ${mexi_pch_log} ${mexi_pch_cv})
set(mexi_pch_top ${mexi_pch_log} ${mexi_pch_cv} ${mexi_pch_sim} <nlohmann/json.hpp>)
foreach(target mexi_loop mexi_rig mexi_outputs mexi_run mexi_evaluation)
  set(mexi_pch_${target} ${mexi_pch_top})
endforeach()
if(MEXI_PCH AND NOT MEXI_FUZZ)
  foreach(target mexi_common mexi_hardware mexi_behavior mexi_speech mexi_sim mexi_perception mexi_loop mexi_rig
                 mexi_outputs mexi_run mexi_evaluation)
    if(TARGET ${target})
      target_precompile_headers(${target} PRIVATE ${mexi_pch_std} ${mexi_pch_${target}})
    endif()
  endforeach()
endif()

# `mexi`: each subcommand's file compiles CLI11 (header-only) and most of it anew (30-80 s a
# file, more than any library of the top floor); two groups of files share that. The groups keep apart the
# files whose file-local names clash (WriteReports: batch, run; Clock: bench, eval_perception);
# a file in no group (a new subcommand) compiles on its own.
set(mexi_unity_a main.cc commands/run_command.cc commands/firmware_command.cc
                 commands/perceive_command.cc commands/live_command.cc commands/bench_command.cc)
set(mexi_unity_b commands/batch_command.cc commands/eval_perception_command.cc
                 commands/gallery_command.cc)
if(MEXI_UNITY_MEXI AND TARGET mexi)
  set_target_properties(mexi PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  foreach(group a b)
    foreach(file ${mexi_unity_${group}})
      set_source_files_properties(${PROJECT_SOURCE_DIR}/src/cli/${file} TARGET_DIRECTORY mexi
                                  PROPERTIES UNITY_GROUP ${group})
    endforeach()
  endforeach()
endif()

# The libraries of over three files as unity sources of up to 8 files each, as the tests are:
# the heavy headers are parsed once per unity source, not once per file.
option(MEXI_UNITY_LIBS "Build the larger libraries as unity sources" ON)
if(MEXI_UNITY_LIBS AND NOT MEXI_FUZZ)
  foreach(target mexi_common mexi_hardware mexi_behavior mexi_speech mexi_sim mexi_perception mexi_loop mexi_rig
                 mexi_outputs mexi_run mexi_evaluation)
    if(TARGET ${target})
      set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
    endif()
  endforeach()
endif()
