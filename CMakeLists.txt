cmake_minimum_required(VERSION 3.25)
project(mexi_twin VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# the Python module (src/python) is a shared object that links the project's static libraries
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(MEXI_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MEXI_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" ON)
option(MEXI_SKIP_INCOMPLETE_TESTS "Skip test targets whose sources are missing (developer builds only)" OFF)
option(MEXI_FUZZ "Build only the libFuzzer targets and what they need (clang; preset fuzz)" OFF)

include(cmake/mexi_deps.cmake)
include(cmake/mexi_helpers.cmake)

# firmware first: it depends on nothing in src/
add_subdirectory(firmware_sim)
if(MEXI_FUZZ)
  # the fuzz build (docs/reliability.md): only the loaders and the firmware, no MuJoCo or GL
  foreach(dir common scenario hardware)
    add_subdirectory(src/${dir})
  endforeach()
  include(cmake/mexi_compile_time.cmake)
  enable_testing()
  add_subdirectory(tests/fuzz)
else()
  add_subdirectory(src)
  include(cmake/mexi_compile_time.cmake)

  if(MEXI_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
  endif()
  if(MEXI_BUILD_BENCH)
    add_subdirectory(bench)
  endif()
endif()
