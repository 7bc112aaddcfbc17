mexi_add_test(sim_test
  SOURCES model_test.cc renderer_test.cc texture_mipmaps_test.cc png_file_test.cc
  DEPS mexi_sim yaml-cpp)
