mexi_add_test(scenario_test
  SOURCES scenario_test.cc expectation_test.cc scenario_caps_test.cc
  NO_UNITY scenario_caps_test.cc
  DEPS mexi_scenario)
