mexi_add_library(mexi_app
  SOURCES trace.cc expectations.cc plot.cc video_recorder.cc run_config.cc closed_loop.cc perception_eval.cc speech_director.cc wall_clock_pacer.cc stop_signals.cc live_view.cc runner.cc batch.cc
          run_report.cc junit_xml.cc html_report.cc
  DEPS mexi_common mexi_scenario mexi_sim mexi_perception mexi_behavior mexi_emotion mexi_hardware mexi_speech mexi_viewer
       opencv_videoio nlohmann_json::nlohmann_json fmt::fmt spdlog::spdlog)
target_compile_definitions(mexi_app PRIVATE MEXI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

file(GLOB MEXI_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*_command.cc)
add_executable(mexi main.cc ${MEXI_COMMANDS})
target_link_libraries(mexi PRIVATE mexi_app CLI11::CLI11 mexi_warnings)
set_target_properties(mexi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
