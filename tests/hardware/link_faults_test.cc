#include "hardware/link_faults.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

namespace mexi {
namespace {

std::vector<std::uint8_t> Ramp(std::size_t n) {
  std::vector<std::uint8_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<std::uint8_t>(i * 37 + 11);
  return v;
}

// binomial bounds: within 5 standard deviations of n p
void ExpectAboutShare(std::uint64_t count, std::size_t n, double p, const char* what) {
  const double sigma = std::sqrt(n * p * (1 - p));
  EXPECT_NEAR(static_cast<double>(count), n * p, 5 * sigma) << what;
}

GTEST_TEST(FaultyChannelTest, CleanLinkDeliversEveryByteInOrderAtOnce) {
  FaultyChannel dut;
  const auto in = Ramp(300);
  dut.Push(1.0, in);
  std::vector<std::uint8_t> out;
  dut.Pop(1.0, &out);
  EXPECT_EQ(out, in);
  EXPECT_EQ(dut.stats().bytes_out, 300u);
  EXPECT_EQ(dut.stats().dropped + dut.stats().corrupted + dut.stats().overflowed, 0u);
  EXPECT_DOUBLE_EQ(dut.stats().max_latency_s, 0.0);
}

GTEST_TEST(FaultyChannelTest, SameSeedSameFaultsOtherSeedOthers) {
  const LinkFaults faults{.drop_probability = 0.05, .corrupt_probability = 0.05, .jitter_s = 0.01};
  FaultyChannel a(faults, 7);
  FaultyChannel b(faults, 7);
  FaultyChannel c(faults, 8);
  const auto in = Ramp(5000);
  std::vector<std::uint8_t> out_a, out_b, out_c;
  for (int k = 0; k < 50; ++k) {
    const auto chunk = std::span(in).subspan(100 * k, 100);
    a.Push(0.01 * k, chunk);
    b.Push(0.01 * k, chunk);
    c.Push(0.01 * k, chunk);
    a.Pop(0.01 * k, &out_a);
    b.Pop(0.01 * k, &out_b);
    c.Pop(0.01 * k, &out_c);
  }
  a.Pop(10.0, &out_a);
  b.Pop(10.0, &out_b);
  c.Pop(10.0, &out_c);
  EXPECT_EQ(out_a, out_b);
  EXPECT_EQ(a.stats().dropped, b.stats().dropped);
  EXPECT_NE(out_a, out_c);
}

GTEST_TEST(FaultyChannelTest, DropsAboutTheGivenShare) {
  FaultyChannel dut(LinkFaults{.drop_probability = 0.05, .capacity_bytes = 1 << 20}, 3);
  const auto in = Ramp(100000);
  dut.Push(0.0, in);
  std::vector<std::uint8_t> out;
  dut.Pop(0.0, &out);
  ExpectAboutShare(dut.stats().dropped, in.size(), 0.05, "dropped");
  EXPECT_EQ(out.size() + dut.stats().dropped, in.size());
}

GTEST_TEST(FaultyChannelTest, CorruptionFlipsExactlyOneBitOfAByte) {
  FaultyChannel dut(LinkFaults{.corrupt_probability = 0.02, .capacity_bytes = 1 << 20}, 4);
  const auto in = Ramp(100000);
  dut.Push(0.0, in);
  std::vector<std::uint8_t> out;
  dut.Pop(0.0, &out);
  ASSERT_EQ(out.size(), in.size());
  std::uint64_t flipped = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const int bits = std::popcount(static_cast<unsigned>(in[i] ^ out[i]));
    ASSERT_LE(bits, 1) << "byte " << i;
    flipped += static_cast<std::uint64_t>(bits);
  }
  EXPECT_EQ(flipped, dut.stats().corrupted);
  ExpectAboutShare(flipped, in.size(), 0.02, "corrupted");
}

GTEST_TEST(FaultyChannelTest, DelayAndJitterKeepTheOrder) {
  FaultyChannel dut(LinkFaults{.delay_s = 0.010, .jitter_s = 0.005}, 5);
  const auto in = Ramp(200);
  std::vector<std::uint8_t> out;
  // one byte a millisecond in, the far end looks every millisecond
  for (int k = 0; k < 250; ++k) {
    if (k < 200) dut.Push(0.001 * k, std::span(in).subspan(k, 1));
    dut.Pop(0.001 * k + 1e-9, &out);
    if (k == 9) {
      EXPECT_TRUE(out.empty()) << "nothing arrives before the fixed delay";
    }
  }
  EXPECT_EQ(out, in);
  // 10 ms delay + up to 5 ms jitter + up to 1 ms until the far end looked
  EXPECT_GE(dut.stats().max_latency_s, 0.010);
  EXPECT_LE(dut.stats().max_latency_s, 0.016 + 1e-9);
}

GTEST_TEST(FaultyChannelTest, ThroughputSpacesTheBytes) {
  // 9600 baud 8N1: 960 bytes a second
  FaultyChannel dut(LinkFaults{.bytes_per_s = 960.0});
  const auto in = Ramp(96);
  dut.Push(0.0, in);
  std::vector<std::uint8_t> out;
  dut.Pop(0.0505, &out);  // byte k leaves at (k + 1) / 960 s
  EXPECT_EQ(out.size(), 48u);
  EXPECT_NEAR(dut.next_delivery_s(), 49.0 / 960.0, 1e-12);
  dut.Pop(0.1005, &out);
  EXPECT_EQ(out, in);
  // an idle wire starts afresh
  dut.Push(1.0, std::span(in).first(1));
  EXPECT_NEAR(dut.next_delivery_s(), 1.0 + 1.0 / 960.0, 1e-12);
}

GTEST_TEST(FaultyChannelTest, MoreThanItHoldsIsLost) {
  FaultyChannel dut(LinkFaults{.bytes_per_s = 100.0, .capacity_bytes = 100});
  dut.Push(0.0, Ramp(150));
  EXPECT_EQ(dut.in_flight(), 100u);
  EXPECT_EQ(dut.stats().overflowed, 50u);
  EXPECT_EQ(dut.stats().max_in_flight_bytes, 100u);
}

GTEST_TEST(FaultyChannelTest, ClearLosesWhatIsInFlight) {
  FaultyChannel dut(LinkFaults{.delay_s = 1.0});
  dut.Push(0.0, Ramp(20));
  dut.Clear();
  std::vector<std::uint8_t> out;
  dut.Pop(5.0, &out);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(dut.stats().dropped, 20u);
  EXPECT_TRUE(std::isinf(dut.next_delivery_s()));
}

}  // namespace
}  // namespace mexi
