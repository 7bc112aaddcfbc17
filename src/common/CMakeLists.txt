mexi_add_library(mexi_common
  SOURCES input_error.cc
  DEPS fmt::fmt)
