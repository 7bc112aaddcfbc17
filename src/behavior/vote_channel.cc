#include "behavior/vote_channel.h"

#include <algorithm>
#include <cmath>

namespace mexi {

namespace {
// a cumulative sum "reaches" half the total up to rounding of the running sum
constexpr double kHalfTolerance = 1e-12;

double WeightedMedian(std::span<const ChannelVote> votes, const std::vector<std::size_t>& order, double total) {
  const double half = 0.5 * total * (1.0 - kHalfTolerance);
  double cumulative = 0.0;
  for (std::size_t b : order) {
    cumulative += votes[b].weight;
    if (cumulative >= half) return votes[b].value;
  }
  return votes[order.back()].value;
}
}  // namespace

ChannelResult AccumulateChannel(std::span<const ChannelVote> votes, CooperativeMerge merge, const ChannelResult& hold,
                                std::span<double> influence, std::vector<std::size_t>* order, double switch_margin) {
  std::fill(influence.begin(), influence.end(), 0.0);
  // rank: strict '>' keeps the first listed on ties
  int top = -1;
  double best = 0.0;
  for (std::size_t b = 0; b < votes.size(); ++b) {
    if (votes[b].weight > best) {
      best = votes[b].weight;
      top = static_cast<int>(b);
    }
  }
  if (top < 0) return ChannelResult{hold.value, hold.velocity, -1};
  if (switch_margin > 0.0 && hold.top >= 0 && static_cast<std::size_t>(hold.top) < votes.size()) {
    const double kept = votes[static_cast<std::size_t>(hold.top)].weight;
    if (kept > 0.0 && best <= kept + switch_margin) top = hold.top;
  }

  const auto top_b = static_cast<std::size_t>(top);
  if (votes[top_b].mode == VoteMode::kCompetitive) {
    influence[top_b] = 1.0;
    return ChannelResult{votes[top_b].value, votes[top_b].velocity, top};
  }

  // cooperative: merge the cooperative votes with w > 0
  order->clear();
  double total = 0.0;
  double velocity_sum = 0.0;
  double value_sum = 0.0;
  for (std::size_t b = 0; b < votes.size(); ++b) {
    // a mode that is neither counts as cooperative, so the top is always among these
    if (votes[b].mode == VoteMode::kCompetitive || !(votes[b].weight > 0.0)) continue;
    order->push_back(b);  // capacity reserved: no allocation
    total += votes[b].weight;
    velocity_sum += votes[b].weight * votes[b].velocity;
    value_sum += votes[b].weight * votes[b].value;
  }
  ChannelResult r{0.0, velocity_sum / total, top};
  if (merge == CooperativeMerge::kWeightedSum) {
    r.value = value_sum;
  } else {
    // stable insertion sort by value keeps listing order among equal values
    auto& o = *order;
    for (std::size_t i = 1; i < o.size(); ++i) {
      const std::size_t x = o[i];
      std::size_t j = i;
      for (; j > 0 && votes[o[j - 1]].value > votes[x].value; --j) o[j] = o[j - 1];
      o[j] = x;
    }
    r.value = WeightedMedian(votes, o, total);
  }
  for (std::size_t b : *order) influence[b] = votes[b].weight / total;
  return r;
}

ChannelAccumulator::ChannelAccumulator(std::size_t channels, std::size_t behaviors, CooperativeMerge merge)
    : channels_(channels),
      behaviors_(behaviors),
      merge_(merge),
      raw_(channels * behaviors),
      weighed_(behaviors),
      results_(channels),
      influence_(channels * behaviors, 0.0) {
  order_.reserve(behaviors);
}

void ChannelAccumulator::ClearVotes() { std::fill(raw_.begin(), raw_.end(), ChannelVote{}); }

void ChannelAccumulator::Vote(std::size_t c, std::size_t b, double value, double vote, VoteMode mode, double velocity) {
  // a value that cannot be used is no say, as in the motor accumulator
  const bool usable = std::isfinite(vote) && std::isfinite(value) && std::isfinite(velocity);
  raw_[c * behaviors_ + b] =
      ChannelVote{value, usable ? std::clamp(vote, 0.0, 1.0) : 0.0, mode, std::max(0.0, velocity)};
}

void ChannelAccumulator::SetHold(std::size_t c, double value) { results_[c] = ChannelResult{value, 0.0, -1}; }

void ChannelAccumulator::Accumulate(std::span<const double> gains) {
  for (std::size_t c = 0; c < channels_; ++c) {
    for (std::size_t b = 0; b < behaviors_; ++b) {
      ChannelVote v = raw_[c * behaviors_ + b];
      const double g = std::isfinite(gains[b]) ? std::clamp(gains[b], 0.0, 1.0) : 0.0;
      v.weight = g * v.weight;
      weighed_[b] = v;
    }
    results_[c] = AccumulateChannel(weighed_, merge_, results_[c],
                                    std::span<double>(influence_).subspan(c * behaviors_, behaviors_), &order_);
  }
}

}  // namespace mexi
