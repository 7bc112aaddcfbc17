mexi_add_library(mexi_sim
  SOURCES mujoco_world.cc gl_context.cc renderer.cc texture_mipmaps.cc scene_builder.cc ground_truth.cc
          media_io.cc png_file.cc
  DEPS mexi_common mexi_scenario mujoco::mujoco ${CMAKE_DL_LIBS} opencv_core opencv_imgproc PNG::PNG
       opencv_imgcodecs Eigen3::Eigen fmt::fmt spdlog::spdlog)

# OpenCV's image and video I/O, loaded at first use (sim/media_io.h): beside mexi, so that a
# process does not map its ~240 libraries at start-up
add_library(mexi_media_io MODULE media_io_plugin.cc)
target_include_directories(mexi_media_io PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(mexi_media_io PRIVATE opencv_core opencv_imgcodecs opencv_videoio mexi_warnings)
set_target_properties(mexi_media_io PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(mexi_sim PRIVATE MEXI_MEDIA_IO_PLUGIN="$<TARGET_FILE:mexi_media_io>")
# whatever links mexi_sim finds the plugin built
add_dependencies(mexi_sim mexi_media_io)
