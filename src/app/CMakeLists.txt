mexi_add_library(mexi_app
  SOURCES
    # the assembly, the loop and its seams
    assembly.cc closed_loop.cc command_sources.cc eye_sources.cc loop.cc scene_world.cc servo_plants.cc tick_record.cc
    # the observers of a run and its end
    image_file.cc live_view.cc output_folder.cc plot.cc run_monitors.cc run_summary.cc run_video.cc state_panel.cc trace.cc trace_recorder.cc
    video_recorder.cc expectations.cc
    # the reports read back from a run's folder: JUnit XML, HTML
    run_report.cc junit_xml.cc html_report.cc
    # the rest
    batch.cc perception_eval.cc photo_eval.cc run_config.cc runner.cc speech_director.cc startup_timer.cc stop_signals.cc
    wall_clock_pacer.cc
  DEPS mexi_common mexi_scenario mexi_sim mexi_perception mexi_behavior mexi_emotion mexi_hardware mexi_speech mexi_viewer
       opencv_videoio nlohmann_json::nlohmann_json fmt::fmt spdlog::spdlog)
target_compile_definitions(mexi_app PRIVATE MEXI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

file(GLOB MEXI_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*_command.cc)
add_executable(mexi main.cc ${MEXI_COMMANDS})
target_link_libraries(mexi PRIVATE mexi_app CLI11::CLI11 mexi_warnings)
# only the libraries mexi calls: OpenCV's imgcodecs and videoio, which the libraries' DEPS name
# for their tests, are the media plugin's (sim/media_io.h), loaded when first used
target_link_options(mexi PRIVATE "LINKER:--as-needed")
set_target_properties(mexi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
