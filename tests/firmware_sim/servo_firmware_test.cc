#include "firmware_sim/servo_firmware.h"

#include <cstdint>
#include <cstdlib>
#include <new>
#include <vector>

#include <gtest/gtest.h>

#include "firmware_sim/test_config.h"

// counts heap allocations, so that the tick and parse paths can be shown to need none
namespace {
std::size_t g_allocations = 0;
}  // namespace
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace mexi::fw {
namespace {

using test::MexiLikeConfig;

constexpr std::uint64_t kMs = 1000;

void Send(ServoFirmware* dut, std::uint64_t t_us, const std::vector<std::uint8_t>& bytes) {
  for (std::uint8_t b : bytes) dut->ReceiveByte(b, t_us);
}

std::vector<std::uint8_t> SetTarget(std::uint8_t ch, std::uint16_t qus) {
  return {kCmdSetTarget, ch, Lo7(qus), Hi7(qus)};
}
std::vector<std::uint8_t> SetSpeed(std::uint8_t ch, std::uint16_t speed) {
  return {kCmdSetSpeed, ch, Lo7(speed), Hi7(speed)};
}
std::vector<std::uint8_t> SetAccel(std::uint8_t ch, std::uint16_t accel) {
  return {kCmdSetAcceleration, ch, Lo7(accel), Hi7(accel)};
}

std::vector<std::uint8_t> Drain(ServoFirmware* dut) {
  std::vector<std::uint8_t> out(ServoFirmware::kTxCapacity);
  out.resize(dut->ReadTx(out.data(), out.size()));
  return out;
}

GTEST_TEST(ServoFirmwareTest, StartsAtHome) {
  ServoFirmware dut(MexiLikeConfig());
  ASSERT_TRUE(dut.ok());
  for (std::size_t ch = 0; ch < 15; ++ch) {
    EXPECT_EQ(dut.position_qus(ch), 6000);
    EXPECT_EQ(dut.pwm_frame().pulse_qus[ch], 6000);
  }
  EXPECT_EQ(dut.pwm_frame().pulse_qus[15], 0);  // unconfigured channel: no pulse
  EXPECT_FALSE(dut.moving());
  EXPECT_EQ(dut.errors(), 0);
}

GTEST_TEST(ServoFirmwareTest, InvalidConfigIsInert) {
  FirmwareConfig config = MexiLikeConfig();
  config.channels[3] = {7000, 8000, 6000};  // home below min
  ServoFirmware dut(config);
  EXPECT_FALSE(dut.ok());
  EXPECT_EQ(dut.config_status(), ConfigStatus::kBadChannelRange);
  Send(&dut, 0, SetTarget(2, 7000));
  dut.AdvanceTo(100 * kMs);
  EXPECT_EQ(dut.command_count(), 0u);
  EXPECT_TRUE(Drain(&dut).empty());
}

GTEST_TEST(ServoFirmwareTest, UnlimitedSpeedReachesTargetOnNextTick) {
  ServoFirmware dut(MexiLikeConfig());
  Send(&dut, 0, SetTarget(2, 7000));
  EXPECT_EQ(dut.position_qus(2), 6000);
  EXPECT_TRUE(dut.moving());
  dut.AdvanceTo(1 * kMs);
  EXPECT_EQ(dut.position_qus(2), 7000);
  EXPECT_FALSE(dut.moving());
}

GTEST_TEST(ServoFirmwareTest, RampTimingAtSpeedIsExact) {
  ServoFirmware dut(MexiLikeConfig());
  // speed 20 = 5 us per 10 ms = 2 qus per ms: 800 qus take 400 ms
  Send(&dut, 0, SetSpeed(0, 20));
  Send(&dut, 0, SetTarget(0, 6800));
  dut.AdvanceTo(100 * kMs);
  EXPECT_EQ(dut.position_qus(0), 6200);
  dut.AdvanceTo(200 * kMs);
  EXPECT_EQ(dut.position_qus(0), 6400);
  dut.AdvanceTo(399 * kMs);
  EXPECT_EQ(dut.position_qus(0), 6798);
  EXPECT_TRUE(dut.moving());
  dut.AdvanceTo(400 * kMs);
  EXPECT_EQ(dut.position_qus(0), 6800);
  EXPECT_FALSE(dut.moving());
  dut.AdvanceTo(1000 * kMs);
  EXPECT_EQ(dut.position_qus(0), 6800);
}

GTEST_TEST(ServoFirmwareTest, SpeedOneTakesFortySecondsForOneMillisecond) {
  // the Maestro manual's example: speed 1 moves a 1 ms -> 2 ms step in 40 s
  FirmwareConfig config = MexiLikeConfig();
  ServoFirmware dut(config);
  Send(&dut, 0, SetTarget(0, 4000));
  dut.AdvanceTo(1 * kMs);
  Send(&dut, 1 * kMs, SetSpeed(0, 1));
  Send(&dut, 1 * kMs, SetTarget(0, 8000));
  dut.AdvanceTo(20001 * kMs);
  EXPECT_EQ(dut.position_qus(0), 6000);
  dut.AdvanceTo(40000 * kMs);
  EXPECT_TRUE(dut.moving());
  dut.AdvanceTo(40001 * kMs);
  EXPECT_EQ(dut.position_qus(0), 8000);
  EXPECT_FALSE(dut.moving());
}

GTEST_TEST(ServoFirmwareTest, AccelerationRampsUpAndDownWithoutOvershoot) {
  ServoFirmware dut(MexiLikeConfig());
  Send(&dut, 0, SetAccel(0, 4));
  Send(&dut, 0, SetTarget(0, 8000));
  // from rest, position after k ticks = a k (k + 1) / 2 fx: 100 ms -> 20200 fx = 25.25 qus
  dut.AdvanceTo(100 * kMs);
  EXPECT_EQ(dut.position_qus(0), 6025);
  // 2000 qus = 1.6e6 fx; symmetric trapezoid without cruise: 2 sqrt(1.6e6 / 4) = 1265 ms
  std::uint16_t last = dut.position_qus(0);
  std::uint64_t arrived_ms = 0;
  std::int32_t max_step = 0;
  for (std::uint64_t ms = 101; ms < 3000; ++ms) {
    dut.AdvanceTo(ms * kMs);
    const std::uint16_t p = dut.position_qus(0);
    ASSERT_GE(p, last);
    ASSERT_LE(p, 8000);
    if (p - last > max_step) max_step = p - last;
    if (ms == 632) {
      EXPECT_NEAR(p, 7000, 10);  // half way at half time
    }
    last = p;
    if (p == 8000 && arrived_ms == 0) arrived_ms = ms;
  }
  EXPECT_GE(arrived_ms, 1250u);
  EXPECT_LE(arrived_ms, 1300u);
  // peak speed about a * 632 fx per tick = 3.2 qus per ms
  EXPECT_GE(max_step, 3);
  EXPECT_LE(max_step, 4);
  EXPECT_FALSE(dut.moving());
}

GTEST_TEST(ServoFirmwareTest, AccelerationWithSpeedLimitCruises) {
  ServoFirmware dut(MexiLikeConfig());
  Send(&dut, 0, SetAccel(0, 8));
  Send(&dut, 0, SetSpeed(0, 20));  // 2 qus per ms = 1600 fx per tick, reached after 200 ticks
  Send(&dut, 0, SetTarget(0, 8000));
  dut.AdvanceTo(500 * kMs);
  const std::uint16_t a = dut.position_qus(0);
  dut.AdvanceTo(600 * kMs);
  EXPECT_EQ(dut.position_qus(0) - a, 200);  // cruising at the speed limit
  dut.AdvanceTo(3000 * kMs);
  EXPECT_EQ(dut.position_qus(0), 8000);
}

GTEST_TEST(ServoFirmwareTest, TargetsClampToChannelLimits) {
  ServoFirmware dut(MexiLikeConfig());
  Send(&dut, 0, SetTarget(0, 9000));
  Send(&dut, 0, SetTarget(3, 100));
  Send(&dut, 0, SetTarget(1, 8000));  // neck tilt: 1300..1700 us
  Send(&dut, 0, {kCmdSetMultipleTargets, 2, 4, Lo7(16383), Hi7(16383), Lo7(1), Hi7(1)});
  EXPECT_EQ(dut.target_qus(0), 8000);
  EXPECT_EQ(dut.target_qus(3), 4000);
  EXPECT_EQ(dut.target_qus(1), 6800);
  EXPECT_EQ(dut.target_qus(4), 8000);
  EXPECT_EQ(dut.target_qus(5), 4000);
  dut.AdvanceTo(1 * kMs);
  EXPECT_EQ(dut.position_qus(1), 6800);
  EXPECT_EQ(dut.errors(), 0);  // clamping is no error
}

GTEST_TEST(ServoFirmwareTest, TargetZeroStopsPulsesAndNextTargetAppliesAtOnce) {
  ServoFirmware dut(MexiLikeConfig());
  Send(&dut, 0, SetSpeed(4, 1));
  Send(&dut, 0, SetTarget(4, 0));
  dut.AdvanceTo(20 * kMs);
  EXPECT_EQ(dut.position_qus(4), 0);
  EXPECT_EQ(dut.pwm_frame().pulse_qus[4], 0);
  Send(&dut, 20 * kMs, {kCmdGetPosition, 4});
  EXPECT_EQ(Drain(&dut), (std::vector<std::uint8_t>{0, 0}));
  // the servo's position is unknown: the speed limit cannot apply to the first target
  Send(&dut, 20 * kMs, SetTarget(4, 7000));
  EXPECT_EQ(dut.position_qus(4), 7000);
}

GTEST_TEST(ServoFirmwareTest, GetPositionRepliesLowByteFirst) {
  ServoFirmware dut(MexiLikeConfig());
  Send(&dut, 0, {kCmdGetPosition, 2});
  EXPECT_EQ(Drain(&dut), (std::vector<std::uint8_t>{0x70, 0x17}));  // 6000 = 0x1770
  Send(&dut, 0, SetTarget(2, 7001));
  dut.AdvanceTo(1 * kMs);
  Send(&dut, 1 * kMs, {kCmdGetPosition, 2});
  EXPECT_EQ(Drain(&dut), (std::vector<std::uint8_t>{0x59, 0x1B}));  // 7001 = 0x1B59
}

GTEST_TEST(ServoFirmwareTest, GetMovingState) {
  ServoFirmware dut(MexiLikeConfig());
  Send(&dut, 0, {kCmdGetMovingState});
  EXPECT_EQ(Drain(&dut), (std::vector<std::uint8_t>{0}));
  Send(&dut, 0, SetSpeed(6, 10));
  Send(&dut, 0, SetTarget(6, 6100));
  dut.AdvanceTo(50 * kMs);
  Send(&dut, 50 * kMs, {kCmdGetMovingState});
  EXPECT_EQ(Drain(&dut), (std::vector<std::uint8_t>{1}));
  dut.AdvanceTo(100 * kMs);
  Send(&dut, 100 * kMs, {kCmdGetMovingState});
  EXPECT_EQ(Drain(&dut), (std::vector<std::uint8_t>{0}));
}

GTEST_TEST(ServoFirmwareTest, CoupledLimitHoldsTheMovingChannelAtTheLimit) {
  ServoFirmware dut(MexiLikeConfig());
  // lower lip corner (13) may be at most 300 qus above the upper one (11)
  Send(&dut, 0, SetSpeed(13, 40));  // 4 qus per ms
  Send(&dut, 0, SetTarget(13, 7000));
  dut.AdvanceTo(500 * kMs);
  EXPECT_EQ(dut.position_qus(13), 6300);
  EXPECT_EQ(dut.target_qus(13), 7000);  // the target is kept, the movement is held
  EXPECT_FALSE(dut.moving());
  // the upper corner cannot go down into the lower one either
  Send(&dut, 500 * kMs, SetTarget(11, 5000));
  dut.AdvanceTo(600 * kMs);
  EXPECT_EQ(dut.position_qus(11), 6000);
  // once the upper corner moves up, the lower one follows to its target
  Send(&dut, 600 * kMs, SetTarget(11, 6800));
  dut.AdvanceTo(601 * kMs);
  EXPECT_EQ(dut.position_qus(11), 6800);
  dut.AdvanceTo(1000 * kMs);
  EXPECT_EQ(dut.position_qus(13), 7000);
  // a servo switched back on cannot jump into the other one
  Send(&dut, 1000 * kMs, SetTarget(13, 0));
  Send(&dut, 1000 * kMs, SetTarget(13, 8000));
  EXPECT_EQ(dut.position_qus(13), 7100);
  // other channels are free
  Send(&dut, 1000 * kMs, SetTarget(12, 8000));
  dut.AdvanceTo(1001 * kMs);
  EXPECT_EQ(dut.position_qus(12), 8000);
}

GTEST_TEST(ServoFirmwareTest, MalformedBytesSetErrorsClearedByGetErrors) {
  ServoFirmware dut(MexiLikeConfig());
  Send(&dut, 0, {0x05, 0x06});                 // data bytes without a command
  Send(&dut, 0, {kCmdSetTarget, 0x02, 0x70});  // interrupted by the next command
  Send(&dut, 0, SetTarget(20, 6000));          // bad channel
  EXPECT_EQ(dut.target_qus(2), 6000);
  EXPECT_EQ(dut.errors(), kErrSerialProtocol);
  Send(&dut, 0, {kCmdGetErrors});
  EXPECT_EQ(Drain(&dut), (std::vector<std::uint8_t>{0x10, 0x00}));
  Send(&dut, 0, {kCmdGetErrors});
  EXPECT_EQ(Drain(&dut), (std::vector<std::uint8_t>{0x00, 0x00}));
  // the firmware still works
  Send(&dut, 0, SetTarget(2, 6400));
  dut.AdvanceTo(1 * kMs);
  EXPECT_EQ(dut.position_qus(2), 6400);
}

GTEST_TEST(ServoFirmwareTest, EveryByteValueKeepsTheFirmwareAlive) {
  ServoFirmware dut(MexiLikeConfig());
  std::uint64_t t = 0;
  for (int prefix = 0; prefix < 256; ++prefix) {
    for (int b = 0; b < 256; ++b) {
      dut.ReceiveByte(static_cast<std::uint8_t>(prefix), t);
      dut.ReceiveByte(static_cast<std::uint8_t>(b), t);
      Drain(&dut);
    }
    t += kMs;
    dut.AdvanceTo(t);
  }
  // whatever happened, positions stay inside the limits and a clean command works
  for (std::size_t ch = 0; ch < 15; ++ch) {
    const std::uint16_t p = dut.position_qus(ch);
    if (p == 0) continue;
    EXPECT_GE(p, dut.config().channels[ch].min_qus);
    EXPECT_LE(p, dut.config().channels[ch].max_qus);
  }
  Send(&dut, t, {0xA1});
  Drain(&dut);
  Send(&dut, t, SetTarget(0, 0));
  Send(&dut, t, SetTarget(0, 5000));
  Send(&dut, t, {kCmdGetPosition, 0});
  EXPECT_EQ(Drain(&dut), (std::vector<std::uint8_t>{5000 & 0xFF, 5000 >> 8}));
}

GTEST_TEST(ServoFirmwareTest, WatchdogSendsServosHomeSlowly) {
  FirmwareConfig config = MexiLikeConfig();
  config.watchdog_timeout_us = 500 * kMs;
  config.home_speed = 10;  // 1 qus per ms
  ServoFirmware dut(config);
  Send(&dut, 0, SetTarget(0, 8000));
  dut.AdvanceTo(499 * kMs);
  EXPECT_EQ(dut.position_qus(0), 8000);
  EXPECT_FALSE(dut.watchdog_tripped());
  dut.AdvanceTo(500 * kMs);
  EXPECT_TRUE(dut.watchdog_tripped());
  EXPECT_EQ(dut.errors(), kErrSerialTimeout);
  EXPECT_EQ(dut.target_qus(0), 6000);
  // the tick that fires already moves: 1 qus per ms from 500 ms on
  dut.AdvanceTo(1499 * kMs);
  EXPECT_EQ(dut.position_qus(0), 7000);
  dut.AdvanceTo(2500 * kMs);
  EXPECT_EQ(dut.position_qus(0), 6000);
  // a new command ends it; the servo obeys at its own (unlimited) speed again
  Send(&dut, 2500 * kMs, SetTarget(0, 7500));
  EXPECT_FALSE(dut.watchdog_tripped());
  dut.AdvanceTo(2501 * kMs);
  EXPECT_EQ(dut.position_qus(0), 7500);
}

GTEST_TEST(ServoFirmwareTest, ValidCommandsFeedTheWatchdog) {
  FirmwareConfig config = MexiLikeConfig();
  config.watchdog_timeout_us = 100 * kMs;
  ServoFirmware dut(config);
  Send(&dut, 0, SetTarget(0, 8000));
  for (std::uint64_t t = 50; t <= 1000; t += 50) Send(&dut, t * kMs, {kCmdGetMovingState});
  dut.AdvanceTo(1000 * kMs);
  EXPECT_FALSE(dut.watchdog_tripped());
  // malformed bytes do not count
  for (std::uint64_t t = 1050; t <= 1200; t += 50) Send(&dut, t * kMs, {0x01});
  dut.AdvanceTo(1200 * kMs);
  EXPECT_TRUE(dut.watchdog_tripped());
}

GTEST_TEST(ServoFirmwareTest, GoHomeUsesTheSpeedLimits) {
  ServoFirmware dut(MexiLikeConfig());
  Send(&dut, 0, SetTarget(3, 7000));
  dut.AdvanceTo(1 * kMs);
  Send(&dut, 1 * kMs, SetSpeed(3, 20));
  Send(&dut, 1 * kMs, {kCmdGoHome});
  EXPECT_EQ(dut.target_qus(3), 6000);
  dut.AdvanceTo(251 * kMs);
  EXPECT_EQ(dut.position_qus(3), 6500);
  dut.AdvanceTo(501 * kMs);
  EXPECT_EQ(dut.position_qus(3), 6000);
}

GTEST_TEST(ServoFirmwareTest, LedExtensionSetsBlockLevels) {
  ServoFirmware dut(MexiLikeConfig());
  Send(&dut, 0, {kCmdSetLedLevels, 8, 0, 0, 1, 0x20, 0x40, 0x60, 0x7E, 0x7F, 0});
  const std::uint8_t expected[8] = {0, 2, 64, 129, 193, 253, 255, 0};
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(dut.led_level(i), expected[i]) << i;
  Send(&dut, 0, {kCmdSetLedLevels, 1, 7, 0x7F});
  EXPECT_EQ(dut.led_level(7), 255);
  EXPECT_EQ(dut.led_level(6), 255);
  EXPECT_EQ(dut.errors(), 0);
  Send(&dut, 0, {kCmdSetLedLevels, 1, 8, 0x7F});  // block 8 does not exist
  EXPECT_EQ(dut.errors(), kErrSerialProtocol);
}

GTEST_TEST(ServoFirmwareTest, PwmFramesLatchEveryTwentyMilliseconds) {
  ServoFirmware dut(MexiLikeConfig());
  Send(&dut, 0, SetSpeed(0, 20));
  Send(&dut, 0, SetTarget(0, 7000));
  dut.AdvanceTo(30 * kMs);
  EXPECT_EQ(dut.pwm_frame().index, 1u);
  EXPECT_EQ(dut.pwm_frame().start_us, 20 * kMs);
  EXPECT_EQ(dut.pwm_frame().pulse_qus[0], 6040);  // latched at 20 ms
  EXPECT_EQ(dut.position_qus(0), 6060);
  dut.AdvanceTo(40 * kMs);
  EXPECT_EQ(dut.pwm_frame().index, 2u);
  EXPECT_EQ(dut.pwm_frame().pulse_qus[0], 6080);
  dut.AdvanceTo(1000 * kMs);
  EXPECT_EQ(dut.pwm_frame().index, 50u);
}

GTEST_TEST(ServoFirmwareTest, TickAndParseDoNotAllocate) {
  FirmwareConfig config = MexiLikeConfig();
  config.watchdog_timeout_us = 200 * kMs;
  ServoFirmware dut(config);
  const std::uint8_t bytes[] = {kCmdSetSpeed, 0, 10, 0, kCmdSetTarget, 0, 0x40, 0x3E, kCmdGetPosition, 0, 0x05,
                                kCmdGetErrors};
  std::uint8_t reply[8];
  const std::size_t before = g_allocations;
  for (std::uint64_t t = 0; t < 2000; ++t) {
    for (std::uint8_t b : bytes) dut.ReceiveByte(b, t * kMs);
    dut.ReadTx(reply, sizeof(reply));
    dut.AdvanceTo(t * kMs + 999);
  }
  EXPECT_EQ(g_allocations, before);
}

}  // namespace
}  // namespace mexi::fw
