# the libraries' order (docs/architecture.md, "Libraries"): every include and every library's
# DEPS follow the table, and the reports reach neither MuJoCo nor OpenCV
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layering.includes_follow_the_table
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR})
# the check fails on an include against the order (the reports including the renderer, the
# loop including the rig) and names the file
add_test(NAME layering.a_wrong_include_fails
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR}
                 --inject src/reports/run_report.cc:sim/renderer.h --inject src/loop/loop.cc:rig/assembly.h)
set_tests_properties(layering.a_wrong_include_fails PROPERTIES
  PASS_REGULAR_EXPRESSION "src/loop/loop.cc:[0-9]+: includes rig/assembly.h.*src/reports/run_report.cc:[0-9]+: includes sim/renderer.h")

# the layout: every C++ file as .clang-format says (skipped, 77, without clang-format)
add_test(NAME style.clang_format COMMAND ${PROJECT_SOURCE_DIR}/tools/check_format.sh)
set_tests_properties(style.clang_format PROPERTIES SKIP_RETURN_CODE 77)
