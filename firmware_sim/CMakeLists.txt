# the Action Control firmware: depends on nothing in src/ (no MuJoCo, OpenCV, yaml)
add_library(mexi_firmware STATIC
  command_parser.cc
  emulated_board.cc
  firmware_config.cc
  servo_firmware.cc
  virtual_uart.cc)
target_include_directories(mexi_firmware PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mexi_firmware PRIVATE mexi_warnings)
# as on a controller: no exceptions, no RTTI
target_compile_options(mexi_firmware PRIVATE -fno-exceptions -fno-rtti)
