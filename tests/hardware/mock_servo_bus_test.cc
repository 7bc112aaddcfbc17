#include "hardware/mock_servo_bus.h"

#include <gtest/gtest.h>

#include "hardware/test_calibration.h"

namespace mexi {
namespace {

GTEST_TEST(MockServoBusTest, MirrorsCommandsIntoStates) {
  MockServoBus dut(test::MexiCalibration());
  ASSERT_EQ(dut.Configure(), BusStatus::kOk);
  ASSERT_EQ(dut.Activate(0.0), BusStatus::kOk);
  ServoCommands cmd;
  cmd.target_rad[Index(Servo::kNeckPan)] = 0.2;
  cmd.target_rad[Index(Servo::kNeckTilt)] = 1.0;  // beyond 1700 us: clamped
  cmd.led_level[4] = 77;
  ASSERT_EQ(dut.Write(0.04, cmd), BusStatus::kOk);
  ServoStates states;
  ASSERT_EQ(dut.Read(0.04, &states), BusStatus::kOk);
  EXPECT_NEAR(states.position_rad[Index(Servo::kNeckPan)], 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(states.pulse_us[Index(Servo::kNeckPan)], 1600.0);
  EXPECT_NEAR(states.position_rad[Index(Servo::kNeckTilt)], 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(states.pulse_us[Index(Servo::kEyeLeftPan)], 1500.0);
  EXPECT_EQ(states.led_level[4], 77);
  EXPECT_EQ(dut.write_count(), 1);
}

}  // namespace
}  // namespace mexi
