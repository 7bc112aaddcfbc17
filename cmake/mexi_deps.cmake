# every dependency comes from a Debian 12 package and is found the CMake way
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)

# MuJoCo 2.2.2 (libmujoco-dev); its config needs libqhull-dev for an include path
find_package(mujoco 2.2.2 REQUIRED CONFIG)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs videoio objdetect video dnn)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG 1.6 REQUIRED)
find_package(glfw3 3.3 QUIET)

if(MEXI_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(MEXI_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
