#include "firmware_sim/virtual_uart.h"

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

namespace mexi::fw {
namespace {

GTEST_TEST(SerialLineTest, BytesTakeTenBitTimesAt115200) {
  SerialLine dut(115200);
  const std::uint8_t one = 0x84;
  ASSERT_EQ(dut.Write(1000, &one, 1), 1u);
  std::uint64_t arrival = 0;
  ASSERT_TRUE(dut.NextArrival(&arrival));
  EXPECT_EQ(arrival, 1000u + 87u);  // 10 / 115200 s = 86.8 us, rounded up
  std::uint8_t b = 0;
  EXPECT_FALSE(dut.Pop(1086, &b, &arrival));
  EXPECT_TRUE(dut.Pop(1087, &b, &arrival));
  EXPECT_EQ(b, 0x84);
}

GTEST_TEST(SerialLineTest, FullFifteenServoUpdateTakesWireTime) {
  SerialLine dut(115200);
  // Set Multiple Targets for 15 channels: 3 + 2 * 15 = 33 bytes = 330 bits = 2864.6 us
  std::vector<std::uint8_t> packet(33, 0x10);
  packet[0] = 0x9F;
  ASSERT_EQ(dut.Write(0, packet.data(), packet.size()), 33u);
  EXPECT_EQ(dut.free_at_us(), 2865u);
  // 15 single Set Target commands: 60 bytes = 5208.3 us, no rounding drift along the way
  SerialLine single(115200);
  std::vector<std::uint8_t> bytes(4, 0x10);
  for (int i = 0; i < 15; ++i) single.Write(0, bytes.data(), bytes.size());
  EXPECT_EQ(single.free_at_us(), 5209u);
  // bytes arrive in order, each 86 or 87 us after the one before
  std::uint64_t last = 0;
  std::uint8_t b = 0;
  std::uint64_t arrival = 0;
  int n = 0;
  while (single.Pop(1000000, &b, &arrival)) {
    if (n > 0) {
      EXPECT_GE(arrival - last, 86u);
      EXPECT_LE(arrival - last, 87u);
    }
    last = arrival;
    ++n;
  }
  EXPECT_EQ(n, 60);
}

GTEST_TEST(SerialLineTest, WritesQueueBehindBusyLineAndIdleLineRestarts) {
  SerialLine dut(9600);  // 1041.7 us per byte
  const std::uint8_t bytes[2] = {1, 2};
  dut.Write(0, bytes, 1);
  dut.Write(500, bytes + 1, 1);  // line still busy: queued back to back
  std::uint64_t a = 0;
  std::uint8_t b = 0;
  ASSERT_TRUE(dut.Pop(5000, &b, &a));
  EXPECT_EQ(a, 1042u);
  ASSERT_TRUE(dut.Pop(5000, &b, &a));
  EXPECT_EQ(a, 2084u);
  EXPECT_EQ(b, 2);
  dut.Write(10000, bytes, 1);  // idle again: starts at its own write time
  ASSERT_TRUE(dut.Pop(20000, &b, &a));
  EXPECT_EQ(a, 11042u);
}

GTEST_TEST(SerialLineTest, FullLineRefusesBytes) {
  SerialLine dut(115200);
  std::vector<std::uint8_t> bytes(SerialLine::kCapacity + 10, 0x55);
  EXPECT_EQ(dut.Write(0, bytes.data(), bytes.size()), SerialLine::kCapacity);
  EXPECT_EQ(dut.in_flight(), SerialLine::kCapacity);
}

}  // namespace
}  // namespace mexi::fw
