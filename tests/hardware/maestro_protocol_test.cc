#include "hardware/maestro_protocol.h"

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "firmware_sim/command_parser.h"

namespace mexi {
namespace {

std::vector<std::uint8_t> Bytes(const MaestroEncoder& e) {
  return std::vector<std::uint8_t>(e.bytes().begin(), e.bytes().end());
}

GTEST_TEST(MaestroEncoderTest, SetTargetMatchesSpecExample) {
  MaestroEncoder dut;
  dut.SetTarget(2, 6000);  // 1500 us on channel 2
  EXPECT_EQ(Bytes(dut), (std::vector<std::uint8_t>{0x84, 0x02, 0x70, 0x2E}));
}

GTEST_TEST(MaestroEncoderTest, OtherCommandsMatchTheMaestroManual) {
  MaestroEncoder dut;
  const std::uint16_t targets[] = {0, 6000};
  dut.SetMultipleTargets(3, targets);
  EXPECT_EQ(Bytes(dut), (std::vector<std::uint8_t>{0x9F, 0x02, 0x03, 0x00, 0x00, 0x70, 0x2E}));
  dut.Clear();
  dut.SetSpeed(5, 140);  // 3.5 us per ms
  EXPECT_EQ(Bytes(dut), (std::vector<std::uint8_t>{0x87, 0x05, 0x0C, 0x01}));
  dut.Clear();
  dut.SetAcceleration(5, 4);
  dut.GetPosition(7);
  dut.GetMovingState();
  dut.GetErrors();
  dut.GoHome();
  EXPECT_EQ(Bytes(dut), (std::vector<std::uint8_t>{0x89, 0x05, 0x04, 0x00, 0x90, 0x07, 0x93, 0xA1, 0xA2}));
  dut.Clear();
  const std::uint8_t levels[] = {0, 255, 128};
  dut.SetLedLevels(5, levels);
  EXPECT_EQ(Bytes(dut), (std::vector<std::uint8_t>{0xC0, 0x03, 0x05, 0x00, 0x7F, 0x40}));
  EXPECT_EQ(DecodeReply16(0x70, 0x17), 6000);
}

GTEST_TEST(MaestroEncoderTest, FirmwareParsesWhatTheHostEncodes) {
  MaestroEncoder dut;
  std::vector<std::uint16_t> targets;
  for (std::uint16_t i = 0; i < 15; ++i) targets.push_back(static_cast<std::uint16_t>(4000 + 251 * i));
  dut.SetMultipleTargets(0, targets);
  dut.SetSpeed(14, 16383);
  fw::CommandParser parser(15);
  std::vector<fw::Command> cmds;
  for (std::uint8_t b : dut.bytes()) {
    const fw::ParseResult r = parser.Feed(b);
    EXPECT_EQ(r.error_bits, 0);
    if (r.command_ready) cmds.push_back(parser.command());
  }
  ASSERT_EQ(cmds.size(), 2u);
  for (std::size_t i = 0; i < 15; ++i) EXPECT_EQ(cmds[0].values[i], targets[i]);
  EXPECT_EQ(cmds[1].values[0], 16383);
}

GTEST_TEST(MaestroEncoderTest, NoHeapOnceWarmed) {
  MaestroEncoder dut;
  const std::uint16_t targets[15] = {};
  dut.SetMultipleTargets(0, targets);
  const auto* data = dut.bytes().data();
  for (int i = 0; i < 100; ++i) {
    dut.Clear();
    dut.SetMultipleTargets(0, targets);
  }
  EXPECT_EQ(dut.bytes().data(), data);  // same storage: no reallocation
}

}  // namespace
}  // namespace mexi
