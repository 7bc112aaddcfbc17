mexi_add_library(mexi_sim
  SOURCES mujoco_world.cc gl_context.cc renderer.cc scene_builder.cc ground_truth.cc
  DEPS mexi_common mexi_scenario mujoco::mujoco ${CMAKE_DL_LIBS} opencv_core opencv_imgproc
       opencv_imgcodecs Eigen3::Eigen fmt::fmt spdlog::spdlog)
