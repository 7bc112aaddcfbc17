mexi_add_test(common_test
  SOURCES yaml_fields_test.cc yaml_keys_test.cc helper_thread_test.cc input_error_test.cc
  DEPS mexi_common)
