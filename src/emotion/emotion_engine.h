#pragma once
// The Emotion Engine (SPEC §6, paper §5): emotions and drives, and the feedback loop that
// configures the Behavior System's gains from them and evaluates the influence vector.
//
// Paper §5.2: "the Excitation, Configuration and Evaluation components are realized like the
// Behavior System". So here each component is a set of behaviours that vote on channels,
// merged by a ChannelAccumulator (src/behavior/vote_channel.h, the motor accumulator's rule).
// Its behaviours are built from the entries of config/emotion.yaml (one or more per entry), so
// a new drive, emotion or rule is a config entry. One Update per tick, in this order (all from
// the start-of-tick state, so the result does not depend on the order of the config lists):
//   0. dominance     influence vector I -> which behaviours dominate (the Evaluation's input)
//   1. Excitation    channels: one rate per emotion and drive; weighted sum of
//                    +excitation (drives), -decay (emotions, switched on by Evaluation)
//   2. Evaluation    channels: one strength per emotion and drive; weighted sum of the held
//                    strength, the excitation rates, satisfaction while a satisfier dominates,
//                    stimuli and interdependencies (times dt); competitive "set" stimuli win
//   3. conflict      one competitive channel: each needy drive with something to act on
//                    votes 1/priority, so the fixed priority decides (paper §5.2)
//   4. Configuration channels: one gain per managed behaviour; emotions shown -> gain_on at
//                    once (competitive), else fall; drives rise/fall at their rates (the
//                    votes' velocities), the exploration drive holds its gain

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "behavior/behavior.h"
#include "behavior/vote_channel.h"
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
  std::vector<double> emotion;            // strength per emotion, [0, 1]
  std::vector<bool> decay_on;             // Evaluation switched the negative excitation on
  std::vector<double> drive;              // strength per drive, [-1, 1]
  std::vector<GainTrend> trend;           // per drive
  std::vector<bool> drive_satisfied;      // a satisfying behaviour dominated this tick
  double exploration = 0.0;               // 1 while no homeostatic drive is being satisfied
  std::vector<bool> dominates;            // per behaviour, this tick
  std::vector<double> condition_since_s;  // per stimulus; NaN while its condition is false
  std::vector<double> last_dominated_s;   // per behaviour; NaN = never
  std::vector<double> dominance_gap_s;    // per behaviour: time without dominating before
                                          // its latest start (inf for the first)
};

/// What a behaviour of a component does with its channel (how it votes).
enum class ComponentRule : std::uint8_t {
  // excitation (rates)
  kDriveExcitation,   // drive: +excitation_per_s, always
  kEmotionBaseDecay,  // emotion: -base_decay_per_s, always
  kEmotionDecay,      // emotion: -decay_per_s while Evaluation has switched it on
  // evaluation (strengths)
  kStimulusSet,      // competitive: set_to when the stimulus starts to hold
  kHold,             // the strength at the start of the tick
  kExcite,           // the channel's excitation rate * dt
  kSatisfy,          // drive: -satisfaction_per_s * dt while a satisfier dominates
  kStimulusRate,     // rate_per_s * dt while the stimulus holds
  kInterdependency,  // rate_per_s * dt, vote = strength of `from`
  // conflict (one channel)
  kDriveClaim,  // competitive, vote 1 / priority while needy and actionable
  // configuration (gains)
  kEmotionShows,      // competitive: gain_on at once while at/above threshold
  kEmotionFades,      // 0 at gain_fall_per_s while below
  kDriveRaises,       // 1 at gain_rise_per_s while the drive's gains rise
  kDriveLowers,       // 0 at gain_fall_per_s while they fall
  kExplorationHolds,  // competitive: the exploration gain
};

/// A behaviour of one of the engine's components.
struct ComponentBehavior {
  std::string name;  // e.g. "excite.communication", "stimulus.anger.percept"
  ComponentRule rule = ComponentRule::kHold;
  std::size_t channel = 0;
  std::size_t source = 0;  // the emotion, drive or stimulus (index into its config list)
  double gain = 1.0;
};

/// One component: its channels, behaviours and accumulator.
struct EngineComponent {
  EngineComponent(std::string name, std::vector<std::string> channels, std::vector<ComponentBehavior> behaviors,
                  CooperativeMerge merge);
  std::string name;
  std::vector<std::string> channel_names;
  std::vector<ComponentBehavior> behaviors;
  std::vector<double> gains;  // g per behaviour
  ChannelAccumulator accumulator;
  /// Index of a behaviour by name, or -1.
  int Find(std::string_view behavior) const;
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
  void Update(double t_s, double dt_s, const PerceptFrame& percepts, const BehaviorFeedback& feedback,
              std::span<double> gains);

  const EmotionParams& params() const { return params_; }
  /// The components (for tests and docs): their behaviours and last accumulator outputs.
  const EngineComponent& excitation() const { return *excitation_; }
  const EngineComponent& evaluation() const { return *evaluation_; }
  const EngineComponent& conflict() const { return *conflict_; }
  const EngineComponent& configuration() const { return *configuration_; }
  /// The Behavior System behaviour behind configuration channel c.
  std::size_t configured_behavior(std::size_t c) const { return configured_[c]; }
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
  // construction: names checked, every name resolved to an index, the components built
  std::size_t BehaviorIndex(const std::string& name, int line) const;
  void CheckNamesAndPriorities() const;
  void ResolveGainOwners();
  void BuildComponents();
  std::vector<ComponentBehavior> ExcitationBehaviors() const;
  std::vector<ComponentBehavior> EvaluationBehaviors(const std::vector<std::string>& channels) const;
  std::vector<ComponentBehavior> ConfigurationBehaviors() const;
  void EvaluateDominance(double t_s, const BehaviorFeedback& feedback);
  void UpdateStimuli(double t_s, double dt_s, const PerceptFrame& percepts);
  void RunExcitation();
  void RunEvaluation(double dt_s);
  int RunConflict(const BehaviorFeedback& feedback);
  void RunConflictAndConfiguration(double dt_s, const BehaviorFeedback& feedback, std::span<double> gains);
  GainTrend TrendOf(std::size_t d, int winner, const BehaviorFeedback& feedback) const;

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
  std::vector<std::size_t> configured_;  // configuration channel -> Behavior System index
  std::unique_ptr<EngineComponent> excitation_, evaluation_, conflict_, configuration_;
  // scratch, sized at construction
  std::vector<bool> stimulus_active_;   // per stimulus: it holds (and has held after_s)
  std::vector<bool> stimulus_started_;  // per stimulus: it started to hold this tick
  std::vector<bool> started_;
  std::vector<bool> prev_dominates_;
};

}  // namespace mexi
