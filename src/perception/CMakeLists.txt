# the perception pipeline; faces/ holds the face detectors, each a FaceFinder (faces/face_finder.h)
mexi_add_library(mexi_perception
  SOURCES
    color_segmenter.cc
    object_detectors.cc
    overlay.cc
    percept_tracker.cc
    perception.cc
    perception_config.cc
    photo_annotations.cc
    sound.cc
    # the face detectors
    faces/blazeface_detector.cc
    faces/blazeface_finder.cc
    faces/face_finder.cc
    faces/face_finder_registry.cc
    faces/face_judge.cc
    faces/face_verifier.cc
    faces/haar_face_detector.cc
    faces/hog_face_detector.cc
    faces/ratio_template.cc
    faces/ratio_template_finder.cc
    faces/skin_haar_finder.cc
    faces/skin_hog_finder.cc
    faces/skin_search_finder.cc
    faces/verified_face_finder.cc
  DEPS mexi_common opencv_core opencv_imgproc opencv_imgcodecs opencv_objdetect opencv_video opencv_dnn yaml-cpp spdlog::spdlog)
# dlib stays inside faces/hog_face_detector.cc: its headers are heavy and nothing else sees them
target_link_libraries(mexi_perception PRIVATE dlib::dlib)
set_source_files_properties(faces/hog_face_detector.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON SKIP_PRECOMPILE_HEADERS ON)
if(MEXI_SANITIZE)
  # dlib's detector is header templates compiled here; like OpenCV's code it is a library's,
  # and instrumented at -O1 it made the photographs' test 8x slower (docs/reliability.md)
  set_source_files_properties(faces/hog_face_detector.cc PROPERTIES COMPILE_OPTIONS "-O2;-fno-sanitize=all")
endif()
