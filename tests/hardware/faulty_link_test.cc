// FaultyLink on its own, in real time but briefly: a device the test plays behind it, a host
// SerialPort in front.

#include "hardware/faulty_link.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "hardware/serial_port.h"
#include "test_utils/fake_serial_device.h"

namespace mexi {
namespace {

std::filesystem::path Name(const char* what) {
  return std::filesystem::temp_directory_path() / (std::string("mexi_link_") + what + "_" + std::to_string(::getpid()));
}

// what arrives at the host within 100 ms, until n bytes have come
std::vector<std::uint8_t> HostRead(SerialPort* port, std::size_t n) {
  std::vector<std::uint8_t> got;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::milliseconds(100);
  while (got.size() < n && std::chrono::steady_clock::now() < give_up) port->ReadAvailable(&got, 0.005);
  return got;
}

GTEST_TEST(FaultyLinkTest, RelaysBothWaysAndUnplugsUnderTheSameName) {
  test::FakeSerialDevice device(Name("device"));
  FaultyLinkOptions options;
  options.device_path = device.slave_path();
  options.link_path = Name("host").string();
  FaultyLink dut(options);
  ASSERT_TRUE(std::filesystem::exists(dut.link_path()));

  SerialPort host;
  ASSERT_EQ(host.Open(dut.link_path(), 115200), "");
  const std::vector<std::uint8_t> out = {0x84, 0x00, 0x70, 0x2E};
  ASSERT_EQ(host.Write(out, 0.05), SerialPort::Result::kOk);
  EXPECT_EQ(device.Take(out.size()), out) << "host to device";
  device.Send({0x70, 0x17});
  EXPECT_EQ(HostRead(&host, 2), (std::vector<std::uint8_t>{0x70, 0x17})) << "device to host";

  // pulled: the host's pty is gone and so is its name
  dut.Unplug();
  EXPECT_FALSE(dut.plugged());
  EXPECT_FALSE(std::filesystem::exists(dut.link_path()));
  std::vector<std::uint8_t> ignored;
  EXPECT_EQ(host.ReadAvailable(&ignored, 0.01), SerialPort::Result::kGone);
  SerialPort again;
  EXPECT_NE(again.Open(dut.link_path(), 115200), "") << "nothing to open while unplugged";

  // back in: a new pty under the same name, relaying again
  dut.Replug();
  ASSERT_EQ(again.Open(dut.link_path(), 115200), "");
  ASSERT_EQ(again.Write(out, 0.05), SerialPort::Result::kOk);
  EXPECT_EQ(device.Take(out.size()), out);
  EXPECT_EQ(dut.device_error(), "");
  EXPECT_EQ(dut.to_device_stats().bytes_out, 2 * out.size());
}

GTEST_TEST(FaultyLinkTest, FaultsApplyToTheBytesFromThenOn) {
  test::FakeSerialDevice device(Name("device2"));
  FaultyLinkOptions options;
  options.device_path = device.slave_path();
  options.link_path = Name("host2").string();
  options.to_device.drop_probability = 1.0;  // a dead wire
  FaultyLink dut(options);
  SerialPort host;
  ASSERT_EQ(host.Open(dut.link_path(), 115200), "");
  const std::vector<std::uint8_t> out(50, 0x55);
  ASSERT_EQ(host.Write(out, 0.05), SerialPort::Result::kOk);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::milliseconds(100);
  while (dut.to_device_stats().bytes_in < out.size() && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_EQ(dut.to_device_stats().dropped, out.size());
  EXPECT_TRUE(device.Take(0, /*quiet_ms=*/10).empty());

  dut.SetFaults({}, {});
  ASSERT_EQ(host.Write(out, 0.05), SerialPort::Result::kOk);
  EXPECT_EQ(device.Take(out.size()), out);
}

}  // namespace
}  // namespace mexi
