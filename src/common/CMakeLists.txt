mexi_add_library(mexi_common
  SOURCES input_error.cc yaml_fields.cc
  DEPS fmt::fmt yaml-cpp)
