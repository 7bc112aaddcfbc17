mexi_add_library(mexi_common
  SOURCES helper_thread.cc input_error.cc whole_file.cc yaml_fields.cc yaml_keys.cc
  DEPS fmt::fmt yaml-cpp Threads::Threads)
