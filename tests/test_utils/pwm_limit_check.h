#pragma once
// Checks PWM frames, as the firmware sends them to the servos, against config/servos.yaml:
// each servo's pulse is 0 (no pulse) or inside its calibrated [min_us, max_us], a channel no
// servo uses sends nothing, the coupled lip limits hold (within 1 qus: each of the two
// positions is rounded to whole qus), and no frame is missing (indices follow each other).
// Thread-safe: a PtyFirmwareServer calls it on its own thread.

#include <cstdint>
#include <cstdio>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "firmware_sim/servo_firmware.h"
#include "hardware/servo_calibration.h"

namespace mexi::test {

struct PwmCheckCounts {
  std::uint64_t frames{0};         // frames checked
  std::uint64_t pulses{0};         // servo pulses checked (frames x servos)
  std::uint64_t violations{0};     // pulses outside their range, stray pulses, coupled limits broken
  std::uint64_t missed_frames{0};  // gaps in the frame indices
};

class PwmLimitCheck {
 public:
  explicit PwmLimitCheck(const ServoCalibration& calibration)
      : calibration_(calibration), firmware_(calibration.ToFirmwareConfig()) {
    for (std::size_t s = 0; s < kServoCount; ++s) used_[calibration.servo(s).channel] = true;
  }

  void Check(const fw::PwmFrame& frame) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (counts_.frames > 0 && frame.index != last_index_ + 1) {
      counts_.missed_frames += frame.index > last_index_ ? frame.index - last_index_ - 1 : 1;
    }
    last_index_ = frame.index;
    ++counts_.frames;
    for (std::size_t s = 0; s < kServoCount; ++s) {
      const ServoChannelCalibration& c = calibration_.servo(s);
      const double pulse_us = frame.pulse_qus[c.channel] / 4.0;
      ++counts_.pulses;
      if (pulse_us != 0.0 && (pulse_us < c.min_us || pulse_us > c.max_us)) {
        Violation(fmt::format("frame {}: {} pulse {} us outside [{}, {}] us", frame.index, c.name, pulse_us, c.min_us,
                              c.max_us));
      }
    }
    for (std::size_t ch = 0; ch < fw::kMaxChannels; ++ch) {
      if (!used_[ch] && frame.pulse_qus[ch] != 0) {
        Violation(fmt::format("frame {}: unused channel {} pulses {} qus", frame.index, ch, frame.pulse_qus[ch]));
      }
    }
    for (std::size_t i = 0; i < firmware_.coupled_limit_count; ++i) {
      const fw::CoupledLimit& l = firmware_.coupled_limits[i];
      const int pa = frame.pulse_qus[l.ch_a];
      const int pb = frame.pulse_qus[l.ch_b];
      if (pa == 0 || pb == 0) continue;  // a limp servo is not held
      const int sum =
          l.sign_a * (pa - firmware_.channels[l.ch_a].home_qus) + l.sign_b * (pb - firmware_.channels[l.ch_b].home_qus);
      if (sum > l.max_sum_qus + 1) {
        Violation(fmt::format("frame {}: coupled limit of channels {} and {}: {} qus > {} qus", frame.index, l.ch_a,
                              l.ch_b, sum, l.max_sum_qus));
      }
    }
  }

  PwmCheckCounts counts() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return counts_;
  }
  /// The first few violations, for the failure message.
  std::string first_violations() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    std::string out;
    for (const std::string& v : messages_) out += v + "\n";
    return out;
  }
  /// "pwm check <what>: N frames, M pulses, V violations, K missed frames", printed to stdout
  /// so the figures show in `ctest -V`.
  void Print(const std::string& what) const {
    const PwmCheckCounts c = counts();
    std::printf("pwm check %s: %llu frames, %llu pulses, %llu violations, %llu missed frames\n", what.c_str(),
                static_cast<unsigned long long>(c.frames), static_cast<unsigned long long>(c.pulses),
                static_cast<unsigned long long>(c.violations), static_cast<unsigned long long>(c.missed_frames));
    std::fflush(stdout);
  }

 private:
  void Violation(std::string message) {
    ++counts_.violations;
    if (messages_.size() < 10) messages_.push_back(std::move(message));
  }

  const ServoCalibration& calibration_;
  const fw::FirmwareConfig firmware_;
  bool used_[fw::kMaxChannels] = {};
  mutable std::mutex mutex_;
  PwmCheckCounts counts_{};
  std::uint32_t last_index_{0};
  std::vector<std::string> messages_;
};

}  // namespace mexi::test
