// Faults on the serial link, in real time (docs/protocol.md, "Faults on the serial link"): the
// firmware on a pseudo terminal (PtyFirmwareServer), a FaultyLink in front of it under a stable
// name, and the serial bus driven at the closed loop's rhythm (a Write and a Read every 40 ms,
// a second Read a PWM frame later). The cable is pulled and put back, bytes are dropped,
// corrupted and delayed, the link is slower than the commands. Every PWM frame the firmware
// sends is checked against config/servos.yaml; the counts and times are printed for the docs.

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "firmware_sim/protocol.h"
#include "hardware/faulty_link.h"
#include "hardware/pty_firmware_server.h"
#include "hardware/serial_servo_bus.h"
#include "hardware/test_calibration.h"
#include "test_utils/pwm_limit_check.h"

namespace mexi {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kPan = Index(Servo::kNeckPan);
constexpr double kCallPeriodS = 0.02;  // the loop reads once a PWM frame and writes every other
// a test's threads ran late by at most this (loop lateness + relay and server stalls) for its
// timing claims to mean something; 0.1 s leaves the watchdog's 0.5 s and the latencies clear
constexpr double kTimelyS = 0.1;

// the neck turns between -0.5 and +0.5 rad every 0.5 s at 3 rad/s; every other servo is sent
// past its limits (the host clamps; faults on the wire can unclamp)
ServoCommands Pose(double t_s) {
  const double side = static_cast<int>(t_s / 0.5) % 2 == 0 ? 1.0 : -1.0;
  ServoCommands c;
  for (std::size_t s = 0; s < kServoCount; ++s) {
    c.target_rad[s] = (s % 2 == 0 ? 2.0 : -2.0) * side;
    c.velocity_rad_s[s] = 4.0;
  }
  c.target_rad[kPan] = 0.5 * side;
  c.velocity_rad_s[kPan] = 3.0;
  return c;
}

std::uint16_t PanTargetQus(double t_s) {
  return test::MexiCalibration().TargetQusFromAngle(kPan, Pose(t_s).target_rad[kPan]);
}

struct Call {
  double t_s;
  bool write;
  BusStatus status;
  bool following;  // the firmware's neck target was the newest one sent, after this call
};

class FaultRig {
 public:
  FaultRig(const LinkFaults& to_device, const LinkFaults& to_host, int host_baud, std::uint64_t seed)
      : check_(test::MexiCalibration()), server_(test::MexiCalibration().ToFirmwareConfig()) {
    server_.SetFrameObserver([this](const fw::PwmFrame& frame) { check_.Check(frame); });
    server_thread_ = std::thread([this] { server_.Run(stop_); });
    static int rigs = 0;
    link_name_ = std::filesystem::temp_directory_path() /
                 ("mexi_fault_" + std::to_string(::getpid()) + "_" + std::to_string(rigs++));
    FaultyLinkOptions link;
    link.device_path = server_.slave_path();
    link.link_path = link_name_.string();
    link.to_device = to_device;
    link.to_host = to_host;
    link.seed = seed;
    link_ = std::make_unique<FaultyLink>(link);
    options_.port = link_name_.string();
    options_.baud = host_baud;
    options_.reconnect_period_s = 0.1;
    bus_ = std::make_unique<SerialServoBus>(test::MexiCalibration(), options_);
    start_ = Clock::now();
    EXPECT_EQ(bus_->Configure(), BusStatus::kOk);
    EXPECT_EQ(bus_->Activate(0.0), BusStatus::kOk);
  }

  ~FaultRig() {
    bus_.reset();
    link_.reset();
    stop_ = true;
    server_thread_.join();
  }

  double Now() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  // calls the bus at the loop's rhythm until until_s, on the wall clock from the rig's start
  void Run(double until_s) {
    for (double t = next_call_ * kCallPeriodS; t < until_s; t = next_call_ * kCallPeriodS) {
      std::this_thread::sleep_until(start_ +
                                    std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(t)));
      worst_lateness_s_ = std::max(worst_lateness_s_, Now() - t);
      const bool write = next_call_ % 2 == 0;
      ++next_call_;
      const auto c0 = Clock::now();
      const double pose_t = frozen_ ? frozen_t_s_ : t;
      if (write) {
        const std::uint16_t want = PanTargetQus(pose_t);
        if (want != wanted_qus_) {
          wanted_qus_ = want;
          wanted_since_s_ = t;
          arrived_ = false;
        }
        calls_.push_back({t, true, bus_->Write(t, Pose(pose_t)), false});
      }
      calls_.push_back({t, false, bus_->Read(t, &states_), false});
      worst_call_s_ = std::max(worst_call_s_, std::chrono::duration<double>(Clock::now() - c0).count());
      for (std::size_t s = 0; s < kServoCount; ++s) {
        const ServoChannelCalibration& c = test::MexiCalibration().servo(s);
        if (states_.pulse_us[s] != 0 && (states_.pulse_us[s] < c.min_us || states_.pulse_us[s] > c.max_us)) {
          ++implausible_reports_;
        }
      }
      // how long new neck targets took to reach the firmware (at the 20 ms of this loop)
      if (!arrived_ && server_.target_qus(0) == wanted_qus_) {
        arrived_ = true;
        target_latencies_s_.push_back(Now() - wanted_since_s_);
      }
      calls_.back().following = server_.target_qus(0) == wanted_qus_;
      watchdog_seen_ = watchdog_seen_ || server_.watchdog_tripped();
      if (was_in_outage_ && !bus_->in_outage()) outage_ends_s_.push_back(t);
      was_in_outage_ = bus_->in_outage();
    }
  }

  // no faults and the pose held: within max_s (in 20 ms steps) every servo's target in the
  // firmware is what the host sends, the neck has got there, and the host reports what the
  // firmware has; returns how long that took
  double ExpectFollows(double max_s = 2.0) {
    link_->SetFaults({}, {});
    frozen_ = true;
    frozen_t_s_ = next_call_ * kCallPeriodS;
    const ServoCommands want = Pose(frozen_t_s_);
    const auto follows = [&] {
      for (std::size_t s = 0; s < kServoCount; ++s) {
        const ServoChannelCalibration& c = test::MexiCalibration().servo(s);
        if (server_.target_qus(c.channel) != test::MexiCalibration().TargetQusFromAngle(s, want.target_rad[s]) ||
            states_.pulse_us[s] != server_.position_qus(c.channel) / 4.0) {
          return false;
        }
      }
      return server_.position_qus(0) == PanTargetQus(frozen_t_s_);
    };
    const double start_s = Now();
    while (!follows() && Now() < start_s + max_s) Run(Now() + kCallPeriodS);
    frozen_ = false;
    EXPECT_TRUE(follows()) << "no faults for " << max_s << " s, and still the servos do not follow the host";
    EXPECT_EQ(server_.position_qus(0), PanTargetQus(frozen_t_s_));
    EXPECT_DOUBLE_EQ(states_.pulse_us[kPan], PanTargetQus(frozen_t_s_) / 4.0);
    std::printf("faults off: firmware and host report at the held pose after %.0f ms\n", (Now() - start_s) * 1e3);
    return Now() - start_s;
  }

  int CountAll() const { return static_cast<int>(calls_.size()); }
  // the first call at or after from_s after which the firmware had the newest neck target
  double FirstFollowing(double from_s) const {
    for (const Call& c : calls_) {
      if (c.t_s >= from_s && c.following) return c.t_s;
    }
    return -1.0;
  }
  int Count(BusStatus status, double from_s = 0.0, double to_s = 1e9) const {
    return static_cast<int>(std::count_if(calls_.begin(), calls_.end(), [&](const Call& c) {
      return c.status == status && c.t_s >= from_s && c.t_s < to_s;
    }));
  }
  // the first call at or after from_s with this status; -1 when none
  double First(BusStatus status, double from_s, bool writes_only = false) const {
    for (const Call& c : calls_) {
      if (c.t_s >= from_s && c.status == status && (c.write || !writes_only)) return c.t_s;
    }
    return -1.0;
  }
  double worst_target_latency_s() const {
    return target_latencies_s_.empty() ? -1.0
                                       : *std::max_element(target_latencies_s_.begin(), target_latencies_s_.end());
  }

  void ExpectLimitsHeld(const char* what) const {
    check_.Print(what);
    const test::PwmCheckCounts c = check_.counts();
    EXPECT_GT(c.frames, 0u);
    EXPECT_EQ(c.violations, 0u) << check_.first_violations();
    EXPECT_EQ(c.missed_frames, 0u);
    EXPECT_EQ(implausible_reports_, 0) << "the host reported a position no servo can have";
    EXPECT_EQ(link_->device_error(), "");
  }

  void PrintBus(const char* what) const {
    const SerialLinkCounters c = bus_->counters();
    std::printf(
        "%s: %zu calls, %d ok, worst call %.2f ms, worst new-target latency %.0f ms; outages %d, "
        "reconnects %d, writes skipped %d, query batches sent %d, skipped %d, timed out %d, bad %d; "
        "scheduling: loop up to %.0f ms late, relay stalled up to %.0f ms, firmware server %.0f ms\n",
        what, calls_.size(), Count(BusStatus::kOk), worst_call_s_ * 1e3, worst_target_latency_s() * 1e3, c.outages,
        c.reconnects, c.writes_skipped, c.queries_sent, c.queries_skipped, c.reply_timeouts, c.bad_replies,
        worst_lateness_s_ * 1e3, link_->max_stall_s() * 1e3, server_.max_stall_s() * 1e3);
    std::fflush(stdout);
  }

  SerialServoBus& bus() { return *bus_; }
  FaultyLink& link() { return *link_; }
  PtyFirmwareServer& server() { return server_; }
  const ServoBusOptions& options() const { return options_; }
  double worst_call_s() const { return worst_call_s_; }
  // how late the loop made a call (sleep_until overshooting on a loaded machine); a late loop
  // catches up with calls in quick succession, as the closed loop's pacer does
  double worst_lateness_s() const { return worst_lateness_s_; }
  // how much later than the wire alone any byte or check may have been: this loop's lateness
  // and the relay's and the firmware server's stalls
  double slack_s() const { return worst_lateness_s_ + link_->max_stall_s() + server_.max_stall_s(); }
  // whether the threads ran on time: the timing claims (latencies, no watchdog, bounds on
  // what is in flight) are checked only then; otherwise a note says they were not
  bool Timely(const char* what) const {
    if (slack_s() <= kTimelyS) return true;
    std::printf("note: %s not checked: the threads ran up to %.0f ms late (a loaded machine)\n", what, slack_s() * 1e3);
    return false;
  }
  // when the bus said an outage was over (after kRecoveredAfterS of kOk calls)
  const std::vector<double>& outage_ends_s() const { return outage_ends_s_; }
  bool watchdog_seen() const { return watchdog_seen_; }
  const std::vector<double>& target_latencies_s() const { return target_latencies_s_; }

 private:
  test::PwmLimitCheck check_;
  PtyFirmwareServer server_;
  std::atomic<bool> stop_{false};
  std::thread server_thread_;
  std::filesystem::path link_name_;
  std::unique_ptr<FaultyLink> link_;
  ServoBusOptions options_;
  std::unique_ptr<SerialServoBus> bus_;
  Clock::time_point start_;
  long next_call_{0};
  std::vector<Call> calls_;
  ServoStates states_{};
  double worst_call_s_{0.0};
  double worst_lateness_s_{0.0};
  int implausible_reports_{0};
  std::uint16_t wanted_qus_{0};
  double wanted_since_s_{0.0};
  bool arrived_{true};
  std::vector<double> target_latencies_s_;
  bool watchdog_seen_{false};
  bool was_in_outage_{false};
  std::vector<double> outage_ends_s_;
  bool frozen_{false};
  double frozen_t_s_{0.0};
};

TEST(SerialFaultTest, UnpluggedMidRunTheHostReconnectsAndTheServosFollowAgain) {
  FaultRig rig({}, {}, 115200, 1);
  rig.Run(1.2);
  ASSERT_EQ(rig.Count(BusStatus::kDisconnected), 0) << "a clean start";
  ASSERT_GE(rig.FirstFollowing(0.0), 0.0);

  const double unplugged_s = rig.Now();
  rig.link().Unplug();
  rig.Run(unplugged_s + 2.5);
  const double lost_s = rig.First(BusStatus::kDisconnected, unplugged_s);
  ASSERT_GE(lost_s, 0.0) << "the host noticed";
  EXPECT_LE(lost_s - unplugged_s, kCallPeriodS + 1e-9) << "at its next call";
  EXPECT_TRUE(rig.bus().in_outage());
  EXPECT_EQ(rig.Count(BusStatus::kOk, lost_s), 0);
  // the firmware heard nothing: its watchdog sent every servo home, slowly
  EXPECT_TRUE(rig.server().watchdog_tripped());
  const fw::FirmwareConfig config = test::MexiCalibration().ToFirmwareConfig();
  for (std::size_t ch = 0; ch < config.channel_count; ++ch) {
    EXPECT_EQ(rig.server().position_qus(ch), config.channels[ch].home_qus) << "channel " << ch;
  }

  rig.link().Replug();
  const double replugged_s = rig.Now();  // the pty is there from now on
  rig.Run(replugged_s + 1.5);
  const double back_s = rig.First(BusStatus::kOk, replugged_s, /*writes_only=*/true);
  ASSERT_GE(back_s, 0.0) << "the host came back";
  // the next retry is due at most reconnect_period_s after the last, on the loop's 20 ms grid
  EXPECT_LE(back_s - replugged_s, rig.options().reconnect_period_s + 2 * kCallPeriodS + 1e-9);
  EXPECT_EQ(rig.bus().reconnect_count(), 1);
  EXPECT_GE(rig.bus().counters().outages, 1);
  EXPECT_FALSE(rig.server().watchdog_tripped()) << "commands again: out of the watchdog's safe mode";
  // the servos follow the host again: the neck's newest target arrives and it gets there
  const double following_s = rig.FirstFollowing(replugged_s);
  ASSERT_GE(following_s, 0.0);
  if (rig.Timely("the time to follow and the end of the outage")) {
    EXPECT_LE(following_s - back_s, 2 * kCallPeriodS + rig.slack_s() + 1e-9);
    // the bus said the outage was over
    ASSERT_FALSE(rig.outage_ends_s().empty());
    EXPECT_GT(rig.outage_ends_s().front(), replugged_s);
  }
  rig.ExpectFollows();
  std::printf(
      "unplugged 2.5 s: the host saw it after %.0f ms; back %.0f ms after the replug (retry period %.0f ms), "
      "the firmware following %.0f ms after the replug; the watchdog took every servo home meanwhile\n",
      (lost_s - unplugged_s) * 1e3, (back_s - replugged_s) * 1e3, rig.options().reconnect_period_s * 1e3,
      (following_s - replugged_s) * 1e3);
  rig.PrintBus("unplugged");
  rig.ExpectLimitsHeld("unplugged 2.5 s mid-run");
}

TEST(SerialFaultTest, DroppedBytes) {
  const LinkFaults drops{.drop_probability = 0.02};
  FaultRig rig(drops, drops, 115200, 2);
  rig.Run(3.0);
  EXPECT_GT(rig.link().to_device_stats().dropped, 20u);
  EXPECT_GT(rig.bus().counters().reply_timeouts + rig.bus().counters().bad_replies, 0) << "noticed and reported";
  EXPECT_TRUE(rig.server().errors() & fw::kErrSerialProtocol);
  EXPECT_EQ(rig.bus().counters().reconnects, 0);
  if (rig.Timely("the latency and the watchdog")) {
    EXPECT_FALSE(rig.server().errors() & fw::kErrSerialTimeout) << "enough whole commands: no watchdog";
    // a Write (33 bytes) arrives whole with p = 0.98^33 = 0.51: each lost one is made good by
    // the next 40 ms later; 12 lost in a row (0.5 s) has p = 3e-4
    EXPECT_LE(rig.worst_target_latency_s(), 0.5 + rig.slack_s());
  }
  rig.ExpectFollows();
  rig.PrintBus("dropped bytes 2 %");
  rig.ExpectLimitsHeld("dropped bytes (2 % each way, 3 s)");
}

TEST(SerialFaultTest, CorruptedBytes) {
  const LinkFaults flips{.corrupt_probability = 0.005};
  FaultRig rig(flips, flips, 115200, 3);
  rig.Run(3.0);
  EXPECT_GT(rig.link().to_device_stats().corrupted, 10u);
  EXPECT_GT(rig.link().to_host_stats().corrupted, 0u);
  EXPECT_TRUE(rig.server().errors() & fw::kErrSerialProtocol);
  if (rig.Timely("the latency and the watchdog")) {
    EXPECT_FALSE(rig.watchdog_seen());
    EXPECT_LE(rig.worst_target_latency_s(), 0.3 + rig.slack_s());
  }
  rig.ExpectFollows();
  rig.PrintBus("corrupted bytes 0.5 %");
  rig.ExpectLimitsHeld("corrupted bytes (0.5 % bit flips each way, 3 s)");
}

TEST(SerialFaultTest, DelayedBytes) {
  // 5..15 ms each way: the answers (30 ms round trip at most) still come within the wire time
  // + io_timeout_s (55 ms)
  const LinkFaults late{.delay_s = 0.005, .jitter_s = 0.01};
  FaultRig rig(late, late, 115200, 4);
  rig.Run(3.0);
  EXPECT_GE(rig.link().to_device_stats().max_latency_s, 0.005);
  // none, unless the relay or the firmware server was held up past the 20 ms the budget
  // leaves (55 ms - 2 x 15 ms - 5 ms of wire)
  if (rig.link().max_stall_s() + rig.server().max_stall_s() < 0.02) {
    EXPECT_EQ(rig.bus().counters().reply_timeouts, 0);
    EXPECT_EQ(rig.bus().counters().bad_replies, 0);
  } else {
    std::printf("note: no late answers not checked: the relay and the server stalled up to %.0f ms\n",
                (rig.link().max_stall_s() + rig.server().max_stall_s()) * 1e3);
  }
  if (rig.Timely("the latency and the watchdog")) {
    EXPECT_FALSE(rig.watchdog_seen());
    EXPECT_LE(rig.worst_target_latency_s(), 0.08 + rig.slack_s()) << "the delay plus the loop's 20 ms";
  }
  rig.ExpectFollows();
  rig.PrintBus("delayed bytes 5..15 ms");
  rig.ExpectLimitsHeld("delayed bytes (5..15 ms each way, 3 s)");
}

TEST(SerialFaultTest, BytesDelayedPastTheReplyTimeout) {
  // 40..60 ms each way: answers come after io_timeout_s; the host says so (kTimeout) and
  // reports only whole, plausible answers; the commands are not held up
  const LinkFaults late{.delay_s = 0.04, .jitter_s = 0.02};
  FaultRig rig(late, late, 115200, 5);
  rig.Run(3.0);
  EXPECT_GT(rig.bus().counters().reply_timeouts, 0);
  if (rig.Timely("the latency and the watchdog")) {
    EXPECT_FALSE(rig.watchdog_seen());
    // up to 60 ms on the way and the loop's 20 ms
    EXPECT_LE(rig.worst_target_latency_s(), 0.12 + rig.slack_s());
  }
  rig.ExpectFollows();
  rig.PrintBus("delayed bytes 40..60 ms");
  rig.ExpectLimitsHeld("delayed bytes (40..60 ms each way, 3 s)");
}

TEST(SerialFaultTest, ALinkSlowerThanTheCommandRate) {
  // 9600 baud-equivalent (960 bytes/s) against 25 Hz x 15 servos of targets and 50 Hz of
  // position queries (about 2300 bytes/s offered); the host is told the baud
  const LinkFaults slow{.bytes_per_s = 960.0};
  FaultRig rig(slow, slow, 9600, 6);
  rig.Run(4.0);
  const LinkStats wire = rig.link().to_device_stats();
  EXPECT_EQ(rig.bus().counters().write_waits, 0) << "no call waited for room on the line";
  EXPECT_EQ(wire.overflowed, 0u);
  EXPECT_GT(rig.bus().counters().writes_skipped, 0) << "the line cannot carry every Write";
  EXPECT_GT(rig.Count(BusStatus::kBusy), 0) << "and the host says so";
  if (rig.Timely("what is in flight, the latency and the watchdog")) {
    // at most max_backlog_s of bytes, plus the longest Write (the first, 104 bytes), plus what
    // the relay picked up in its last millisecond; a late loop catching up sends its calls'
    // bytes at once (the bus counts the line's time in the t_s it is given)
    EXPECT_LE(wire.max_in_flight_bytes,
              static_cast<std::size_t>((rig.options().max_backlog_s + rig.slack_s()) * 960 + 104 + 10));
    EXPECT_FALSE(rig.watchdog_seen());
    EXPECT_LE(rig.worst_target_latency_s(), 0.25 + rig.slack_s());
  }
  rig.ExpectFollows();
  std::printf("slow link: at most %zu bytes in flight, %.0f ms the longest a byte took\n", wire.max_in_flight_bytes,
              wire.max_latency_s * 1e3);
  rig.PrintBus("9600 baud-equivalent link");
  rig.ExpectLimitsHeld("9600 baud-equivalent link (4 s)");
}

TEST(SerialFaultTest, ASlowLinkTheHostWasNotToldAbout) {
  // the same 960 bytes/s, but the host believes 115200 baud: it cannot see the queue in a
  // pty, so the link's buffer fills and the targets arrive ever later; no call blocks, the
  // limits hold, and the firmware's watchdog stays fed
  const LinkFaults slow{.bytes_per_s = 960.0};
  FaultRig rig(slow, slow, 115200, 7);
  rig.Run(3.0);
  const LinkStats wire = rig.link().to_device_stats();
  EXPECT_EQ(rig.bus().counters().write_waits, 0);
  EXPECT_GT(wire.max_in_flight_bytes, 400u) << "a queue builds up";
  if (rig.Timely("the watchdog")) {
    EXPECT_FALSE(rig.watchdog_seen());
  }
  std::printf("slow link, host not told: up to %zu bytes in flight, %.0f ms the longest a byte took\n",
              wire.max_in_flight_bytes, wire.max_latency_s * 1e3);
  rig.PrintBus("960 B/s link, host at 115200");
  rig.ExpectLimitsHeld("960 B/s link, host at 115200 (3 s)");
}

}  // namespace
}  // namespace mexi
