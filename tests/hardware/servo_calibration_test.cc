#include "hardware/servo_calibration.h"

#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "common/bad_number_cases.h"
#include "common/input_error.h"
#include "hardware/test_calibration.h"

namespace mexi {
namespace {

GTEST_TEST(ServoCalibrationTest, LoadsServosYaml) {
  const ServoCalibration& dut = test::MexiCalibration();
  EXPECT_DOUBLE_EQ(dut.rad_per_us(), 0.002);
  const auto& tilt = dut.servo(Index(Servo::kNeckTilt));
  EXPECT_EQ(tilt.name, "neck_tilt");
  EXPECT_EQ(tilt.channel, 1);
  EXPECT_DOUBLE_EQ(tilt.min_us, 1300);
  EXPECT_DOUBLE_EQ(tilt.max_us, 1700);
  EXPECT_EQ(dut.servo(Index(Servo::kEyeRightTilt)).direction, -1);
  ASSERT_EQ(dut.coupled_limits().size(), 2u);
  EXPECT_EQ(dut.coupled_limits()[0].upper, Index(Servo::kMouthUpperLeft));
  EXPECT_EQ(dut.coupled_limits()[0].lower, Index(Servo::kMouthLowerLeft));
}

GTEST_TEST(ServoCalibrationTest, AnglePulseRoundTrip) {
  const ServoCalibration& dut = test::MexiCalibration();
  for (std::size_t s = 0; s < kServoCount; ++s) {
    for (double angle : {-0.3, -0.1, 0.0, 0.05, 0.25}) {
      EXPECT_NEAR(dut.AngleFromPulseUs(s, dut.PulseUsFromAngle(s, angle)), angle, 1e-12);
      EXPECT_NEAR(dut.AngleFromQus(s, dut.TargetQusFromAngle(s, angle)), angle, 0.002 / 8);
    }
  }
  // 0.1 rad = 50 us; direction -1 turns it round
  EXPECT_DOUBLE_EQ(dut.PulseUsFromAngle(Index(Servo::kNeckPan), 0.1), 1550.0);
  EXPECT_DOUBLE_EQ(dut.PulseUsFromAngle(Index(Servo::kEarRightTurn), 0.1), 1450.0);
  EXPECT_EQ(dut.TargetQusFromAngle(Index(Servo::kNeckPan), 0.1), 6200);
  // clamped: neck_tilt ends at 1700 us
  EXPECT_EQ(dut.TargetQusFromAngle(Index(Servo::kNeckTilt), 1.0), 6800);
  EXPECT_EQ(dut.AngleFromQus(0, 0), 0.0);
}

GTEST_TEST(ServoCalibrationTest, VelocityToMaestroSpeed) {
  const ServoCalibration& dut = test::MexiCalibration();
  // 1 rad/s = 500 us/s = 5 us per 10 ms = 20 qus per 10 ms
  EXPECT_EQ(dut.SpeedFromVelocity(1.0), 20);
  EXPECT_EQ(dut.SpeedFromVelocity(-1.0), 20);
  EXPECT_EQ(dut.SpeedFromVelocity(0.0), 0);    // unlimited
  EXPECT_EQ(dut.SpeedFromVelocity(0.001), 1);  // slow, but not unlimited
  EXPECT_EQ(dut.SpeedFromVelocity(1e9), 16383);
  EXPECT_DOUBLE_EQ(dut.VelocityFromSpeed(20), 1.0);
}

GTEST_TEST(ServoCalibrationTest, FirmwareConfigInPulseSpace) {
  FirmwareOptions options;
  options.watchdog_timeout_s = 0.25;
  options.home_speed_rad_s = 0.5;
  const fw::FirmwareConfig c = test::MexiCalibration().ToFirmwareConfig(options);
  EXPECT_EQ(fw::ValidateConfig(c), fw::ConfigStatus::kOk);
  EXPECT_EQ(c.channel_count, 15);
  EXPECT_EQ(c.channels[1].min_qus, 5200);
  EXPECT_EQ(c.channels[1].max_qus, 6800);
  EXPECT_EQ(c.channels[1].home_qus, 6000);
  EXPECT_EQ(c.watchdog_timeout_us, 250000u);
  EXPECT_EQ(c.home_speed, 10);
  ASSERT_EQ(c.coupled_limit_count, 2);
  // left: both +1: (p13 - h) - (p11 - h) <= 4 * 0.15 / 0.002 = 300 qus
  EXPECT_EQ(c.coupled_limits[0].ch_a, 13);
  EXPECT_EQ(c.coupled_limits[0].sign_a, 1);
  EXPECT_EQ(c.coupled_limits[0].ch_b, 11);
  EXPECT_EQ(c.coupled_limits[0].sign_b, -1);
  EXPECT_EQ(c.coupled_limits[0].max_sum_qus, 300);
  // right: both -1: -(p14 - h) + (p12 - h) <= 300
  EXPECT_EQ(c.coupled_limits[1].ch_a, 14);
  EXPECT_EQ(c.coupled_limits[1].sign_a, -1);
  EXPECT_EQ(c.coupled_limits[1].ch_b, 12);
  EXPECT_EQ(c.coupled_limits[1].sign_b, 1);
}

// servos.yaml with one line replaced
std::string WithLine(int line_1based, const std::string& replacement) {
  std::string text;
  {
    std::ifstream in(test::ServosYamlPath());
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      text += (n == line_1based ? replacement : line) + "\n";
    }
  }
  return text;
}

int LineOf(const std::string& needle) {
  std::ifstream in(test::ServosYamlPath());
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.find(needle) != std::string::npos) return n;
  }
  return -1;
}

void ExpectInputError(const std::string& yaml, int line, const std::string& what) {
  try {
    ServoCalibration::LoadString(yaml, "servos.yaml");
    ADD_FAILURE() << "no error for: " << what;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "servos.yaml");
    if (line >= 0) {
      EXPECT_EQ(e.line(), line) << e.what();
    } else {
      EXPECT_GE(e.line(), -line) << e.what();  // at or after the broken line
      EXPECT_LE(e.line(), -line + 2) << e.what();
    }
    EXPECT_NE(e.message().find(what), std::string::npos) << e.what();
  }
}

GTEST_TEST(ServoCalibrationTest, BadInputNamesTheLine) {
  const int tilt = LineOf("name: neck_tilt,");
  ASSERT_GT(tilt, 0);
  ExpectInputError(WithLine(tilt,
                            "  - {name: neck_tilt, channel: 1, min_us: 1800, max_us: 1700, home_us: 1500, "
                            "direction: 1}"),
                   tilt, "min_us <= home_us <= max_us");
  ExpectInputError(WithLine(tilt,
                            "  - {name: neck_tlit, channel: 1, min_us: 1300, max_us: 1700, home_us: 1500, "
                            "direction: 1}"),
                   tilt, "unknown servo 'neck_tlit'");
  ExpectInputError(WithLine(tilt,
                            "  - {name: neck_tilt, channel: 0, min_us: 1300, max_us: 1700, home_us: 1500, "
                            "direction: 1}"),
                   tilt, "channel 0 is used twice");
  ExpectInputError(WithLine(tilt,
                            "  - {name: neck_tilt, channel: 1, min_us: 1300, max_us: 1700, home_us: 1500, "
                            "direction: 2}"),
                   tilt, "'direction' must be 1 or -1");
  ExpectInputError(WithLine(tilt,
                            "  - {name: neck_tilt, channel: 1, min_us: abc, max_us: 1700, home_us: 1500, "
                            "direction: 1}"),
                   tilt, "min_us: 'abc' is not a number");
  ExpectInputError(WithLine(tilt, "  - {name: neck_tilt, channel: 1, min_us: 1300}"), tilt, "missing field 'max_us'");
  const int limit = LineOf("upper: mouth_upper_right");
  ExpectInputError(WithLine(limit,
                            "  - {upper: mouth_upper_right, lower: mouth_upper_right, "
                            "max_lower_minus_upper_rad: 0.15}"),
                   limit, "two different servos");
  // yaml syntax errors carry yaml-cpp's line
  ExpectInputError(WithLine(tilt, "  - {name: neck_tilt, channel: [1"), -tilt, "");
  ExpectInputError("rad_per_us: 0.002\nservos: []\n", 2, "servo 'neck_pan' is missing");
  ExpectInputError("rad_per_us: -1\nservos: []\n", 1, "rad_per_us: -1 is outside");
}

using testing::BadField;

// a line of the shipped servos.yaml replaced by BadField::yaml (found by its text up to the
// first ',' or '@'), with a bad number in place of '@'
class BadServoNumber : public ::testing::TestWithParam<testing::BadNumberCase> {};

TEST_P(BadServoNumber, IsAnInputErrorNamingFileLineAndField) {
  const auto& [f, value] = GetParam();
  const std::string replacement = f.yaml;
  const int line = LineOf(replacement.substr(0, replacement.find_first_of(",@")));
  ASSERT_GT(line, 0) << replacement;
  testing::ExpectBadNumberRejected(
      [line](const std::string& text) { ServoCalibration::LoadString(WithLine(line, text), "servos.yaml"); },
      "servos.yaml", {BadField{f.name, f.yaml, line, f.field}, value});
}

INSTANTIATE_TEST_SUITE_P(
    Fields, BadServoNumber,
    testing::BadNumbers(
        {BadField{"rad_per_us", "rad_per_us: @", 0, "rad_per_us"},
         BadField{"min_us", "  - {name: neck_tilt, channel: 1, min_us: @, max_us: 1700, home_us: 1500, direction: 1}",
                  0, "min_us"},
         BadField{"home_us", "  - {name: neck_tilt, channel: 1, min_us: 1300, max_us: 1700, home_us: @, direction: 1}",
                  0, "home_us"},
         BadField{"channel",
                  "  - {name: neck_tilt, channel: @, min_us: 1300, max_us: 1700, home_us: 1500, direction: 1}", 0,
                  "channel"},
         BadField{"coupled", "  - {upper: mouth_upper_left,  lower: mouth_lower_left,  max_lower_minus_upper_rad: @}",
                  0, "max_lower_minus_upper_rad"}}),
    testing::BadNumberCaseName);

GTEST_TEST(ServoCalibrationTest, MissingFileIsInputError) {
  try {
    ServoCalibration::LoadFile("/nonexistent/servos.yaml");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/servos.yaml");
    EXPECT_EQ(e.line(), 0);
  }
}

}  // namespace
}  // namespace mexi
