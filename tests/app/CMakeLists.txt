mexi_add_test(app_test
  SOURCES trace_test.cc expectations_test.cc runner_test.cc cli_test.cc batch_test.cc wall_clock_pacer_test.cc
          gallery_test.cc sound_test.cc report_test.cc output_folder_test.cc startup_test.cc
  NO_UNITY batch_test.cc
  DEPS mexi_app opencv_videoio nlohmann_json::nlohmann_json
  MEXI)

# the loop through fake seams, the tick record's signals (no files, no GL, no firmware)
mexi_add_test(loop_test
  SOURCES loop_test.cc
  DEPS mexi_app)

# how runs end: signals mid-run, MuJoCo warnings, the limit check (each runs `mexi`)
mexi_add_test(run_endings_test
  SOURCES run_endings_test.cc
  DEPS nlohmann_json::nlohmann_json opencv_videoio
  LABELS integration
  MEXI)

# the batch report rendered by headless Chromium from the file system, the JUnit file validated
# (label browser; skipped, 77, where chromium or xmllint is not installed)
add_test(NAME report.browser
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.sh $<TARGET_FILE:mexi> ${PROJECT_SOURCE_DIR})
set_tests_properties(report.browser PROPERTIES LABELS browser TIMEOUT 300 SKIP_RETURN_CODE 77)

# sound and mouth in step: the Speak behaviour's first mouth frame in the tick its sound starts
mexi_add_test(lip_sync_test
  SOURCES lip_sync_test.cc
  DEPS mexi_app nlohmann_json::nlohmann_json
  LABELS speech)

# input faults through `mexi`: devices, a FIFO, a 50 MB file, caps, bad numbers, one line per
# error (docs/reliability.md#input-faults-and-what-each-does); the timeout ends a run that hangs
mexi_add_test(input_faults_test
  SOURCES input_faults_test.cc
  DEPS fmt::fmt
  TIMEOUT 60
  MEXI)

# faults a run must not hide (issue 16): a full disk (RLIMIT_FSIZE), failed starts, stale
# outputs, a servo controller killed mid-run over a real pty (real time: alone on the machine)
mexi_add_test(run_faults_test
  SOURCES run_faults_test.cc
  DEPS nlohmann_json::nlohmann_json opencv_videoio opencv_imgproc
  LABELS integration
  RUN_SERIAL
  MEXI)
