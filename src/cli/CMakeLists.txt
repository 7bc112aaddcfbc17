# `mexi`: main.cc and one file per subcommand (commands/<name>_command.cc), each a thin
# parse -> call -> print over the libraries below it
file(GLOB MEXI_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*_command.cc)
add_executable(mexi main.cc ${MEXI_COMMANDS})
target_link_libraries(mexi PRIVATE mexi_run mexi_reports mexi_evaluation CLI11::CLI11 mexi_warnings)
# only the libraries mexi calls: OpenCV's imgcodecs and videoio, which the libraries' DEPS name
# for their tests, are the media plugin's (sim/media_io.h), loaded when first used
target_link_options(mexi PRIVATE "LINKER:--as-needed")
set_target_properties(mexi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
