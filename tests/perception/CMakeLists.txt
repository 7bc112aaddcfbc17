mexi_add_test(perception_test
  SOURCES
    color_segmenter_test.cc
    ratio_template_test.cc
    face_detector_test.cc
    object_detectors_test.cc
    sound_test.cc
    perception_config_test.cc
    perception_test.cc
    bad_frames_test.cc
    perception_alloc_test.cc
  DEPS mexi_perception
  LABELS perception)
