mexi_add_test(app_test
  SOURCES trace_test.cc expectations_test.cc runner_test.cc cli_test.cc batch_test.cc wall_clock_pacer_test.cc
          gallery_test.cc sound_test.cc
  DEPS mexi_app opencv_videoio nlohmann_json::nlohmann_json)
add_dependencies(app_test mexi)

# the loop through fake seams, the tick record's signals (no files, no GL, no firmware)
mexi_add_test(loop_test
  SOURCES loop_test.cc
  DEPS mexi_app)

# how runs end: signals mid-run, MuJoCo warnings, the limit check (each runs `mexi`)
mexi_add_test(run_endings_test
  SOURCES run_endings_test.cc
  DEPS nlohmann_json::nlohmann_json opencv_videoio
  LABELS integration)
add_dependencies(run_endings_test mexi)
