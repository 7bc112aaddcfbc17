#include "firmware_sim/command_parser.h"

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

namespace mexi::fw {
namespace {

using State = CommandParser::State;

// feeds bytes, returns the completed commands and ORs the error bits into *errors
std::vector<Command> FeedAll(CommandParser* dut, const std::vector<std::uint8_t>& bytes, std::uint16_t* errors) {
  std::vector<Command> out;
  for (std::uint8_t b : bytes) {
    const ParseResult r = dut->Feed(b);
    *errors |= r.error_bits;
    if (r.command_ready) out.push_back(dut->command());
  }
  return out;
}

GTEST_TEST(CommandParserTest, SetTargetFromSpecExample) {
  CommandParser dut(15);
  std::uint16_t errors = 0;
  const auto cmds = FeedAll(&dut, {0x84, 0x02, 0x70, 0x2E}, &errors);
  ASSERT_EQ(cmds.size(), 1u);
  EXPECT_EQ(errors, 0);
  EXPECT_EQ(cmds[0].type, CommandType::kSetTarget);
  EXPECT_EQ(cmds[0].first, 2);
  EXPECT_EQ(cmds[0].values[0], 6000);  // 1500 us
  EXPECT_EQ(dut.state(), State::kIdle);
}

GTEST_TEST(CommandParserTest, EveryCommand) {
  CommandParser dut(15);
  std::uint16_t errors = 0;
  const auto cmds =
      FeedAll(&dut, {0x9F, 0x02, 0x03, 0x00, 0x00, 0x70, 0x2E,                           // 2 targets from ch 3
                     0x87, 0x05, 0x0C, 0x01,                                             // speed 140 on ch 5
                     0x89, 0x05, 0x04, 0x00,                                             // accel 4 on ch 5
                     0x90, 0x07, 0x93, 0xA1, 0xA2, 0xC0, 0x03, 0x05, 0x7F, 0x00, 0x40},  // 3 LED blocks from 5
              &errors);
  EXPECT_EQ(errors, 0);
  ASSERT_EQ(cmds.size(), 8u);
  EXPECT_EQ(cmds[0].type, CommandType::kSetMultipleTargets);
  EXPECT_EQ(cmds[0].first, 3);
  EXPECT_EQ(cmds[0].count, 2);
  EXPECT_EQ(cmds[0].values[0], 0);
  EXPECT_EQ(cmds[0].values[1], 6000);
  EXPECT_EQ(cmds[1].type, CommandType::kSetSpeed);
  EXPECT_EQ(cmds[1].values[0], 140);
  EXPECT_EQ(cmds[2].type, CommandType::kSetAcceleration);
  EXPECT_EQ(cmds[2].values[0], 4);
  EXPECT_EQ(cmds[3].type, CommandType::kGetPosition);
  EXPECT_EQ(cmds[3].first, 7);
  EXPECT_EQ(cmds[4].type, CommandType::kGetMovingState);
  EXPECT_EQ(cmds[5].type, CommandType::kGetErrors);
  EXPECT_EQ(cmds[6].type, CommandType::kGoHome);
  EXPECT_EQ(cmds[7].type, CommandType::kSetLedLevels);
  EXPECT_EQ(cmds[7].first, 5);
  EXPECT_EQ(cmds[7].count, 3);
  EXPECT_EQ(cmds[7].values[0], 255);
  EXPECT_EQ(cmds[7].values[1], 0);
  EXPECT_EQ(cmds[7].values[2], 129);
}

GTEST_TEST(CommandParserTest, PololuProtocolForm) {
  CommandParser dut(15, 12);
  std::uint16_t errors = 0;
  // 0xAA, device 12, Set Target with MSB cleared
  auto cmds = FeedAll(&dut, {0xAA, 0x0C, 0x04, 0x02, 0x70, 0x2E}, &errors);
  ASSERT_EQ(cmds.size(), 1u);
  EXPECT_EQ(cmds[0].type, CommandType::kSetTarget);
  EXPECT_EQ(cmds[0].values[0], 6000);
  // another device's packet is skipped without an error
  cmds = FeedAll(&dut, {0xAA, 0x0D, 0x04, 0x02, 0x70, 0x2E}, &errors);
  EXPECT_TRUE(cmds.empty());
  // 0xAA alone is baud detection
  cmds = FeedAll(&dut, {0xAA, 0xA2}, &errors);
  ASSERT_EQ(cmds.size(), 1u);
  EXPECT_EQ(cmds[0].type, CommandType::kGoHome);
  EXPECT_EQ(errors, 0);
}

GTEST_TEST(CommandParserTest, MalformedBytesSetProtocolErrorAndResync) {
  struct Case {
    const char* what;
    std::vector<std::uint8_t> bytes;
  };
  const std::vector<Case> cases = {
      {"data byte where a command is expected", {0x05}},
      {"unknown command byte", {0x8A}},
      {"command interrupts a packet", {0x84, 0x02, 0x70}},
      {"bad channel", {0x84, 0x0F, 0x70, 0x2E}},
      {"bad channel in get position", {0x90, 0x20}},
      {"zero count", {0x9F, 0x00, 0x01}},
      {"multiple targets past the last channel", {0x9F, 0x03, 0x0D, 0, 0, 0, 0, 0, 0}},
      {"led block past the last block", {0xC0, 0x02, 0x07, 0x10, 0x10}},
      {"pololu form with MSB set", {0xAA, 0x0C, 0x84}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    CommandParser dut(15);
    std::uint16_t errors = 0;
    const auto bad = FeedAll(&dut, c.bytes, &errors);
    EXPECT_TRUE(bad.empty());
    // the next command byte starts a clean packet (and reveals an unfinished one)
    const auto good = FeedAll(&dut, {0x84, 0x02, 0x70, 0x2E}, &errors);
    ASSERT_EQ(good.size(), 1u);
    EXPECT_EQ(good[0].values[0], 6000);
    EXPECT_EQ(errors, kErrSerialProtocol);
    errors = 0;
    FeedAll(&dut, {0x84, 0x02, 0x70, 0x2E}, &errors);
    EXPECT_EQ(errors, 0);
  }
}

// drives the parser into each of its states with a known prefix
struct Prefix {
  const char* what;
  std::vector<std::uint8_t> bytes;
  State state;
};

std::vector<Prefix> AllStates() {
  return {
      {"idle", {}, State::kIdle},
      {"pololu device", {0xAA}, State::kPololuDevice},
      {"pololu command", {0xAA, 0x0C}, State::kPololuCommand},
      {"set target, after command", {0x84}, State::kData},
      {"set target, after channel", {0x84, 0x01}, State::kData},
      {"set target, after low byte", {0x84, 0x01, 0x10}, State::kData},
      {"multiple targets, after count", {0x9F, 0x02}, State::kData},
      {"multiple targets, mid values", {0x9F, 0x02, 0x00, 0x10}, State::kData},
      {"led levels, after count", {0xC0, 0x08}, State::kData},
      {"led levels, mid values", {0xC0, 0x08, 0x00, 0x01, 0x02}, State::kData},
      {"get position, after command", {0x90}, State::kData},
      {"skip", {0x05}, State::kSkip},
  };
}

GTEST_TEST(CommandParserTest, EveryByteInEveryStateRecovers) {
  for (const Prefix& p : AllStates()) {
    for (int b = 0; b < 256; ++b) {
      SCOPED_TRACE(std::string(p.what) + ", byte " + std::to_string(b));
      CommandParser dut(15);
      std::uint16_t errors = 0;
      FeedAll(&dut, p.bytes, &errors);
      ASSERT_EQ(dut.state(), p.state);
      FeedAll(&dut, {static_cast<std::uint8_t>(b)}, &errors);
      // whatever the byte did, a command byte always starts a fresh packet
      const auto cmds = FeedAll(&dut, {0x84, 0x02, 0x70, 0x2E, 0xA1}, &errors);
      ASSERT_GE(cmds.size(), 2u);
      EXPECT_EQ(cmds[cmds.size() - 2].type, CommandType::kSetTarget);
      EXPECT_EQ(cmds[cmds.size() - 2].values[0], 6000);
      EXPECT_EQ(cmds.back().type, CommandType::kGetErrors);
      EXPECT_EQ(dut.state(), State::kIdle);
    }
  }
}

GTEST_TEST(CommandParserTest, RandomStreamNeverHangs) {
  // a deterministic pseudo-random byte storm, then a clean packet
  CommandParser dut(15);
  std::uint32_t x = 12345;
  std::uint16_t errors = 0;
  for (int i = 0; i < 200000; ++i) {
    x = x * 1664525u + 1013904223u;
    const ParseResult r = dut.Feed(static_cast<std::uint8_t>(x >> 24));
    errors |= r.error_bits;
    if (r.command_ready) {
      const Command& c = dut.command();
      ASSERT_LE(c.first + c.count, c.type == CommandType::kSetLedLevels ? 8 : 15);
    }
  }
  EXPECT_EQ(errors, kErrSerialProtocol);
  errors = 0;
  const auto cmds = FeedAll(&dut, {0xA2}, &errors);
  ASSERT_EQ(cmds.size(), 1u);
  EXPECT_EQ(cmds[0].type, CommandType::kGoHome);
}

}  // namespace
}  // namespace mexi::fw
