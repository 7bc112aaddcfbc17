# the Python package's tests (pytest, label python; docs/python.md): one ctest test per file,
# run by the interpreter the module was built for, with the package on PYTHONPATH; each is
# skipped (exit 77) where pytest is missing, and none is defined without the module
if(NOT TARGET mexi_python)
  return()
endif()
file(GLOB MEXI_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file ${MEXI_PYTHON_TESTS})
  get_filename_component(name ${test_file} NAME_WE)
  string(REGEX REPLACE "^test_" "" name ${name})
  add_test(NAME python.${name} COMMAND ${MEXI_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.py ${test_file}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.${name} PROPERTIES
    LABELS python SKIP_RETURN_CODE 77 TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python:${PROJECT_SOURCE_DIR}/python;MEXI_BINARY=$<TARGET_FILE:mexi>;PYTHONDONTWRITEBYTECODE=1")
endforeach()
