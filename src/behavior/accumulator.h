#pragma once
// The motor accumulator S of SPEC §5 / paper §4.2: merges the output vectors of B motor
// behaviours, weighted by their gains, into one nominal value per servo and an influence
// value per behaviour.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "behavior/behavior.h"
#include "behavior/vote_channel.h"
#include "common/servo_types.h"

namespace mexi {

/// Per servo s, the rule of AccumulateChannel (vote_channel.h) with the weighted median:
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
///
/// Values that cannot be used are caught here, at the boundary (docs/model-tower.md §2): a
/// vote, gain, weight, nominal value or velocity that is NaN or infinite drops that
/// behaviour's contribution to that servo for the tick (as if it had not voted; a servo left
/// without any holds its last command), likewise a non-finite LED vote; each is counted.
/// Finite values are brought into range: gains and votes to [0, 1], nominal values to
/// [-kMaxNominalRad, kMaxNominalRad], velocities to [0, kMaxVelocityRadS]. So the commands are
/// always finite and within those limits.
/// Allocates only in the constructor.
class MotorAccumulator {
 public:
  /// The widest nominal value and velocity a command can carry (the config readers' bounds).
  static constexpr double kMaxNominalRad = 3.2;
  static constexpr double kMaxVelocityRadS = 100.0;

  /// Which value of a behaviour's output was dropped.
  enum class Field : std::uint8_t { kVote, kGain, kNominal, kVelocity, kLedVote };
  struct Rejection {
    Field field = Field::kVote;
    std::size_t servo = 0;  // kServoCount for the LED vote and the gain
    double value = 0.0;
  };

  /// `switch_margin`: a servo's winner keeps it until another's weight exceeds its own by more
  /// than this (0: the paper's rule, rank by weight alone every tick).
  explicit MotorAccumulator(std::size_t behavior_count, double switch_margin = 0.0);

  /// Merges `outputs` (one per behaviour, listing order) with `gains` (same size).
  void Accumulate(std::span<const BehaviorOutput> outputs, std::span<const double> gains);

  std::size_t behavior_count() const { return behavior_count_; }
  /// R plus velocities and LEDs of the last Accumulate.
  const ServoCommands& commands() const { return commands_; }
  /// I[b].
  std::span<const double> influence() const { return influence_; }
  /// i[s,b].
  double servo_influence(std::size_t s, std::size_t b) const { return servo_influence_[s * behavior_count_ + b]; }
  /// max over servos of v[s,b] and of w[s,b] (the trace's `vote` and `weight`).
  std::span<const double> max_vote() const { return max_vote_; }
  std::span<const double> max_weight() const { return max_weight_; }
  /// index of the behaviour ranked first on servo s, or -1 when no weight was > 0.
  int top(std::size_t s) const { return top_[s]; }

  /// Sets the values held when no behaviour has weight (e.g. the servos' start position);
  /// a non-finite value becomes 0 (home).
  void ResetHold(const ServoCommands& hold);

  /// Non-finite values dropped so far: in all, and behaviour b's.
  std::uint64_t rejected_values() const { return rejected_total_; }
  std::uint64_t rejected_values(std::size_t b) const { return rejected_[b]; }
  /// How many of behaviour b's values the last Accumulate dropped, and the first of them.
  std::uint32_t rejected_last(std::size_t b) const { return rejected_last_[b]; }
  const Rejection& first_rejection_last(std::size_t b) const { return first_rejection_[b]; }

 private:
  void Sanitize(std::span<const BehaviorOutput> outputs, std::span<const double> gains);
  void Reject(std::size_t b, Field field, std::size_t servo, double value);
  void AccumulateServo(std::size_t s, std::span<const BehaviorOutput> outputs);

  std::size_t behavior_count_;
  double switch_margin_;
  ServoCommands commands_{};
  std::vector<double> influence_;
  std::vector<double> servo_influence_;  // S x B, row-major by servo
  std::vector<double> max_vote_;
  std::vector<double> max_weight_;
  std::array<int, kServoCount> top_{};
  std::vector<std::size_t> order_;  // scratch: cooperative behaviours sorted by value
  // this tick's usable values: gain, and per servo (S x B, row-major by servo) vote and
  // weight, 0 where the contribution was dropped
  std::vector<double> gain_;
  std::vector<double> vote_;
  std::vector<double> weight_;
  std::vector<std::uint64_t> rejected_;
  std::vector<std::uint32_t> rejected_last_;
  std::vector<Rejection> first_rejection_;
  std::uint64_t rejected_total_ = 0;
  std::vector<ChannelVote> channel_votes_;  // scratch: one servo's votes
};

}  // namespace mexi
