# the trace file and the output folder
mexi_add_test(outputs_test
  SOURCES trace_test.cc output_folder_test.cc
  DEPS mexi_outputs)
