mexi_add_test(perception_test
  SOURCES
    color_segmenter_test.cc
    ratio_template_test.cc
    face_detector_test.cc
  DEPS mexi_perception)
