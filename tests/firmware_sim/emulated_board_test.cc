#include "firmware_sim/emulated_board.h"

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "firmware_sim/test_config.h"

namespace mexi::fw {
namespace {

GTEST_TEST(EmulatedBoardTest, CommandActsWhenItsLastByteArrives) {
  EmulatedBoard dut(test::MexiLikeConfig(), 115200);
  const std::uint8_t set_target[] = {0x84, 0x02, 0x70, 0x2E};  // ch 2 -> 1500 us (already home)
  const std::uint8_t move[] = {0x84, 0x00, Lo7(7000), Hi7(7000)};
  dut.HostWrite(0, set_target, 4);
  dut.HostWrite(0, move, 4);
  // 8 bytes = 694.4 us: the move lands at 695 us, the 1 ms tick after it executes it
  dut.AdvanceTo(694);
  EXPECT_EQ(dut.firmware().target_qus(0), 6000);
  dut.AdvanceTo(695);
  EXPECT_EQ(dut.firmware().target_qus(0), 7000);
  dut.AdvanceTo(1000);
  EXPECT_EQ(dut.firmware().position_qus(0), 7000);
}

GTEST_TEST(EmulatedBoardTest, GetPositionRoundTripTakesWireTimeBothWays) {
  EmulatedBoard dut(test::MexiLikeConfig(), 115200);
  const std::uint8_t query[] = {0x90, 0x05};
  dut.HostWrite(0, query, 2);
  std::uint8_t reply[4] = {};
  // request lands at 174 us, the 2-byte reply needs another 174 us
  dut.AdvanceTo(347);
  EXPECT_EQ(dut.HostRead(347, reply, 4), 1u);  // first reply byte is back at 261 us
  dut.AdvanceTo(348);
  EXPECT_EQ(dut.HostRead(348, reply + 1, 3), 1u);
  EXPECT_EQ(reply[0], 0x70);
  EXPECT_EQ(reply[1], 0x17);
}

}  // namespace
}  // namespace mexi::fw

namespace mexi::fw {
namespace {

GTEST_TEST(EmulatedBoardTest, WritingFasterThanTheWireFillsTheRxBuffer) {
  EmulatedBoard dut(test::MexiLikeConfig(), 115200);
  std::vector<std::uint8_t> flood(SerialLine::kCapacity + 4, 0xA2);  // Go Home, many times
  EXPECT_EQ(dut.HostWrite(0, flood.data(), flood.size()), SerialLine::kCapacity);
  EXPECT_EQ(dut.firmware().errors(), kErrSerialRxBufferFull);
  // the accepted bytes still arrive, 86.8 us each
  dut.AdvanceTo(1000000);
  EXPECT_EQ(dut.firmware().command_count(), SerialLine::kCapacity);
}

}  // namespace
}  // namespace mexi::fw
