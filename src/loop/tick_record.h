#pragma once
// One record per tick: everything the loop sensed, decided and did in tick k, handed to the
// observers (trace, video, live viewer, sound card, memory sampler). The loop owns one record
// and refills it in place every tick (no allocation once the vectors have their size); an
// observer reads it during OnTick and copies what it keeps.
//
// TickSignals names the record's numbers once per run: the trace's columns come from that list,
// and the scenario's expectations are checked against the same list.

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "common/percept.h"
#include "common/servo_types.h"
#include "hardware/servo_bus.h"
#include "sim/ground_truth.h"

namespace mexi {

struct EyeResult;

/// Seconds spent in each stage (of one tick, or summed over a run).
struct LoopTimes {
  double render_s = 0, perception_s = 0, model_s = 0, speech_s = 0, firmware_s = 0, physics_s = 0;
  LoopTimes& operator+=(const LoopTimes& o);
};

/// What the speech part of the command source did this tick.
struct SpeechSample {
  double opening = 0.0;   // the mouth's opening for this tick's audio, 0..1
  bool speaking = false;  // an utterance is playing at the tick's time
};

struct TickRecord {
  int k = 0;
  double t_s = 0.0;  // the tick's start; everything below is as of t_s unless said otherwise

  // read: the eye images (shallow: valid until the next tick) and the simulator's truth
  cv::Mat left_eye, right_eye;
  std::vector<ActorTruth> truth;  // scene actor order

  // perceive: the fused percepts and each eye's findings (for overlays; null without perception)
  PerceptFrame percepts;
  const EyeResult* left_seen = nullptr;
  const EyeResult* right_seen = nullptr;

  // decide: the model tower's signals (ModelTower::signal_names order) and speech
  std::vector<double> model_signals;
  std::optional<SpeechSample> speech;  // none when the run does not speak
  ServoCommands commands;              // what was written to the servos at t_s

  // write: the servos at t_s, and how the bus answered during the tick
  std::array<double, kServoCount> position_rad{};  // joint angles (simulated servos)
  std::array<double, kServoCount> pulse_us{};      // PWM in force (sim) or read back (others)
  BusStatus bus_status = BusStatus::kOk;

  LoopTimes times;  // this tick's stage times
};

/// The names of a run's per-tick signals (SPEC §8 trace columns) and how a record fills them.
class TickSignals {
 public:
  /// `actor_names`: the scene's actors in order; `model_signal_names`: the model tower's.
  TickSignals(const std::vector<std::string>& actor_names, const std::vector<std::string>& model_signal_names);

  const std::vector<std::string>& names() const { return names_; }
  /// Fills `values` (size of names()) from a record; NaN where a value is absent (no percept
  /// of a type: its distance and azimuth; no speech). No allocation.
  void Fill(const TickRecord& record, std::span<double> values) const;

  /// Where the model signals start in names(), and how many there are.
  std::size_t model_offset() const { return model_offset_; }
  std::size_t model_count() const { return model_count_; }

 private:
  std::vector<std::string> names_;
  std::size_t actor_count_ = 0;
  std::size_t model_offset_ = 0, model_count_ = 0;
};

}  // namespace mexi
