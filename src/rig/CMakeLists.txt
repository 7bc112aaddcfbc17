# the assembly of a run: the configs loaded, the scene and the towers built, the seams chosen
mexi_add_library(mexi_rig
  SOURCES assembly.cc closed_loop.cc command_sources.cc eye_sources.cc run_config.cc servo_plants.cc
          speech_director.cc
  DEPS mexi_loop mexi_behavior mexi_emotion mexi_speech spdlog::spdlog)
target_compile_definitions(mexi_rig PRIVATE MEXI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
