mexi_add_library(mexi_perception
  SOURCES
    blazeface_detector.cc
    color_segmenter.cc
    face_detector.cc
    face_verifier.cc
    haar_face_detector.cc
    object_detectors.cc
    overlay.cc
    perception.cc
    percept_tracker.cc
    perception_config.cc
    photo_annotations.cc
    ratio_template.cc
    sound.cc
  DEPS mexi_common opencv_core opencv_imgproc opencv_imgcodecs opencv_objdetect opencv_video opencv_dnn yaml-cpp spdlog::spdlog)
