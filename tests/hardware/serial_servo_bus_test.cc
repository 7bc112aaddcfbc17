#include "hardware/serial_servo_bus.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <thread>

#include <gtest/gtest.h>

#include "hardware/pty_firmware_server.h"
#include "hardware/sim_servo_bus.h"
#include "hardware/test_calibration.h"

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
  options.backend = "serial";
  options.port = pty.server().slave_path();
  SerialServoBus dut(test::MexiCalibration(), options);
  ASSERT_EQ(dut.Configure(), BusStatus::kOk);
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(dut.Activate(Now(start)), BusStatus::kOk);
  ServoCommands cmd;
  cmd.target_rad[kPan] = 0.2;
  cmd.velocity_rad_s[kPan] = 2.0;  // 100 ms
  ServoStates states;
  const bool reached = RunUntil(&dut, cmd, &states, start, 3.0, [&] {
    return std::abs(states.position_rad[kPan] - 0.2) < 1e-9;
  });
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
  ASSERT_TRUE(RunUntil(&dut, cmd, &states, start, 2.0,
                       [&] { return std::abs(states.position_rad[kPan] - 0.1) < 1e-9; }));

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
  const bool back = RunUntil(&dut, cmd, &states, start, 3.0, [&] {
    return std::abs(states.position_rad[kPan] + 0.1) < 1e-9;
  });
  EXPECT_TRUE(back);
  EXPECT_EQ(dut.reconnect_count(), 1);
  EXPECT_EQ(second.server().position_qus(0), 5800);
  std::filesystem::remove(link);
}

}  // namespace
}  // namespace mexi
