#include "behavior/accumulator.h"

#include <algorithm>
#include <stdexcept>

namespace mexi {

namespace {
// a cumulative sum "reaches" half the total up to rounding of the running sum
constexpr double kHalfTolerance = 1e-12;

// median of a small array, sorted in place by insertion (n <= kServoCount)
double SmallMedian(std::array<double, kServoCount>* values, std::size_t n) {
  auto& v = *values;
  for (std::size_t i = 1; i < n; ++i) {
    const double x = v[i];
    std::size_t j = i;
    for (; j > 0 && v[j - 1] > x; --j) v[j] = v[j - 1];
    v[j] = x;
  }
  if (n % 2 == 1) return v[n / 2];
  return 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
}  // namespace

MotorAccumulator::MotorAccumulator(std::size_t behavior_count)
    : behavior_count_(behavior_count),
      influence_(behavior_count, 0.0),
      servo_influence_(behavior_count * kServoCount, 0.0),
      max_vote_(behavior_count, 0.0),
      max_weight_(behavior_count, 0.0) {
  order_.reserve(behavior_count);
  top_.fill(-1);
}

void MotorAccumulator::Accumulate(std::span<const BehaviorOutput> outputs,
                                  std::span<const double> gains) {
  if (outputs.size() != behavior_count_ || gains.size() != behavior_count_) {
    throw std::logic_error("MotorAccumulator: outputs/gains size differs from behavior_count");
  }
  for (std::size_t s = 0; s < kServoCount; ++s) AccumulateServo(s, outputs, gains);

  // per-behaviour summaries: vote/weight maxima and the median influence I[b]
  std::array<double, kServoCount> voted{};
  for (std::size_t b = 0; b < behavior_count_; ++b) {
    double vmax = 0.0;
    std::size_t n = 0;
    for (std::size_t s = 0; s < kServoCount; ++s) {
      const double v = outputs[b].servo[s].vote;
      vmax = std::max(vmax, v);
      if (v > 0.0) voted[n++] = servo_influence_[s * behavior_count_ + b];
    }
    max_vote_[b] = vmax;
    max_weight_[b] = gains[b] * vmax;
    influence_[b] = n == 0 ? 0.0 : SmallMedian(&voted, n);
  }

  // eyebrows: the expression pattern with the largest weight wins as a whole
  int led_top = -1;
  double led_best = 0.0;
  for (std::size_t b = 0; b < behavior_count_; ++b) {
    const double w = gains[b] * outputs[b].led_vote;
    if (w > led_best) {
      led_best = w;
      led_top = static_cast<int>(b);
    }
  }
  if (led_top >= 0) commands_.led_level = outputs[static_cast<std::size_t>(led_top)].led_level;
}

void MotorAccumulator::AccumulateServo(std::size_t s, std::span<const BehaviorOutput> outputs,
                                       std::span<const double> gains) {
  double* row = &servo_influence_[s * behavior_count_];
  std::fill(row, row + behavior_count_, 0.0);

  // rank: strict '>' keeps the first listed on ties
  int top = -1;
  double best = 0.0;
  for (std::size_t b = 0; b < behavior_count_; ++b) {
    const double w = gains[b] * outputs[b].servo[s].vote;
    if (w > best) {
      best = w;
      top = static_cast<int>(b);
    }
  }
  top_[s] = top;
  if (top < 0) return;  // hold the last nominal value and velocity

  const auto top_b = static_cast<std::size_t>(top);
  const ServoVote& winner = outputs[top_b].servo[s];
  if (winner.mode == VoteMode::kCompetitive) {
    commands_.target_rad[s] = winner.nominal_rad;
    commands_.velocity_rad_s[s] = winner.velocity_rad_s;
    row[top_b] = 1.0;
    return;
  }

  // cooperative: weighted median over the cooperative votes with w > 0
  order_.clear();
  double total = 0.0;
  double velocity_sum = 0.0;
  for (std::size_t b = 0; b < behavior_count_; ++b) {
    const ServoVote& sv = outputs[b].servo[s];
    const double w = gains[b] * sv.vote;
    if (sv.mode != VoteMode::kCooperative || !(w > 0.0)) continue;
    order_.push_back(b);  // capacity reserved: no allocation
    total += w;
    velocity_sum += w * sv.velocity_rad_s;
  }
  // stable insertion sort by value keeps listing order among equal values
  for (std::size_t i = 1; i < order_.size(); ++i) {
    const std::size_t x = order_[i];
    const double xv = outputs[x].servo[s].nominal_rad;
    std::size_t j = i;
    for (; j > 0 && outputs[order_[j - 1]].servo[s].nominal_rad > xv; --j) order_[j] = order_[j - 1];
    order_[j] = x;
  }
  const double half = 0.5 * total * (1.0 - kHalfTolerance);
  double cumulative = 0.0;
  double median = outputs[order_.back()].servo[s].nominal_rad;
  for (std::size_t b : order_) {
    cumulative += gains[b] * outputs[b].servo[s].vote;
    if (cumulative >= half) {
      median = outputs[b].servo[s].nominal_rad;
      break;
    }
  }
  commands_.target_rad[s] = median;
  commands_.velocity_rad_s[s] = velocity_sum / total;
  for (std::size_t b : order_) row[b] = gains[b] * outputs[b].servo[s].vote / total;
}

}  // namespace mexi
