#pragma once
// The Behavior System (SPEC §5): the behaviour network of config/behavior.yaml, its gains,
// and the motor accumulator. One Tick per 25 Hz frame.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "behavior/accumulator.h"
#include "behavior/behavior.h"
#include "behavior/behavior_factory.h"

namespace mexi {

/// The parsed `behaviors:` list, in listing order (the accumulator's tie-break order).
struct BehaviorSystemConfig {
  std::vector<BehaviorSpec> behaviors;
  double switch_margin = 0.0;  // the motor accumulator's hysteresis (MotorAccumulator); 0 = the paper's rule
};

/// Parses the root of a behavior.yaml document. @throws InputError with the line.
BehaviorSystemConfig ParseBehaviorSystemConfig(const YAML::Node& root, const std::string& file);
/// Loads and parses a behavior.yaml file. @throws InputError.
BehaviorSystemConfig LoadBehaviorSystemConfig(const std::string& path);

class BehaviorSystem {
 public:
  /// Builds one behaviour per entry with `factory`. @throws InputError (bad entries,
  /// duplicate names, gains outside [0, 1]).
  explicit BehaviorSystem(const BehaviorSystemConfig& config,
                          const BehaviorFactory& factory = MakeDefaultBehaviorFactory());

  /// Ticks every behaviour, then the accumulator with the current gains. No allocation.
  void Tick(const BehaviorInput& in);

  std::size_t size() const { return behaviors_.size(); }
  const std::string& name(std::size_t b) const { return behaviors_[b]->name(); }
  /// The index of a behaviour by name, or nullopt.
  std::optional<std::size_t> Find(std::string_view name) const;
  const Behavior& behavior(std::size_t b) const { return *behaviors_[b]; }
  /// For wiring a behaviour to what lies outside the tower (Speak and its SpeechPort).
  Behavior& behavior(std::size_t b) { return *behaviors_[b]; }
  std::vector<std::string> Names() const;

  /// g[b]; set from outside (the Emotion Engine). Setting clamps to [0, 1]; a NaN or
  /// infinite gain is refused: the gain holds its last value (counted, logged).
  double gain(std::size_t b) const { return gains_[b]; }
  void set_gain(std::size_t b, double gain);
  std::span<const double> gains() const { return gains_; }
  /// Direct access for the Emotion Engine; AcceptGains (and Tick) clamp what is written to
  /// [0, 1] and put the last accepted value back where it is NaN or infinite.
  std::span<double> mutable_gains() { return gains_; }
  /// Checks the gains written through mutable_gains(). No allocation.
  void AcceptGains(double t_s);

  /// Values refused at the boundary so far (docs/model-tower.md §2): NaN or infinite votes,
  /// nominal values, velocities and LED votes the behaviours emitted (dropped for that tick)
  /// plus NaN or infinite gains (held). For the run summary.
  std::uint64_t rejected_values() const { return accumulator_.rejected_values() + rejected_gains_; }
  /// The part of rejected_values() that were gains.
  std::uint64_t rejected_gains() const { return rejected_gains_; }

  /// Outputs of the last Tick.
  const ServoCommands& commands() const { return accumulator_.commands(); }
  std::span<const double> influence() const { return accumulator_.influence(); }
  std::span<const double> max_vote() const { return accumulator_.max_vote(); }
  std::span<const double> max_weight() const { return accumulator_.max_weight(); }
  const BehaviorOutput& output(std::size_t b) const { return outputs_[b]; }
  const MotorAccumulator& accumulator() const { return accumulator_; }

  /// Sets what servos hold before any behaviour has weight.
  void ResetHold(const ServoCommands& hold) { accumulator_.ResetHold(hold); }

 private:
  std::vector<std::unique_ptr<Behavior>> behaviors_;
  std::vector<BehaviorOutput> outputs_;
  // counts a behaviour's refused values: logs the first, then at 10, 100, 1000, ...
  struct WarnCounter {
    std::uint64_t count = 0;
    std::uint64_t next_log = 1;
    bool Add(std::uint64_t n);  // true when this crosses the next count to log
  };

  std::vector<double> gains_;
  std::vector<double> accepted_gains_;  // the last finite gain of each behaviour
  std::uint64_t rejected_gains_ = 0;
  double last_t_s_ = 0.0;  // of the last Tick, for the log
  std::vector<WarnCounter> value_warnings_;
  std::vector<WarnCounter> gain_warnings_;
  MotorAccumulator accumulator_;
};

}  // namespace mexi
