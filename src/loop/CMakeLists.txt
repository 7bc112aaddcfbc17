# the loop of one run and what it passes around: the seams, the tick record, the observer and
# gate interfaces, the scene world, the loop's clocks
mexi_add_library(mexi_loop
  SOURCES loop.cc scene_world.cc startup_timer.cc tick_record.cc wall_clock_pacer.cc
  DEPS mexi_common mexi_scenario mexi_sim mexi_hardware mexi_perception nlohmann_json::nlohmann_json)
