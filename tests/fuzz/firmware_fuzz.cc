// libFuzzer target: the Action Control firmware's protocol parser and ramps, fed byte by byte.
//
// Input: one header byte, then the bytes on the wire. Header bits 0-1 pick the time between
// bytes (87 us = 115200 baud, 1 ms, 20 ms = a PWM frame, 600 ms = past the watchdog), bits 2-3
// one of four firmware configs. After every byte and at the end: every channel's pulse is 0
// (off) or inside its limits, unused channels send nothing, coupled limits hold, replies stay
// bounded. Anything else (a crash, a sanitizer report) is a bug.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "firmware_sim/firmware_config.h"
#include "firmware_sim/servo_firmware.h"

namespace {

namespace fw = mexi::fw;

constexpr std::array<std::uint64_t, 4> kByteGapUs = {87, 1000, 20000, 600000};

void Check(bool ok, const char* what, std::size_t ch, unsigned value) {
  if (ok) return;
  std::fprintf(stderr, "firmware_fuzz: %s (channel %zu, value %u)\n", what, ch, value);
  std::abort();
}

fw::FirmwareConfig MakeConfig(int variant) {
  fw::FirmwareConfig c;
  c.channel_count = 15;
  for (std::size_t ch = 0; ch < c.channel_count; ++ch) {
    // ranges differ per channel so a mixed-up channel shows
    const auto lo = static_cast<std::uint16_t>(4000 + 80 * ch);
    const auto hi = static_cast<std::uint16_t>(8000 - 60 * ch);
    c.channels[ch] = {lo, hi, static_cast<std::uint16_t>((lo + hi) / 2)};
  }
  switch (variant) {
    case 0:  // MEXI: lips coupled (lower - upper <= limit)
      c.coupled_limit_count = 2;
      c.coupled_limits[0] = {11, -1, 13, 1, 400};
      c.coupled_limits[1] = {12, -1, 14, 1, 0};
      break;
    case 1:  // as a bare Maestro: channels start off
      c.start_at_home = false;
      c.coupled_limit_count = 1;
      c.coupled_limits[0] = {0, 1, 1, 1, 200};
      break;
    case 2:  // every channel a Mini Maestro 24 has, full 14-bit range, no watchdog
      c.channel_count = 24;
      for (std::size_t ch = 0; ch < 24; ++ch) c.channels[ch] = {1, fw::kMaxTargetQus, 6000};
      c.watchdog_timeout_us = 0;
      break;
    default:  // tight ranges, slow home, short watchdog
      for (std::size_t ch = 0; ch < c.channel_count; ++ch) c.channels[ch] = {5990, 6010, 6000};
      c.watchdog_timeout_us = 30000;
      c.home_speed = 1;
      c.device_number = 0;
      break;
  }
  return c;
}

void CheckInvariants(const fw::ServoFirmware& f, const fw::FirmwareConfig& c) {
  const fw::PwmFrame& frame = f.pwm_frame();
  for (std::size_t ch = 0; ch < fw::kMaxChannels; ++ch) {
    const unsigned p = frame.pulse_qus[ch];
    if (ch >= c.channel_count) {
      Check(p == 0, "pulse on an unused channel", ch, p);
      continue;
    }
    Check(p == 0 || (p >= c.channels[ch].min_qus && p <= c.channels[ch].max_qus), "pulse outside the limits", ch, p);
    const unsigned pos = f.position_qus(ch);
    Check(pos == 0 || (pos >= c.channels[ch].min_qus && pos <= c.channels[ch].max_qus), "position outside the limits",
          ch, pos);
  }
  for (std::size_t i = 0; i < c.coupled_limit_count; ++i) {
    const fw::CoupledLimit& l = c.coupled_limits[i];
    const int pa = frame.pulse_qus[l.ch_a], pb = frame.pulse_qus[l.ch_b];
    if (pa == 0 || pb == 0) continue;  // an unpowered servo is not held
    const int sum = l.sign_a * (pa - c.channels[l.ch_a].home_qus) + l.sign_b * (pb - c.channels[l.ch_b].home_qus);
    Check(sum <= l.max_sum_qus + 2, "coupled limit exceeded", l.ch_a, static_cast<unsigned>(sum));  // qus rounding
  }
  Check(f.tx_pending() <= fw::ServoFirmware::kTxCapacity, "reply queue overflow", 0,
        static_cast<unsigned>(f.tx_pending()));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint64_t gap_us = kByteGapUs[data[0] & 3];
  const fw::FirmwareConfig config = MakeConfig((data[0] >> 2) & 3);
  if (fw::ValidateConfig(config) != fw::ConfigStatus::kOk) std::abort();  // the harness's own mistake

  fw::ServoFirmware firmware(config);
  std::uint64_t now_us = 1000000;
  firmware.Reset(now_us);
  CheckInvariants(firmware, config);
  std::array<std::uint8_t, 16> replies{};
  for (std::size_t i = 1; i < size; ++i) {
    now_us += gap_us;
    firmware.ReceiveByte(data[i], now_us);
    CheckInvariants(firmware, config);
    // the host reads replies now and then, not always
    if (data[i] & 1) firmware.ReadTx(replies.data(), replies.size());
  }
  // let the ramps and the watchdog play out: 1 s in 20 ms steps (the watchdog fires at 0.5 s)
  for (int k = 0; k < 50; ++k) {
    now_us += 20000;
    firmware.AdvanceTo(now_us);
    CheckInvariants(firmware, config);
  }
  return 0;
}
