mexi_add_library(mexi_hardware
  SOURCES faulty_link.cc
          link_faults.cc
          maestro_protocol.cc
          maestro_session.cc
          mock_servo_bus.cc
          pty_firmware_server.cc
          serial_port.cc
          serial_servo_bus.cc
          servo_bus.cc
          servo_calibration.cc
          sim_servo_bus.cc
  DEPS mexi_common mexi_firmware yaml-cpp spdlog::spdlog Threads::Threads)
