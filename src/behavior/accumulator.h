#pragma once
// The motor accumulator S of SPEC §5 / paper §4.2: merges the output vectors of B motor
// behaviours, weighted by their gains, into one nominal value per servo and an influence
// value per behaviour.

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "behavior/behavior.h"
#include "common/servo_types.h"

namespace mexi {

/// Per servo s:
///  - w[s,b] = g[b] * v[s,b]; behaviours ranked by w (ties: the one listed first wins);
///  - top competitive (and w > 0): r[s] = c[s,top], i[s,top] = 1, all other i = 0;
///  - else r[s] = lower weighted median of the cooperative nominal values with w > 0
///    (sorted by value, ties in value by listing order; the first value where the
///    cumulative weight reaches half the total), i[s,b] = w[s,b] / sum w over them;
///  - no w > 0: r[s] and its velocity hold their last values, all i = 0.
/// Velocity: the winner's, or the w-weighted mean of the cooperative velocities.
/// I[b] = median of i[s,b] over the servos with v[s,b] > 0 (mean of the two middle values
/// for an even count), 0 when b votes on no servo.
/// LEDs: the pattern of the behaviour with the largest g[b] * led_vote[b] > 0 (ties: listed
/// first); none: hold the last pattern.
/// Allocates only in the constructor.
class MotorAccumulator {
 public:
  explicit MotorAccumulator(std::size_t behavior_count);

  /// Merges `outputs` (one per behaviour, listing order) with `gains` (same size).
  void Accumulate(std::span<const BehaviorOutput> outputs, std::span<const double> gains);

  std::size_t behavior_count() const { return behavior_count_; }
  /// R plus velocities and LEDs of the last Accumulate.
  const ServoCommands& commands() const { return commands_; }
  /// I[b].
  std::span<const double> influence() const { return influence_; }
  /// i[s,b].
  double servo_influence(std::size_t s, std::size_t b) const {
    return servo_influence_[s * behavior_count_ + b];
  }
  /// max over servos of v[s,b] and of w[s,b] (the trace's `vote` and `weight`).
  std::span<const double> max_vote() const { return max_vote_; }
  std::span<const double> max_weight() const { return max_weight_; }
  /// index of the behaviour ranked first on servo s, or -1 when no weight was > 0.
  int top(std::size_t s) const { return top_[s]; }

  /// Sets the values held when no behaviour has weight (e.g. the servos' start position).
  void ResetHold(const ServoCommands& hold) { commands_ = hold; }

 private:
  void AccumulateServo(std::size_t s, std::span<const BehaviorOutput> outputs,
                       std::span<const double> gains);

  std::size_t behavior_count_;
  ServoCommands commands_{};
  std::vector<double> influence_;
  std::vector<double> servo_influence_;  // S x B, row-major by servo
  std::vector<double> max_vote_;
  std::vector<double> max_weight_;
  std::array<int, kServoCount> top_{};
  std::vector<std::size_t> order_;  // scratch: cooperative behaviours sorted by value
};

}  // namespace mexi
