#pragma once
// The accumulator rule of SPEC §5 / paper §4.2 for one output channel, and an accumulator of
// any number of channels built on it. The motor accumulator runs it once per servo; the
// Emotion Engine's Excitation, Evaluation and Configuration components (SPEC §6, paper §5.2)
// run it on their own channels (rates, strengths, gains), so every vote in the model tower is
// merged by the same code.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "behavior/behavior.h"

namespace mexi {

/// How a channel merges its cooperative votes when the top-ranked behaviour is cooperative.
enum class CooperativeMerge : std::uint8_t {
  kWeightedMedian,  // the motor accumulator's rule: the lower weighted median of the values
  kWeightedSum,     // sum of w * value (the paper's "weighted sum"): rates and strengths add up
};

/// One behaviour's say on one channel, already checked: finite, weight = gain * vote >= 0.
struct ChannelVote {
  double value = 0.0;
  double weight = 0.0;  // 0 = no say
  VoteMode mode = VoteMode::kCooperative;
  double velocity = 0.0;
};

/// The merged value of one channel.
struct ChannelResult {
  double value = 0.0;
  double velocity = 0.0;
  int top = -1;  // the behaviour ranked first; -1 when no weight was > 0 (hold)
};

/// The rule, per channel: rank by weight (ties: listed first); a competitive top takes all
/// (influence 1, others 0); else merge the cooperative votes with weight > 0 (`merge`), the
/// velocity is their weighted mean and influence[b] = w[b] / sum w. No weight > 0: `hold` is
/// returned with top -1 and all influences 0. With `switch_margin` > 0 the channel's last top
/// (`hold.top`) keeps the first rank while it has weight, unless another's weight exceeds its own
/// by more than the margin (hysteresis: near-equal weights do not swap the winner every tick).
/// `order` is scratch with capacity votes.size(); `influence` has votes.size() entries. No allocation.
ChannelResult AccumulateChannel(std::span<const ChannelVote> votes, CooperativeMerge merge, const ChannelResult& hold,
                                std::span<double> influence, std::vector<std::size_t>* order,
                                double switch_margin = 0.0);

/// An accumulator of C channels and B behaviours: the behaviours write their votes (value,
/// vote, mode, velocity), Accumulate weighs them with the gains and merges each channel.
/// A channel nobody votes on holds its last value. Allocates only in the constructor.
class ChannelAccumulator {
 public:
  ChannelAccumulator(std::size_t channels, std::size_t behaviors, CooperativeMerge merge);

  std::size_t channel_count() const { return channels_; }
  std::size_t behavior_count() const { return behaviors_; }

  /// Clears every vote (start of a tick).
  void ClearVotes();
  /// Behaviour b's vote on channel c; vote in [0, 1] (clamped; non-finite = no say).
  void Vote(std::size_t c, std::size_t b, double value, double vote, VoteMode mode = VoteMode::kCooperative,
            double velocity = 0.0);
  /// Merges with gains g[b] (clamped to [0, 1]); weight = g * vote.
  void Accumulate(std::span<const double> gains);

  /// What a channel holds before anyone votes on it.
  void SetHold(std::size_t c, double value);

  const ChannelResult& result(std::size_t c) const { return results_[c]; }
  double value(std::size_t c) const { return results_[c].value; }
  int top(std::size_t c) const { return results_[c].top; }
  /// i[c,b] of the last Accumulate.
  double influence(std::size_t c, std::size_t b) const { return influence_[c * behaviors_ + b]; }

 private:
  std::size_t channels_;
  std::size_t behaviors_;
  CooperativeMerge merge_;
  std::vector<ChannelVote> raw_;      // C x B, row-major by channel; weight holds the vote here
  std::vector<ChannelVote> weighed_;  // one channel's votes with weight = g * vote
  std::vector<ChannelResult> results_;
  std::vector<double> influence_;
  std::vector<std::size_t> order_;
};

}  // namespace mexi
