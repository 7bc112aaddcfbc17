#include "hardware/sim_servo_bus.h"

#include <gtest/gtest.h>

#include "hardware/test_calibration.h"

namespace mexi {
namespace {

constexpr std::size_t kPan = Index(Servo::kNeckPan);

class SimServoBusTest : public testing::Test {
 protected:
  SimServoBusTest() : dut_(test::MexiCalibration(), ServoBusOptions{}) {
    EXPECT_EQ(dut_.Configure(), BusStatus::kOk);
    EXPECT_EQ(dut_.Activate(0.0), BusStatus::kOk);
  }
  SimServoBus dut_;
  ServoCommands cmd_{};
  ServoStates states_{};
};

TEST_F(SimServoBusTest, CommandsReachThePwmFrameAfterWireTime) {
  cmd_.target_rad[kPan] = 0.2;  // 1600 us, unlimited speed
  ASSERT_EQ(dut_.Write(0.0, cmd_), BusStatus::kOk);
  // 15 speeds (60 bytes), then 15 targets (33 bytes): they act when byte 93 has
  // landed, 93 * 10 / 115200 s = 8072.9 us later
  dut_.Advance(0.008072);
  EXPECT_EQ(dut_.firmware().target_qus(0), 6000);
  dut_.Advance(0.008073);
  EXPECT_EQ(dut_.firmware().target_qus(0), 6400);
  dut_.Advance(0.019);
  EXPECT_EQ(dut_.frame_index(), 0u);
  EXPECT_DOUBLE_EQ(dut_.pulse_us(kPan), 1500.0);
  dut_.Advance(0.020);
  EXPECT_EQ(dut_.frame_index(), 1u);
  EXPECT_DOUBLE_EQ(dut_.pulse_us(kPan), 1600.0);
  EXPECT_NEAR(test::MexiCalibration().AngleFromPulseUs(kPan, dut_.pulse_us(kPan)), 0.2, 1e-12);
}

TEST_F(SimServoBusTest, FullUpdateTakesWireTimeAt115200) {
  ASSERT_EQ(dut_.Write(0.0, cmd_), BusStatus::kOk);
  dut_.Advance(0.1);
  // only targets now: one 33-byte Set Multiple Targets, the last channel lands at +2865 us
  cmd_.target_rad[Index(Servo::kMouthLowerRight)] = -0.1;
  ASSERT_EQ(dut_.Write(0.1, cmd_), BusStatus::kOk);
  dut_.Advance(0.102864);
  EXPECT_EQ(dut_.firmware().target_qus(14), 6000);
  dut_.Advance(0.102865);
  EXPECT_EQ(dut_.firmware().target_qus(14), 6200);  // direction -1: -0.1 rad = +50 us
}

TEST_F(SimServoBusTest, SpeedFromVelocityAndPipelinedReadBack) {
  cmd_.target_rad[kPan] = 0.2;
  cmd_.velocity_rad_s[kPan] = 1.0;  // 200 ms for 0.2 rad
  double t = 0.0;
  for (int tick = 0; tick < 10; ++tick, t += 0.04) {
    ASSERT_EQ(dut_.Read(t, &states_), BusStatus::kOk);
    ASSERT_EQ(dut_.Write(t, cmd_), BusStatus::kOk);
  }
  // t = 0.4: the reply to the queries sent at 0.36 s; the pan servo has arrived
  ASSERT_EQ(dut_.Read(0.4, &states_), BusStatus::kOk);
  EXPECT_NEAR(states_.position_rad[kPan], 0.2, 1e-9);
  EXPECT_DOUBLE_EQ(states_.pulse_us[kPan], 1600.0);
  // mid-way: speed 20 qus per 10 ms from the moment the first command landed (~9 ms)
  SimServoBus other(test::MexiCalibration(), ServoBusOptions{});
  other.Configure();
  other.Activate(0.0);
  other.Write(0.0, cmd_);
  other.Read(0.1, &states_);   // queries leave at 0.1 s
  other.Read(0.14, &states_);  // their answers: the position at about 0.1 s + 2.6 ms
  const double expected = (0.1026 - 0.0091) * 1.0;
  EXPECT_NEAR(states_.position_rad[kPan], expected, 0.002);
}

TEST_F(SimServoBusTest, EndToEndWithinOneFramePlusWireTime) {
  // a 25 Hz loop (read, decide, write); at t = 0.2 s the host decides on a new target
  for (double t = 0.0; t < 0.2; t += 0.04) {
    dut_.Read(t, &states_);
    dut_.Write(t, cmd_);
  }
  const double decided = 0.2;
  dut_.Read(decided, &states_);  // 30 query bytes go first
  cmd_.target_rad[kPan] = 0.1;
  dut_.Write(decided, cmd_);  // then 33 target bytes
  const double wire_s = (30 + 33) * 10.0 / 115200.0;
  double moved_at = -1.0;
  for (double t = decided; t < decided + 0.1; t += 0.0005) {
    dut_.Advance(t);
    if (dut_.pulse_us(kPan) != 1500.0) {
      moved_at = t;
      break;
    }
  }
  ASSERT_GT(moved_at, 0.0);
  // the pulse changes with the first 20 ms frame after the command landed
  EXPECT_LE(moved_at - decided, 0.020 + wire_s + 0.001);
  EXPECT_DOUBLE_EQ(dut_.pulse_us(kPan), 1550.0);
}

TEST_F(SimServoBusTest, LedLevelsTravelAsSevenBits) {
  cmd_.led_level = {0, 255, 128, 64, 1, 2, 200, 255};
  ASSERT_EQ(dut_.Write(0.0, cmd_), BusStatus::kOk);
  dut_.Advance(0.02);
  const LedLevels expected = {0, 255, 129, 64, 0, 2, 201, 255};
  EXPECT_EQ(dut_.led_levels(), expected);
  dut_.Read(0.02, &states_);
  EXPECT_EQ(states_.led_level, expected);
}

TEST_F(SimServoBusTest, CoupledLimitHoldsTheLips) {
  // the lower left lip corner may not rise more than 0.15 rad above the upper one
  cmd_.target_rad[Index(Servo::kMouthLowerLeft)] = 0.3;
  ASSERT_EQ(dut_.Write(0.0, cmd_), BusStatus::kOk);
  dut_.Advance(0.1);
  EXPECT_DOUBLE_EQ(dut_.pulse_us(Index(Servo::kMouthLowerLeft)), 1575.0);
  // the right side mirrors it (direction -1 on both)
  cmd_.target_rad[Index(Servo::kMouthLowerRight)] = 0.3;
  cmd_.target_rad[Index(Servo::kMouthUpperRight)] = 0.1;
  ASSERT_EQ(dut_.Write(0.1, cmd_), BusStatus::kOk);
  dut_.Advance(0.2);
  const auto& cal = test::MexiCalibration();
  const double upper =
      cal.AngleFromPulseUs(Index(Servo::kMouthUpperRight), dut_.pulse_us(Index(Servo::kMouthUpperRight)));
  const double lower =
      cal.AngleFromPulseUs(Index(Servo::kMouthLowerRight), dut_.pulse_us(Index(Servo::kMouthLowerRight)));
  EXPECT_NEAR(upper, 0.1, 1e-12);
  EXPECT_NEAR(lower - upper, 0.15, 1e-12);
}

TEST_F(SimServoBusTest, SilenceTripsTheWatchdog) {
  cmd_.target_rad[kPan] = 0.4;
  ASSERT_EQ(dut_.Write(0.0, cmd_), BusStatus::kOk);
  dut_.Advance(0.4);
  EXPECT_FALSE(dut_.firmware().watchdog_tripped());
  EXPECT_DOUBLE_EQ(dut_.pulse_us(kPan), 1700.0);
  dut_.Advance(0.6);  // the last byte landed at 9 ms: 500 ms later the servos go home
  EXPECT_TRUE(dut_.firmware().watchdog_tripped());
  dut_.Advance(2.0);
  EXPECT_DOUBLE_EQ(dut_.pulse_us(kPan), 1500.0);
}

}  // namespace
}  // namespace mexi
