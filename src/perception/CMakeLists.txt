mexi_add_library(mexi_perception
  SOURCES
    blazeface_detector.cc
    blazeface_finder.cc
    color_segmenter.cc
    face_finder.cc
    face_finder_registry.cc
    face_judge.cc
    face_verifier.cc
    haar_face_detector.cc
    hog_face_detector.cc
    object_detectors.cc
    overlay.cc
    perception.cc
    percept_tracker.cc
    perception_config.cc
    photo_annotations.cc
    ratio_template.cc
    ratio_template_finder.cc
    skin_haar_finder.cc
    skin_hog_finder.cc
    skin_search_finder.cc
    sound.cc
    verified_face_finder.cc
  DEPS mexi_common opencv_core opencv_imgproc opencv_imgcodecs opencv_objdetect opencv_video opencv_dnn yaml-cpp spdlog::spdlog)
# dlib stays inside hog_face_detector.cc: its headers are heavy and nothing else sees them
target_link_libraries(mexi_perception PRIVATE dlib::dlib)
set_source_files_properties(hog_face_detector.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON SKIP_PRECOMPILE_HEADERS ON)
if(MEXI_SANITIZE)
  # dlib's detector is header templates compiled here; like OpenCV's code it is a library's,
  # and instrumented at -O1 it made the photographs' test 8x slower (docs/reliability.md)
  set_source_files_properties(hog_face_detector.cc PROPERTIES COMPILE_OPTIONS "-O2;-fno-sanitize=all")
endif()
