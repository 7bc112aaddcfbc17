#include "hardware/maestro_session.h"

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "firmware_sim/command_parser.h"
#include "hardware/test_calibration.h"

namespace mexi {
namespace {

std::vector<fw::Command> Parse(const MaestroEncoder& e) {
  fw::CommandParser parser(15);
  std::vector<fw::Command> out;
  for (std::uint8_t b : e.bytes()) {
    const fw::ParseResult r = parser.Feed(b);
    EXPECT_EQ(r.error_bits, 0);
    if (r.command_ready) out.push_back(parser.command());
  }
  return out;
}

GTEST_TEST(MaestroSessionTest, FirstWriteSendsEverythingThenOnlyChanges) {
  MaestroSession dut(test::MexiCalibration(), /*send_leds=*/true, /*use_multiple_targets=*/true);
  ServoCommands cmd;
  cmd.target_rad[0] = 0.2;
  cmd.velocity_rad_s[0] = 1.0;
  MaestroEncoder e;
  dut.EncodeCommands(cmd, &e);
  auto cmds = Parse(e);
  // 15 speeds, one Set Multiple Targets for channels 0..14, one LED command
  ASSERT_EQ(cmds.size(), 17u);
  EXPECT_EQ(cmds[0].type, fw::CommandType::kSetSpeed);
  EXPECT_EQ(cmds[0].values[0], 20);
  EXPECT_EQ(cmds[1].values[0], 0);
  EXPECT_EQ(cmds[15].type, fw::CommandType::kSetMultipleTargets);
  EXPECT_EQ(cmds[15].count, 15);
  EXPECT_EQ(cmds[15].values[0], 6400);
  EXPECT_EQ(cmds[15].values[1], 6000);
  EXPECT_EQ(cmds[16].type, fw::CommandType::kSetLedLevels);
  EXPECT_EQ(e.size(), 15u * 4 + 33 + 11);

  // same speeds and LEDs: only the targets (which also feed the watchdog)
  e.Clear();
  dut.EncodeCommands(cmd, &e);
  cmds = Parse(e);
  ASSERT_EQ(cmds.size(), 1u);
  EXPECT_EQ(cmds[0].type, fw::CommandType::kSetMultipleTargets);
  EXPECT_EQ(e.size(), 33u);

  cmd.velocity_rad_s[3] = 2.0;
  cmd.led_level[2] = 200;
  e.Clear();
  dut.EncodeCommands(cmd, &e);
  cmds = Parse(e);
  ASSERT_EQ(cmds.size(), 3u);
  EXPECT_EQ(cmds[0].first, 3);
  EXPECT_EQ(cmds[0].values[0], 40);
  EXPECT_EQ(cmds[2].values[2], 201);  // 7 bits on the wire

  dut.Invalidate();
  e.Clear();
  dut.EncodeCommands(cmd, &e);
  EXPECT_EQ(Parse(e).size(), 17u);
}

GTEST_TEST(MaestroSessionTest, SingleTargetsAndNoLedsForAStockMaestro) {
  MaestroSession dut(test::MexiCalibration(), /*send_leds=*/false, /*use_multiple_targets=*/false);
  MaestroEncoder e;
  dut.EncodeCommands(ServoCommands{}, &e);
  const auto cmds = Parse(e);
  ASSERT_EQ(cmds.size(), 30u);
  for (std::size_t i = 15; i < 30; ++i) {
    EXPECT_EQ(cmds[i].type, fw::CommandType::kSetTarget);
    EXPECT_EQ(cmds[i].first, i - 15);
  }
}

GTEST_TEST(MaestroSessionTest, QueriesAndReplies) {
  MaestroSession dut(test::MexiCalibration(), true, true);
  MaestroEncoder e;
  dut.EncodeQueries(&e);
  EXPECT_EQ(e.size(), 30u);
  std::vector<std::uint8_t> replies(30);
  for (std::size_t s = 0; s < 15; ++s) {
    replies[2 * s] = 0x70;  // 6000
    replies[2 * s + 1] = 0x17;
  }
  replies[0] = 0x00;  // ch 0: 0x1900 = 6400 qus = 1600 us
  replies[1] = 0x19;
  ServoStates states;
  dut.DecodeReplies(replies, &states);
  EXPECT_DOUBLE_EQ(states.pulse_us[0], 1600.0);
  EXPECT_NEAR(states.position_rad[0], 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(states.position_rad[1], 0.0);
}

}  // namespace
}  // namespace mexi
