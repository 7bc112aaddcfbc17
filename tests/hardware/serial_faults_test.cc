// The firmware behind a faulty line, in simulated time: the host's own bytes (MaestroSession,
// as the sim and serial buses send them) go through a FaultyChannel into the emulated board,
// with bytes dropped, corrupted, delayed, throttled, replaced by garbage or cut off. Every
// 50 Hz PWM frame is checked against config/servos.yaml (0 or inside [min_us, max_us], coupled
// limits); the counts are printed for docs/protocol.md. Deterministic: seeded, no wall clock.

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <random>
#include <span>
#include <vector>

#include <gtest/gtest.h>

#include "firmware_sim/emulated_board.h"
#include "hardware/link_faults.h"
#include "hardware/maestro_session.h"
#include "hardware/test_calibration.h"
#include "test_utils/pwm_limit_check.h"

namespace mexi {
namespace {

constexpr std::uint64_t kStepUs = 1000;          // the line and the firmware are looked at every 1 ms
constexpr std::uint64_t kWritePeriodUs = 40000;  // 25 Hz commands, as the loop sends them
constexpr std::uint64_t kQueryPeriodUs = 20000;  // Get Position once a PWM frame, as the loop reads

// every servo to +2 rad or -2 rad (past every limit: the host clamps, corruption unclamps),
// switching every 0.4 s, as fast as the servos go
ServoCommands ExtremePose(double t_s) {
  ServoCommands c;
  const double side = static_cast<int>(t_s / 0.4) % 2 == 0 ? 2.0 : -2.0;
  for (std::size_t s = 0; s < kServoCount; ++s) {
    c.target_rad[s] = (s % 2 == 0 ? side : -side);
    c.velocity_rad_s[s] = 0.0;
  }
  return c;
}

class FaultyLine {
 public:
  FaultyLine(const LinkFaults& to_device, const LinkFaults& to_host, std::uint64_t seed)
      : calibration_(test::MexiCalibration()),
        board_(calibration_.ToFirmwareConfig(), 115200),
        session_(calibration_, /*send_leds=*/true, /*use_multiple_targets=*/true),
        to_device_(to_device, seed),
        to_host_(to_host, seed + 1),
        check_(calibration_) {
    board_.Reset(0);
    Frame(board_.firmware().pwm_frame());
  }

  // runs to until_s: the host writes commands(t) every 40 ms and asks for the positions every
  // 20 ms, unless the cable is out
  void Run(double until_s, const std::function<ServoCommands(double)>& commands) {
    const auto until_us = static_cast<std::uint64_t>(until_s * 1e6 + 0.5);
    for (; t_us_ <= until_us; t_us_ += kStepUs) {
      const double t_s = t_us_ * 1e-6;
      if (plugged_ && t_us_ % kWritePeriodUs == 0) {
        encoder_.Clear();
        session_.EncodeCommands(commands(t_s), &encoder_);
        to_device_.Push(t_s, encoder_.bytes());
      }
      if (plugged_ && t_us_ % kQueryPeriodUs == 0) {
        encoder_.Clear();
        session_.EncodeQueries(&encoder_);
        to_device_.Push(t_s, encoder_.bytes());
      }
      Step();
    }
  }

  // bytes of the host's choosing at the current time
  void Send(std::span<const std::uint8_t> bytes) { to_device_.Push(t_us_ * 1e-6, bytes); }

  // the cable comes out: what is in flight is lost, the host sends nothing
  void Unplug() {
    plugged_ = false;
    to_device_.Clear();
    to_host_.Clear();
  }
  // the cable goes back in; the host sends every speed again, as SerialServoBus does
  void Replug() {
    plugged_ = true;
    session_.Invalidate();
  }

  void set_frame_callback(std::function<void(const fw::PwmFrame&)> f) { on_frame_ = std::move(f); }
  const fw::ServoFirmware& firmware() const { return board_.firmware(); }
  const FaultyChannel& to_device() const { return to_device_; }
  const test::PwmLimitCheck& check() const { return check_; }
  std::uint64_t reply_bytes() const { return reply_bytes_; }
  double t_s() const { return t_us_ * 1e-6; }

  void ExpectNoViolations(const char* what) const {
    check_.Print(what);
    const test::PwmCheckCounts c = check_.counts();
    EXPECT_EQ(c.violations, 0u) << check_.first_violations();
    EXPECT_EQ(c.missed_frames, 0u);
  }

 private:
  void Step() {
    const double t_s = t_us_ * 1e-6;
    bytes_.clear();
    to_device_.Pop(t_s, &bytes_);
    if (!bytes_.empty()) board_.HostWrite(t_us_, bytes_.data(), bytes_.size());
    board_.AdvanceTo(t_us_);
    if (board_.firmware().pwm_frame().index != last_frame_) Frame(board_.firmware().pwm_frame());
    std::uint8_t reply[64];
    for (std::size_t n; (n = board_.HostRead(t_us_, reply, sizeof(reply))) > 0;) {
      to_host_.Push(t_s, std::span<const std::uint8_t>(reply, n));
    }
    bytes_.clear();
    to_host_.Pop(t_s, &bytes_);
    reply_bytes_ += bytes_.size();
  }

  void Frame(const fw::PwmFrame& frame) {
    last_frame_ = frame.index;
    check_.Check(frame);
    if (on_frame_) on_frame_(frame);
  }

  const ServoCalibration& calibration_;
  fw::EmulatedBoard board_;
  MaestroSession session_;
  MaestroEncoder encoder_;
  FaultyChannel to_device_;
  FaultyChannel to_host_;
  test::PwmLimitCheck check_;
  std::function<void(const fw::PwmFrame&)> on_frame_;
  std::vector<std::uint8_t> bytes_;
  std::uint64_t t_us_{0};
  std::uint32_t last_frame_{0};
  bool plugged_{true};
  std::uint64_t reply_bytes_{0};
};

std::uint16_t TargetQus(std::size_t servo, const ServoCommands& c) {
  return test::MexiCalibration().TargetQusFromAngle(servo, c.target_rad[servo]);
}

// after the faults, a clean second: every servo not held by a coupled limit is where the
// host last sent it
void ExpectFollowsAgain(FaultyLine* line) {
  line->Run(line->t_s() + 1.0, [](double) { return ExtremePose(0.0); });
  const ServoCommands want = ExtremePose(0.0);
  for (std::size_t s = 0; s < Index(Servo::kMouthUpperLeft); ++s) {
    const int ch = test::MexiCalibration().servo(s).channel;
    EXPECT_EQ(line->firmware().target_qus(ch), TargetQus(s, want)) << kServoNames[s];
    EXPECT_EQ(line->firmware().position_qus(ch), TargetQus(s, want)) << kServoNames[s];
  }
}

GTEST_TEST(SerialFaultsTest, DroppedBytesNeverDriveAServoPastItsLimits) {
  const LinkFaults drops{.drop_probability = 0.05};
  FaultyLine line(drops, drops, 11);
  line.Run(30.0, ExtremePose);
  EXPECT_GT(line.to_device().stats().dropped, 1000u);
  EXPECT_TRUE(line.firmware().errors() & fw::kErrSerialProtocol) << "broken packets are noticed";
  EXPECT_FALSE(line.firmware().watchdog_tripped()) << "enough whole commands get through";
  line.ExpectNoViolations("dropped bytes (5 %, 30 s)");
  ExpectFollowsAgain(&line);
}

GTEST_TEST(SerialFaultsTest, CorruptedBytesNeverDriveAServoPastItsLimits) {
  const LinkFaults flips{.corrupt_probability = 0.01};
  FaultyLine line(flips, flips, 12);
  // a flipped data bit can make a wrong target that parses: count those that the firmware took
  const ServoCommands a = ExtremePose(0.0);
  const ServoCommands b = ExtremePose(0.4);
  int foreign_targets = 0;
  line.set_frame_callback([&](const fw::PwmFrame&) {
    for (std::size_t s = 0; s < kServoCount; ++s) {
      const std::uint16_t t = line.firmware().target_qus(test::MexiCalibration().servo(s).channel);
      if (t != TargetQus(s, a) && t != TargetQus(s, b)) ++foreign_targets;
    }
  });
  line.Run(30.0, ExtremePose);
  line.set_frame_callback(nullptr);
  EXPECT_GT(line.to_device().stats().corrupted, 500u);
  EXPECT_TRUE(line.firmware().errors() & fw::kErrSerialProtocol);
  std::printf("corrupted bytes: %llu; frames x servos with a target the host never sent: %d\n",
              static_cast<unsigned long long>(line.to_device().stats().corrupted), foreign_targets);
  EXPECT_GT(foreign_targets, 0) << "without a CRC some corrupted targets are taken (and clamped)";
  line.ExpectNoViolations("corrupted bytes (1 % bit flips, 30 s)");
  ExpectFollowsAgain(&line);
}

GTEST_TEST(SerialFaultsTest, GarbageAndWildTargetsNeverDriveAServoPastItsLimits) {
  // random bytes at the line rate, and well-formed packets with any 14-bit target on any
  // channel (0 = off, 16383 = far past every limit), speeds and accelerations
  FaultyLine line({}, {}, 13);
  line.Unplug();  // no bytes of the host's own: only these
  std::mt19937 rng(13);
  std::vector<std::uint8_t> bytes;
  for (int k = 0; k < 10000; ++k) {  // 10 s, one burst a millisecond
    bytes.clear();
    for (int i = 0; i < 8; ++i) bytes.push_back(static_cast<std::uint8_t>(rng()));
    MaestroEncoder wild;
    const auto ch = static_cast<std::uint8_t>(rng() % 16);
    const auto value = static_cast<std::uint16_t>(rng() % 3 == 0 ? (rng() % 2) * fw::kMaxTargetQus : rng() % 16384);
    switch (rng() % 5) {
      case 0: wild.SetTarget(ch, value); break;
      case 1: {
        const std::uint16_t targets[3] = {value, static_cast<std::uint16_t>(rng() % 16384), 0};
        wild.SetMultipleTargets(static_cast<std::uint8_t>(ch % 13), targets);
        break;
      }
      case 2: wild.SetSpeed(ch, static_cast<std::uint16_t>(rng() % 300)); break;
      case 3: wild.SetAcceleration(ch, static_cast<std::uint16_t>(rng() % 300)); break;
      default: wild.GoHome(); break;
    }
    bytes.insert(bytes.end(), wild.bytes().begin(), wild.bytes().end());
    line.Send(bytes);
    line.Run(line.t_s(), [](double) { return ServoCommands{}; });  // one 1 ms step
  }
  EXPECT_TRUE(line.firmware().errors() & fw::kErrSerialProtocol);
  line.ExpectNoViolations("random bytes and wild targets (10 s)");
}

GTEST_TEST(SerialFaultsTest, DelayedAndThrottledBytesNeverDriveAServoPastItsLimits) {
  // 9600 baud-equivalent, 50..150 ms late, 1 KB of buffer: the host (not pacing itself here)
  // offers 2325 bytes a second, so packets are cut where the buffer overflows
  const LinkFaults slow{.delay_s = 0.05, .jitter_s = 0.1, .bytes_per_s = 960.0, .capacity_bytes = 1024};
  FaultyLine line(slow, slow, 14);
  line.Run(30.0, ExtremePose);
  EXPECT_GT(line.to_device().stats().overflowed, 0u);
  EXPECT_GE(line.to_device().stats().max_latency_s, 1.0) << "a full 1 KB buffer at 960 B/s is a second late";
  line.ExpectNoViolations("delayed and throttled bytes (30 s)");
}

GTEST_TEST(SerialFaultsTest, SilenceSendsTheServosHomeSlowlyAndTheyFollowAgain) {
  FaultyLine line({}, {}, 15);
  const FirmwareOptions defaults;
  const std::uint16_t home_speed = test::MexiCalibration().SpeedFromVelocity(defaults.home_speed_rad_s);
  const int max_step_qus = home_speed * 2;  // speed: qus per 10 ms; a frame is 20 ms
  const ServoCommands pose = ExtremePose(0.0);
  line.Run(1.0, [&](double) { return pose; });  // the last command goes out at 1.0 s
  line.Unplug();

  int worst_step_qus = 0;
  double tripped_s = -1.0;
  fw::PwmFrame previous = line.firmware().pwm_frame();
  line.set_frame_callback([&](const fw::PwmFrame& frame) {
    if (line.firmware().watchdog_tripped()) {
      if (tripped_s < 0) tripped_s = frame.start_us * 1e-6;
      for (std::size_t ch = 0; ch < fw::kMaxChannels; ++ch) {
        worst_step_qus = std::max(worst_step_qus, std::abs(frame.pulse_qus[ch] - previous.pulse_qus[ch]));
      }
    }
    previous = frame;
  });
  line.Run(4.0, [&](double) { return pose; });
  line.set_frame_callback(nullptr);

  EXPECT_TRUE(line.firmware().watchdog_tripped());
  EXPECT_TRUE(line.firmware().errors() & fw::kErrSerialTimeout);
  // the last bytes left at 1.0 s and took ~6 ms on the wire; the watchdog waits 0.5 s and
  // the next frame shows it
  EXPECT_GE(tripped_s, 1.0 + defaults.watchdog_timeout_s);
  EXPECT_LE(tripped_s, 1.0 + defaults.watchdog_timeout_s + 0.03);
  EXPECT_LE(worst_step_qus, max_step_qus) << "home at the watchdog's home speed, no faster";
  EXPECT_GT(worst_step_qus, 0);
  const fw::FirmwareConfig config = test::MexiCalibration().ToFirmwareConfig();
  for (std::size_t ch = 0; ch < config.channel_count; ++ch) {
    EXPECT_EQ(line.firmware().position_qus(ch), config.channels[ch].home_qus) << "channel " << ch;
  }
  std::printf(
      "the first frame of the watchdog's way home began %.3f s after the last Write; steepest step home "
      "%d qus a frame (limit %d)\n",
      tripped_s - 1.0, worst_step_qus, max_step_qus);

  line.Replug();
  ExpectFollowsAgain(&line);
  EXPECT_FALSE(line.firmware().watchdog_tripped());
  line.ExpectNoViolations("cable out for 3 s");
}

GTEST_TEST(SerialFaultsTest, ACableCutMidPacketLeavesNoHalfCommand) {
  FaultyLine line({}, {}, 16);
  line.Run(0.5, [](double) { return ExtremePose(0.0); });  // settled on pose A
  ASSERT_EQ(line.firmware().errors(), 0) << "a clean line raises no errors";
  const std::uint16_t before = line.firmware().target_qus(0);
  MaestroEncoder half;
  const std::uint16_t targets[3] = {4000, 4000, 4000};
  half.SetMultipleTargets(0, targets);
  line.Unplug();
  line.Send(half.bytes().first(5));  // the header and one and a half targets, then the cable is gone
  line.Run(0.6, [](double) { return ServoCommands{}; });
  EXPECT_EQ(line.firmware().target_qus(0), before) << "an unfinished packet does nothing";
  line.Replug();
  line.Run(1.0, [](double) { return ExtremePose(0.4); });
  EXPECT_TRUE(line.firmware().errors() & fw::kErrSerialProtocol) << "the next command byte broke it off";
  EXPECT_EQ(line.firmware().target_qus(0), TargetQus(0, ExtremePose(0.4)));
  line.ExpectNoViolations("cable cut mid-packet");
}

}  // namespace
}  // namespace mexi
