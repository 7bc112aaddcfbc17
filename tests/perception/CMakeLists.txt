mexi_add_test(perception_test
  SOURCES
    color_segmenter_test.cc
    ratio_template_test.cc
    face_detector_test.cc
    hog_face_detector_test.cc
    face_verifier_test.cc
    object_detectors_test.cc
    sound_test.cc
    perception_config_test.cc
    perception_test.cc
    bad_frames_test.cc
    perception_alloc_test.cc
    percept_tracker_test.cc
    photo_annotations_test.cc
    photo_test.cc
    face_finder_registry_test.cc
  NO_UNITY percept_tracker_test.cc
  DEPS mexi_perception
  LABELS perception)

# the tracks' flicker case on a rendered scene (runs `mexi`; docs/perception.md, "Tracks")
mexi_add_test(perception_scene_test
  SOURCES tracking_scene_test.cc
  DEPS nlohmann_json::nlohmann_json
  LABELS perception integration
  MEXI E2E)
