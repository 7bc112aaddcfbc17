// Firmware micro-benchmarks (targets): one 1 kHz tick for 15 moving channels
// (<= 2 us) and protocol parsing (>= 10 MB/s).
//   build-fw/bench/mexi_micro_bench --benchmark_filter='Firmware|Parser'

#include <cstdint>
#include <vector>

#include <benchmark/benchmark.h>

#include "firmware_sim/command_parser.h"
#include "firmware_sim/servo_firmware.h"

namespace mexi::fw {
namespace {

FirmwareConfig BenchConfig() {
  FirmwareConfig c;
  c.channel_count = 15;
  for (std::size_t ch = 0; ch < 15; ++ch) c.channels[ch] = {4000, 8000, 6000};
  c.coupled_limit_count = 2;
  c.coupled_limits[0] = {13, 1, 11, -1, 300};
  c.coupled_limits[1] = {14, -1, 12, 1, 300};
  c.watchdog_timeout_us = 500000;
  return c;
}

// Set Multiple Targets for all 15 channels, alternating ends
std::vector<std::uint8_t> AllTargets(bool high) {
  std::vector<std::uint8_t> b = {kCmdSetMultipleTargets, 15, 0};
  for (int ch = 0; ch < 15; ++ch) {
    const std::uint16_t t = ((ch % 2 == 0) == high) ? 7800 : 4200;
    b.push_back(Lo7(t));
    b.push_back(Hi7(t));
  }
  return b;
}

// a mixed stream as the host sends it each 40 ms tick
std::vector<std::uint8_t> HostStream() {
  std::vector<std::uint8_t> s;
  for (int rep = 0; rep < 64; ++rep) {
    for (std::uint8_t ch = 0; ch < 15; ++ch) {
      s.insert(s.end(), {kCmdSetSpeed, ch, Lo7(40), Hi7(40)});
    }
    const auto t = AllTargets(rep % 2 == 0);
    s.insert(s.end(), t.begin(), t.end());
    s.insert(s.end(), {kCmdSetLedLevels, 8, 0, 1, 2, 3, 4, 5, 6, 7, 8});
    for (std::uint8_t ch = 0; ch < 15; ++ch) s.insert(s.end(), {kCmdGetPosition, ch});
  }
  return s;
}

void BM_FirmwareTick15Channels(benchmark::State& state) {
  ServoFirmware fw(BenchConfig());
  std::uint64_t t = 0;
  const auto high = AllTargets(true);
  const auto low = AllTargets(false);
  for (std::uint8_t ch = 0; ch < 15; ++ch) {
    for (std::uint8_t b : {kCmdSetSpeed, ch, Lo7(30), Hi7(30), kCmdSetAcceleration, ch, Lo7(6), Hi7(6)}) {
      fw.ReceiveByte(b, t);
    }
  }
  std::uint64_t n = 0;
  for (auto _ : state) {
    // every second, new targets (ramps with speed and acceleration limits, never idle)
    if (n++ % 1000 == 0) {
      for (std::uint8_t b : ((n / 1000) % 2 ? high : low)) fw.ReceiveByte(b, t);
    }
    t += ServoFirmware::kTickPeriodUs;
    fw.Tick(t);
    benchmark::DoNotOptimize(fw.pwm_frame());
  }
  benchmark::DoNotOptimize(fw.position_qus(0));
}
BENCHMARK(BM_FirmwareTick15Channels);

void BM_ParserThroughput(benchmark::State& state) {
  const std::vector<std::uint8_t> stream = HostStream();
  CommandParser parser(15);
  std::uint32_t commands = 0;
  for (auto _ : state) {
    for (std::uint8_t b : stream) commands += parser.Feed(b).command_ready;
  }
  benchmark::DoNotOptimize(commands);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * stream.size()));
}
BENCHMARK(BM_ParserThroughput);

void BM_FirmwareReceiveThroughput(benchmark::State& state) {
  // parse and execute (replies drained), at one time stamp: the byte path alone
  const std::vector<std::uint8_t> stream = HostStream();
  ServoFirmware fw(BenchConfig());
  std::uint8_t reply[ServoFirmware::kTxCapacity];
  for (auto _ : state) {
    for (std::uint8_t b : stream) {
      fw.ReceiveByte(b, 0);
      if (fw.tx_pending() > 32) fw.ReadTx(reply, sizeof(reply));
    }
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * stream.size()));
}
BENCHMARK(BM_FirmwareReceiveThroughput);

}  // namespace
}  // namespace mexi::fw
