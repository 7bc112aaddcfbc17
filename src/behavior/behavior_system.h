#pragma once
// The Behavior System (SPEC §5): the behaviour network of config/behavior.yaml, its gains,
// and the motor accumulator. One Tick per 25 Hz frame.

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
  std::vector<std::string> Names() const;

  /// g[b]; set from outside (the Emotion Engine). Setting clamps to [0, 1].
  double gain(std::size_t b) const { return gains_[b]; }
  void set_gain(std::size_t b, double gain);
  std::span<const double> gains() const { return gains_; }
  /// Direct access for the Emotion Engine; values outside [0, 1] are clamped at Tick.
  std::span<double> mutable_gains() { return gains_; }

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
  std::vector<double> gains_;
  MotorAccumulator accumulator_;
};

}  // namespace mexi
