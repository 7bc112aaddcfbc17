mexi_add_test(app_test
  SOURCES trace_test.cc expectations_test.cc runner_test.cc cli_test.cc batch_test.cc wall_clock_pacer_test.cc
  DEPS mexi_app opencv_videoio nlohmann_json::nlohmann_json)
add_dependencies(app_test mexi)
