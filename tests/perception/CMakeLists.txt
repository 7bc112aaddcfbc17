mexi_add_test(perception_test
  SOURCES
    color_segmenter_test.cc
  DEPS mexi_perception)
