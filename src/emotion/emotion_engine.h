#pragma once
// The Emotion Engine (SPEC §6, paper §5): emotions and drives, and the feedback loop that
// configures the Behavior System's gains from them and evaluates the influence vector.
//
// One Update per tick, in this order (all from the start-of-tick state, so the result does
// not depend on the order of the config lists):
//   1. Evaluation    influence vector -> which behaviours dominate; drive satisfaction;
//                    emotion decay switched on; dominance-start events
//   2. Excitation    rates: drives +excitation -satisfaction, emotions -decay +stimuli
//                    +interdependencies; summed (cooperative), events set values
//   3. integration   strength += rate * dt, clamped; sets applied
//   4. Configuration gains: emotions at/above threshold -> gain_on, else fall; drives
//                    at/above upper -> rise, at/below lower -> fall; conflicts by priority

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "behavior/behavior.h"
#include "emotion/emotion_params.h"
#include "common/percept.h"

namespace mexi {

class BehaviorSystem;

/// What the engine needs to know about a behaviour: its name and its primary mode (picks
/// the dominance rule).
struct BehaviorInfo {
  std::string name;
  VoteMode mode = VoteMode::kCooperative;
};

/// The Behavior System's report of one tick, indexed like the behaviour list.
struct BehaviorFeedback {
  std::span<const double> influence;  // I[b]
  std::span<const double> max_vote;   // max over servos of v[s,b]
};

/// Where a drive's satisfying gains are heading.
enum class GainTrend : int { kFalling = -1, kHolding = 0, kRising = 1 };

/// The mutable state, separate from the immutable EmotionParams.
struct EmotionState {
  std::vector<double> emotion;        // strength per emotion, [0, 1]
  std::vector<bool> decay_on;         // Evaluation switched the negative excitation on
  std::vector<double> drive;          // strength per drive, [-1, 1]
  std::vector<GainTrend> trend;       // per drive
  std::vector<bool> drive_satisfied;  // a satisfying behaviour dominated this tick
  double exploration = 0.0;           // 1 while no homeostatic drive is being satisfied
  std::vector<bool> dominates;        // per behaviour, this tick
  std::vector<double> condition_since_s;  // per stimulus; NaN while its condition is false
  std::vector<double> last_dominated_s;   // per behaviour; NaN = never
  std::vector<double> dominance_gap_s;    // per behaviour: time without dominating before
                                          // its latest start (inf for the first)
};

class EmotionEngine {
 public:
  /// Resolves every name of `params` against `behaviors`. @throws InputError (file and
  /// line of the entry) for unknown names, duplicates, a behaviour managed twice.
  EmotionEngine(EmotionParams params, std::vector<BehaviorInfo> behaviors);
  /// Convenience: the behaviours of a BehaviorSystem.
  EmotionEngine(EmotionParams params, const BehaviorSystem& behaviors);

  /// Back to the initial strengths.
  void Reset();

  /// Advances one tick of dt_s ending at t_s and writes the gains of the behaviours it
  /// manages into `gains` (indexed like the behaviour list; others are left alone).
  /// No allocation.
  void Update(double t_s, double dt_s, const PerceptFrame& percepts,
              const BehaviorFeedback& feedback, std::span<double> gains);

  const EmotionParams& params() const { return params_; }
  const EmotionState& state() const { return state_; }

  std::size_t emotion_count() const { return params_.emotions.size(); }
  const std::string& emotion_name(std::size_t e) const { return params_.emotions[e].name; }
  double emotion(std::size_t e) const { return state_.emotion[e]; }
  std::size_t drive_count() const { return params_.drives.size(); }
  const std::string& drive_name(std::size_t d) const { return params_.drives[d].name; }
  double drive(std::size_t d) const { return state_.drive[d]; }
  double exploration() const { return state_.exploration; }

  /// A strength by name: an emotion, a drive, or the exploration drive. NaN when unknown.
  double Strength(std::string_view name) const;

  /// Trace columns: "emotion.<name>" per emotion, then "drive.<name>" per drive, then
  /// "drive.<exploration name>".
  const std::vector<std::string>& signal_names() const { return signal_names_; }
  /// Fills `values` (size of signal_names()) with the current strengths.
  void ReadSignals(std::span<double> values) const;

 private:
  struct Stimulus {
    std::size_t emotion;
    std::size_t target;  // behaviour (dominance_start) or drive (drive_*)
  };
  bool Condition(std::size_t k, const PerceptFrame& percepts) const;

  EmotionParams params_;
  std::vector<BehaviorInfo> behaviors_;
  // resolved indices
  std::vector<std::vector<std::size_t>> emotion_behaviors_;
  std::vector<std::vector<std::size_t>> drive_behaviors_;
  std::vector<std::size_t> exploration_behaviors_;
  std::vector<Stimulus> stimuli_;
  std::vector<std::pair<std::size_t, std::size_t>> links_;  // (from, to)
  std::vector<std::string> signal_names_;

  EmotionState state_;
  // scratch, sized at construction
  std::vector<double> rate_;
  std::vector<double> set_;
  std::vector<bool> started_;
  std::vector<bool> prev_dominates_;
};

}  // namespace mexi
