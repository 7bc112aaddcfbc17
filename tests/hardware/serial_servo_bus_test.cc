#include "hardware/serial_servo_bus.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include "hardware/maestro_protocol.h"
#include "hardware/pty_firmware_server.h"
#include "hardware/serial_port.h"
#include "hardware/sim_servo_bus.h"
#include "hardware/test_calibration.h"
#include "test_utils/fake_serial_device.h"

namespace mexi {
namespace {

constexpr std::size_t kPan = Index(Servo::kNeckPan);

// the firmware on a pseudo terminal, served from a thread
class ServedPty {
 public:
  ServedPty() : server_(test::MexiCalibration().ToFirmwareConfig()) {
    thread_ = std::thread([this] { server_.Run(stop_); });
  }
  ~ServedPty() {
    stop_ = true;
    thread_.join();
  }
  PtyFirmwareServer& server() { return server_; }

 private:
  PtyFirmwareServer server_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

double Now(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// runs the bus at 50 Hz of wall time until pred or timeout; returns the last status
template <typename Pred>
bool RunUntil(SerialServoBus* bus, const ServoCommands& cmd, ServoStates* states,
              std::chrono::steady_clock::time_point start, double timeout_s, Pred pred) {
  const double end = Now(start) + timeout_s;
  while (Now(start) < end) {
    const double t = Now(start);
    bus->Read(t, states);
    bus->Write(t, cmd);
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

GTEST_TEST(SerialServoBusTest, PrintsThePtyPath) {
  ServedPty pty;
  char buf[256] = {};
  std::FILE* f = fmemopen(buf, sizeof(buf), "w");
  pty.server().PrintPath(f);
  std::fclose(f);
  EXPECT_EQ(std::string(buf), "pty: " + pty.server().slave_path() + "\n");
  EXPECT_EQ(pty.server().slave_path().rfind("/dev/pts/", 0), 0u);
}

GTEST_TEST(SerialServoBusTest, MovesAServoOverAPtyAndReadsItBack) {
  ServedPty pty;
  ServoBusOptions options;
  options.backend = ServoBackend::kSerial;
  options.port = pty.server().slave_path();
  SerialServoBus dut(test::MexiCalibration(), options);
  ASSERT_EQ(dut.Configure(), BusStatus::kOk);
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(dut.Activate(Now(start)), BusStatus::kOk);
  ServoCommands cmd;
  cmd.target_rad[kPan] = 0.2;
  cmd.velocity_rad_s[kPan] = 2.0;  // 100 ms
  ServoStates states;
  const bool reached =
      RunUntil(&dut, cmd, &states, start, 3.0, [&] { return std::abs(states.position_rad[kPan] - 0.2) < 1e-9; });
  EXPECT_TRUE(reached) << "position " << states.position_rad[kPan];
  EXPECT_DOUBLE_EQ(states.pulse_us[kPan], 1600.0);
  EXPECT_EQ(pty.server().position_qus(0), 6400);
  EXPECT_NEAR(states.position_rad[Index(Servo::kEarLeftTilt)], 0.0, 1e-12);
  EXPECT_TRUE(dut.connected());
}

GTEST_TEST(SerialServoBusTest, SameTrajectoryAsTheSimBackend) {
  // the same 25 Hz command sequence over the pty (real time) and in-process (the same
  // time stamps): reported positions agree within about one 20 ms frame of motion
  ServedPty pty;
  ServoBusOptions options;
  options.port = pty.server().slave_path();
  SerialServoBus serial(test::MexiCalibration(), options);
  SimServoBus sim(test::MexiCalibration(), options);
  ASSERT_EQ(serial.Configure(), BusStatus::kOk);
  ASSERT_EQ(sim.Configure(), BusStatus::kOk);
  const auto start = std::chrono::steady_clock::now();
  serial.Activate(Now(start));
  sim.Activate(Now(start));
  ServoCommands cmd;
  cmd.target_rad[kPan] = 0.4;
  cmd.velocity_rad_s[kPan] = 1.0;
  ServoStates from_serial;
  ServoStates from_sim;
  double worst = 0.0;
  for (int tick = 0; tick < 20; ++tick) {
    const double t = Now(start);
    serial.Read(t, &from_serial);
    sim.Read(t, &from_sim);
    serial.Write(t, cmd);
    sim.Write(t, cmd);
    worst = std::max(worst, std::abs(from_serial.position_rad[kPan] - from_sim.position_rad[kPan]));
    std::this_thread::sleep_until(start + std::chrono::milliseconds(40 * (tick + 1)));
  }
  // by 0.8 s both have moved well along (1 rad/s, from about 9 ms on)
  EXPECT_GT(from_sim.position_rad[kPan], 0.3);
  EXPECT_GT(from_serial.position_rad[kPan], 0.3);
  // 1 rad/s x (20 ms frame + 10 ms scheduling slack on a loaded machine)
  RecordProperty("worst_difference_rad", std::to_string(worst));
  EXPECT_LT(worst, 0.03);
}

GTEST_TEST(SerialServoBusTest, MissingDeviceFailsConfigure) {
  ServoBusOptions options;
  options.port = "/nonexistent/ttyACM9";
  SerialServoBus dut(test::MexiCalibration(), options);
  EXPECT_EQ(dut.Configure(), BusStatus::kIoError);
}

GTEST_TEST(SerialServoBusTest, ReconnectsWhenTheDeviceComesBack) {
  // a stable name for a device that goes away and comes back (as /dev/ttyACM0 would)
  const std::filesystem::path link =
      std::filesystem::temp_directory_path() / ("mexi_tty_" + std::to_string(::getpid()));
  std::filesystem::remove(link);
  auto first = std::make_unique<ServedPty>();
  std::filesystem::create_symlink(first->server().slave_path(), link);

  ServoBusOptions options;
  options.port = link.string();
  options.reconnect_period_s = 0.05;
  SerialServoBus dut(test::MexiCalibration(), options);
  ASSERT_EQ(dut.Configure(), BusStatus::kOk);
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(dut.Activate(Now(start)), BusStatus::kOk);
  ServoCommands cmd;
  cmd.target_rad[kPan] = 0.1;
  ServoStates states;
  ASSERT_TRUE(
      RunUntil(&dut, cmd, &states, start, 2.0, [&] { return std::abs(states.position_rad[kPan] - 0.1) < 1e-9; }));

  // unplug
  first.reset();
  std::filesystem::remove(link);
  BusStatus status = BusStatus::kOk;
  for (int i = 0; i < 20 && status != BusStatus::kDisconnected; ++i) {
    const double t = Now(start);
    status = dut.Read(t, &states);
    if (status != BusStatus::kDisconnected) status = dut.Write(t, cmd);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(status, BusStatus::kDisconnected);
  EXPECT_FALSE(dut.connected());

  // plug back in: a fresh board (at home), found under the same name
  ServedPty second;
  std::filesystem::create_symlink(second.server().slave_path(), link);
  cmd.target_rad[kPan] = -0.1;
  const bool back =
      RunUntil(&dut, cmd, &states, start, 3.0, [&] { return std::abs(states.position_rad[kPan] + 0.1) < 1e-9; });
  EXPECT_TRUE(back);
  EXPECT_EQ(dut.reconnect_count(), 1);
  EXPECT_EQ(second.server().position_qus(0), 5800);
  std::filesystem::remove(link);
}

std::filesystem::path DeviceName(const char* what) {
  return std::filesystem::temp_directory_path() / (std::string("mexi_") + what + "_" + std::to_string(::getpid()));
}

// replies to the 15 Get Position queries, every servo at pulse_us
std::vector<std::uint8_t> Replies(double pulse_us) {
  std::vector<std::uint8_t> r;
  const auto qus = static_cast<std::uint16_t>(pulse_us * 4);
  for (std::size_t s = 0; s < kServoCount; ++s) {
    r.push_back(static_cast<std::uint8_t>(qus & 0xFF));
    r.push_back(static_cast<std::uint8_t>(qus >> 8));
  }
  return r;
}

GTEST_TEST(SerialServoBusTest, ASlowLineGetsOnlyTheNewestTargetsAndNoCallWaits) {
  // a 9600 baud line (960 bytes a second) and the loop's 25 Hz of commands plus 50 Hz of
  // position queries (about 2300 bytes a second): the bus sends what the line carries
  test::FakeSerialDevice device(DeviceName("slow"));
  ServoBusOptions options;
  options.port = DeviceName("slow").string();
  options.baud = 9600;
  SerialServoBus dut(test::MexiCalibration(), options);
  ASSERT_EQ(dut.Configure(), BusStatus::kOk);
  ASSERT_EQ(dut.Activate(0.0), BusStatus::kOk);
  ServoCommands cmd;
  ServoStates states;
  std::vector<std::uint8_t> sent;
  int busy = 0;
  double worst_call_s = 0.0;
  double worst_backlog_s = 0.0;
  std::uint16_t last_sent_target_qus = 0;
  const double duration_s = 2.0;
  for (int k = 0; k < 50; ++k) {
    const double t = 0.04 * k;
    cmd.target_rad[kPan] = 0.01 * k;
    const auto c0 = std::chrono::steady_clock::now();
    const BusStatus w = dut.Write(t, cmd);
    dut.Read(t, &states);
    dut.Read(t + 0.02, &states);
    worst_call_s = std::max(worst_call_s, Now(c0));
    worst_backlog_s = std::max(worst_backlog_s, dut.backlog_s(t));
    if (w == BusStatus::kBusy) ++busy;
    if (w == BusStatus::kOk)
      last_sent_target_qus = test::MexiCalibration().TargetQusFromAngle(kPan, cmd.target_rad[kPan]);
    ASSERT_TRUE(w == BusStatus::kOk || w == BusStatus::kBusy) << ToString(w);
    const std::vector<std::uint8_t> got = device.AnswerQueries(/*wait_for_queries=*/false, 1600.0);
    sent.insert(sent.end(), got.begin(), got.end());
  }
  const std::vector<std::uint8_t> rest = device.Take(0, /*quiet_ms=*/20);
  sent.insert(sent.end(), rest.begin(), rest.end());

  EXPECT_GT(busy, 5) << "the line cannot carry every Write";
  EXPECT_EQ(dut.counters().writes_skipped, busy);
  EXPECT_GT(dut.counters().queries_skipped, 0);
  // never more than the line carries, plus the allowed backlog and the first Write (104 bytes)
  EXPECT_LE(sent.size(), static_cast<std::size_t>((duration_s + options.max_backlog_s) * 960 + 104));
  EXPECT_LE(worst_backlog_s, options.max_backlog_s + 104 * 10.0 / 9600 + 1e-9);
  EXPECT_EQ(dut.counters().write_waits, 0) << "a busy line makes no call wait";
  // the last targets on the wire are the newest the bus accepted
  auto last = sent.end();
  for (auto it = sent.begin(); it != sent.end(); ++it) {
    if (*it == fw::kCmdSetMultipleTargets) last = it;
  }
  ASSERT_NE(last, sent.end());
  ASSERT_GE(sent.end() - last, 5);
  EXPECT_EQ(fw::Join7(last[3], last[4]), last_sent_target_qus);
  std::printf("9600 baud: %d of 50 Writes skipped, %zu bytes sent in %.1f s (%.0f B/s), worst call %.2f ms\n", busy,
              sent.size(), duration_s, sent.size() / duration_s, worst_call_s * 1e3);
  EXPECT_DOUBLE_EQ(states.pulse_us[kPan], 1600.0) << "positions still come back";
}

GTEST_TEST(SerialServoBusTest, LateOrGarbledRepliesAreDroppedNotDecoded) {
  test::FakeSerialDevice device(DeviceName("garbled"));
  ServoBusOptions options;
  options.port = DeviceName("garbled").string();
  SerialServoBus dut(test::MexiCalibration(), options);
  ASSERT_EQ(dut.Configure(), BusStatus::kOk);
  ServoStates states;
  ASSERT_EQ(dut.Read(0.0, &states), BusStatus::kOk);  // sends the first queries
  ASSERT_EQ(device.Take(30).size(), 30u);

  // one reply byte lost: waited for until the wire time plus io_timeout_s, then dropped
  std::vector<std::uint8_t> replies = Replies(1600.0);
  replies.pop_back();
  device.Send(replies);
  EXPECT_EQ(dut.Read(0.02, &states), BusStatus::kOk) << "not due yet";
  EXPECT_EQ(dut.Read(0.06, &states), BusStatus::kTimeout);
  EXPECT_DOUBLE_EQ(states.pulse_us[kPan], 1500.0) << "the last good position";
  EXPECT_EQ(dut.counters().reply_timeouts, 1);
  ASSERT_EQ(device.Take(30).size(), 30u) << "asked again";

  // the lost batch's last byte comes late, then the whole new batch: the newest 30 bytes count
  replies = Replies(1650.0);
  replies.insert(replies.begin(), 0x19);
  device.Send(replies);
  EXPECT_EQ(dut.Read(0.08, &states), BusStatus::kOk);
  EXPECT_DOUBLE_EQ(states.pulse_us[kPan], 1650.0);
  ASSERT_EQ(device.Take(30).size(), 30u);

  // a stray byte among the answers: the positions before it would be shifted by a byte
  replies = Replies(1600.0);
  replies.insert(replies.begin() + 10, 0x17);
  device.Send(replies);
  EXPECT_EQ(dut.Read(0.09, &states), BusStatus::kBadReply);
  EXPECT_DOUBLE_EQ(states.pulse_us[kPan], 1650.0) << "the last good position";
  ASSERT_EQ(device.Take(30).size(), 30u);

  // the right count but a position no servo can have (low and high byte swapped)
  replies = Replies(1600.0);
  std::swap(replies[0], replies[1]);
  device.Send(replies);
  EXPECT_EQ(dut.Read(0.10, &states), BusStatus::kBadReply);
  EXPECT_EQ(dut.counters().bad_replies, 2);
  ASSERT_EQ(device.Take(30).size(), 30u);

  device.Send(Replies(1600.0));
  EXPECT_EQ(dut.Read(0.12, &states), BusStatus::kOk);
  EXPECT_DOUBLE_EQ(states.pulse_us[kPan], 1600.0);
  EXPECT_NEAR(states.position_rad[kPan], 0.2, 1e-12);
}

GTEST_TEST(SerialServoBusTest, TheReplyDeadlineAllowsForTheWireTime) {
  // replies 70 ms after the queries: too late at 115200 baud (5 ms of wire + 50 ms), in time
  // at 9600 (62 ms of wire + 50 ms)
  for (const int baud : {115200, 9600}) {
    test::FakeSerialDevice device(DeviceName("deadline"));
    ServoBusOptions options;
    options.port = DeviceName("deadline").string();
    options.baud = baud;
    SerialServoBus dut(test::MexiCalibration(), options);
    ASSERT_EQ(dut.Configure(), BusStatus::kOk);
    ServoStates states;
    ASSERT_EQ(dut.Read(0.0, &states), BusStatus::kOk);
    ASSERT_EQ(device.Take(30).size(), 30u);
    EXPECT_EQ(dut.Read(0.07, &states), baud == 9600 ? BusStatus::kOk : BusStatus::kTimeout) << baud;
  }
}

GTEST_TEST(SerialServoBusTest, AnOutageIsLoggedOnceNotPerTick) {
  std::ostringstream log;
  const auto previous = spdlog::default_logger();
  spdlog::set_default_logger(
      std::make_shared<spdlog::logger>("capture", std::make_shared<spdlog::sinks::ostream_sink_st>(log)));
  const auto name = DeviceName("outage");
  auto device = std::make_unique<test::FakeSerialDevice>(name);
  ServoBusOptions options;
  options.port = name.string();
  options.reconnect_period_s = 0.1;
  SerialServoBus dut(test::MexiCalibration(), options);
  ASSERT_EQ(dut.Configure(), BusStatus::kOk);
  ASSERT_EQ(dut.Activate(0.0), BusStatus::kOk);
  ServoCommands cmd;
  ServoStates states;
  double t = 0.0;
  // 25 Hz ticks: a Write and a Read, the device answering; returns how many calls were kOk
  const auto ticks = [&](int n, bool answer) {
    int ok = 0;
    for (int k = 0; k < n; ++k, t += 0.04) {
      ok += dut.Write(t, cmd) == BusStatus::kOk;
      ok += dut.Read(t, &states) == BusStatus::kOk;
      if (answer && device && dut.connected()) device->AnswerQueries(/*wait_for_queries=*/true);
    }
    return ok;
  };
  EXPECT_EQ(ticks(10, true), 20);
  device.reset();  // unplugged for 1 s: 50 calls see no device
  EXPECT_EQ(ticks(25, false), 0);
  EXPECT_TRUE(dut.in_outage());
  device = std::make_unique<test::FakeSerialDevice>(name);
  const int ok_after = ticks(25, true);
  spdlog::set_default_logger(previous);

  EXPECT_GE(ok_after, 45) << "back within a reconnect period";
  EXPECT_FALSE(dut.in_outage());
  EXPECT_EQ(dut.counters().outages, 1);
  EXPECT_EQ(dut.reconnect_count(), 1);
  const std::string text = log.str();
  const auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("lost"), 1u) << text;
  EXPECT_EQ(count("is back"), 1u) << text;
  EXPECT_EQ(count("ok again"), 1u) << text;
  EXPECT_EQ(count("[warning]"), 1u) << text;
}

GTEST_TEST(SerialServoBusTest, AnOutagesCountsIncludeTheCallThatBeganIt) {
  // the log said "timeout at t = 0.080 s" and then "0 reply timeouts": the counts were taken
  // after the call that began the outage had counted its timeout
  std::ostringstream log;
  const auto previous = spdlog::default_logger();
  spdlog::set_default_logger(
      std::make_shared<spdlog::logger>("capture", std::make_shared<spdlog::sinks::ostream_sink_st>(log)));
  test::FakeSerialDevice device(DeviceName("counts"));
  ServoBusOptions options;
  options.port = DeviceName("counts").string();
  SerialServoBus dut(test::MexiCalibration(), options);
  ASSERT_EQ(dut.Configure(), BusStatus::kOk);
  ServoStates states;
  ASSERT_EQ(dut.Read(0.0, &states), BusStatus::kOk);  // the first queries
  ASSERT_EQ(device.Take(30).size(), 30u);
  EXPECT_EQ(dut.Read(0.08, &states), BusStatus::kTimeout) << "no answer in 55 ms";
  int ok = 0;
  for (int k = 0; k < 17; ++k) {  // answered from now on: 0.64 s of good calls end the outage
    ASSERT_EQ(device.Take(30).size(), 30u);
    device.Send(Replies(1500.0));
    ok += dut.Read(0.12 + 0.04 * k, &states) == BusStatus::kOk;
  }
  spdlog::set_default_logger(previous);
  EXPECT_EQ(ok, 17);
  EXPECT_FALSE(dut.in_outage());
  EXPECT_EQ(dut.counters().reply_timeouts, 1);
  const std::string text = log.str();
  EXPECT_NE(text.find("timeout at t = 0.080 s"), std::string::npos) << text;
  EXPECT_NE(text.find("trouble from t = 0.080 s to 0.080 s: 0 reconnects, 0 writes and 0 query batches skipped "
                      "(line busy), 1 reply timeouts, 0 write timeouts, 0 bad replies"),
            std::string::npos)
      << text;
}

}  // namespace
}  // namespace mexi
