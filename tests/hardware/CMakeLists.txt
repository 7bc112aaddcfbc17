mexi_add_test(hardware_test
  SOURCES faulty_link_test.cc
          link_faults_test.cc
          maestro_protocol_test.cc
          maestro_session_test.cc
          mock_servo_bus_test.cc
          serial_faults_test.cc
          serial_servo_bus_test.cc
          servo_bus_test.cc
          servo_calibration_test.cc
          sim_servo_bus_test.cc
  NO_UNITY sim_servo_bus_test.cc
  DEPS mexi_hardware
  LABELS hardware)
