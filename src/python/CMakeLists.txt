# the Python module `mexi._mexi` (docs/python.md): pybind11 over RunScenario and the closed loop;
# the pure-Python part of the package is python/mexi/. Not in the sanitizer or fuzz builds, and
# skipped (with a note) where python3-dev or pybind11-dev is missing.
if(MEXI_SANITIZE OR MEXI_FUZZ)
  return()
endif()
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)  # Debian's, whose python3-dev and python3-numpy we use
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_Development.Module_FOUND OR NOT pybind11_FOUND)
  message(STATUS "mexi_python: skipped (needs python3-dev and pybind11-dev: tools/setup.sh build)")
  return()
endif()
# the interpreter the module is built for: the one tests/python runs pytest with
set(MEXI_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "the Python of the mexi module")
add_library(mexi_python MODULE module.cc twin.cc run_call.cc)
target_link_libraries(mexi_python PRIVATE mexi_run mexi_rig mexi_reports pybind11::module mexi_warnings)
pybind11_extension(mexi_python)
# build/python/mexi/_mexi.<abi>.so beside python/mexi/ (PYTHONPATH=build/python:python)
set_target_properties(mexi_python PROPERTIES OUTPUT_NAME _mexi LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/mexi
                                             CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(mexi_python PRIVATE "LINKER:--as-needed")
