mexi_add_library(mexi_scenario
  SOURCES scenario.cc expectation.cc
  DEPS mexi_common Eigen3::Eigen yaml-cpp fmt::fmt)
