mexi_add_test(firmware_sim_test
  SOURCES command_parser_test.cc
          emulated_board_test.cc
          servo_firmware_test.cc
          virtual_uart_test.cc
  DEPS mexi_firmware
  LABELS firmware)
