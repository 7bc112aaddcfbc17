#pragma once
// A motor behaviour of the Behavior System (SPEC §5, paper §4.2): every tick it emits, for
// each of the 15 servos, a nominal value, a vote, a mode and a velocity.

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "common/servo_names.h"
#include "common/servo_types.h"
#include "common/percept.h"

namespace mexi {

class SpeechPort;

/// How the accumulator treats a behaviour's output on one servo.
enum class VoteMode : std::uint8_t { kCooperative, kCompetitive };

/// One entry of a behaviour's output vector C_b: the triplet (c, v, m) plus a velocity.
struct ServoVote {
  double nominal_rad = 0.0;                // c[s,b]
  double vote = 0.0;                       // v[s,b] in [0, 1]; 0 = no say on this servo
  VoteMode mode = VoteMode::kCooperative;  // m[s,b]
  double velocity_rad_s = 0.0;             // speed for the Action Control; 0 = unlimited
};

/// Everything a behaviour emits in one tick.
struct BehaviorOutput {
  std::array<ServoVote, kServoCount> servo{};
  // an eyebrow pattern with its own vote (expression behaviours); led_vote 0 = none
  double led_vote = 0.0;
  LedLevels led_level{};
};

/// What a behaviour sees in one tick.
struct BehaviorInput {
  double t_s = 0.0;                                // simulated time
  double dt_s = 0.0;                               // time since the previous tick
  const PerceptFrame* percepts = nullptr;          // never null inside Tick
  std::array<double, kServoCount> position_rad{};  // current servo angles
};

/// Base of all motor behaviours. A behaviour is built from its config entry by the
/// BehaviorFactory; its gain g[b] lives in the BehaviorSystem and is set from outside.
class Behavior {
 public:
  explicit Behavior(std::string name) : name_(std::move(name)) {}
  virtual ~Behavior() = default;
  Behavior(const Behavior&) = delete;
  Behavior& operator=(const Behavior&) = delete;

  /// The instance name used in the trace (`behavior.<Name>.*`) and by the Emotion Engine.
  const std::string& name() const { return name_; }

  /// Computes this tick's output; clears `out` first so a behaviour only writes the servos
  /// it votes on. Must not allocate.
  void Tick(const BehaviorInput& in, BehaviorOutput* out) {
    *out = BehaviorOutput{};
    Compute(in, out);
  }

  /// The mode of the servos this behaviour usually votes on (used by Evaluation to pick
  /// the dominance rule).
  virtual VoteMode primary_mode() const = 0;

  // speech: the behaviours' nominal values are for the mechanics and the audio output (paper
  // §3); only a behaviour that speaks overrides these two
  /// The utterances (config/speech.yaml triggers) this behaviour may say.
  virtual std::vector<std::string> utterances() const { return {}; }
  /// Connects the run's voice (null: disconnects); false for a behaviour that does not speak.
  /// @throws InputError for a cue that names an unknown behaviour or emotion.
  virtual bool ConnectSpeech(SpeechPort* /*port*/) { return false; }

 protected:
  virtual void Compute(const BehaviorInput& in, BehaviorOutput* out) = 0;

 private:
  std::string name_;
};

}  // namespace mexi
