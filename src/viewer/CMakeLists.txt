# the live viewer: GLFW window + MuJoCo rendering; only `--viewer` runs link it into play
if(NOT TARGET glfw)
  find_package(glfw3 3.3 REQUIRED)
endif()

mexi_add_library(mexi_viewer
  SOURCES viewer.cc
  DEPS mexi_common mexi_sim glfw mujoco::mujoco opencv_core opencv_imgproc)
