#include "behavior/accumulator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mexi {

namespace {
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

MotorAccumulator::MotorAccumulator(std::size_t behavior_count, double switch_margin)
    : behavior_count_(behavior_count),
      switch_margin_(switch_margin),
      influence_(behavior_count, 0.0),
      servo_influence_(behavior_count * kServoCount, 0.0),
      max_vote_(behavior_count, 0.0),
      max_weight_(behavior_count, 0.0),
      gain_(behavior_count, 0.0),
      vote_(behavior_count * kServoCount, 0.0),
      weight_(behavior_count * kServoCount, 0.0),
      rejected_(behavior_count, 0),
      rejected_last_(behavior_count, 0),
      first_rejection_(behavior_count),
      channel_votes_(behavior_count) {
  order_.reserve(behavior_count);
  top_.fill(-1);
}

void MotorAccumulator::ResetHold(const ServoCommands& hold) {
  commands_ = hold;
  for (double& x : commands_.target_rad) x = std::isfinite(x) ? x : 0.0;
  for (double& x : commands_.velocity_rad_s) x = std::isfinite(x) ? x : 0.0;
  top_.fill(-1);
}

void MotorAccumulator::Reject(std::size_t b, Field field, std::size_t servo, double value) {
  if (rejected_last_[b]++ == 0) first_rejection_[b] = Rejection{field, servo, value};
  ++rejected_[b];
  ++rejected_total_;
}

void MotorAccumulator::Sanitize(std::span<const BehaviorOutput> outputs, std::span<const double> gains) {
  std::fill(rejected_last_.begin(), rejected_last_.end(), 0u);
  for (std::size_t b = 0; b < behavior_count_; ++b) {
    double g = gains[b];
    if (!std::isfinite(g)) {
      Reject(b, Field::kGain, kServoCount, g);
      g = 0.0;
    }
    gain_[b] = std::clamp(g, 0.0, 1.0);
    for (std::size_t s = 0; s < kServoCount; ++s) {
      const ServoVote& sv = outputs[b].servo[s];
      double v = sv.vote;
      if (!std::isfinite(v)) {
        Reject(b, Field::kVote, s, v);
        v = 0.0;
      }
      v = std::clamp(v, 0.0, 1.0);
      // what a servo without a say carries does not matter
      if (v > 0.0 && !std::isfinite(sv.nominal_rad)) {
        Reject(b, Field::kNominal, s, sv.nominal_rad);
        v = 0.0;
      } else if (v > 0.0 && !std::isfinite(sv.velocity_rad_s)) {
        Reject(b, Field::kVelocity, s, sv.velocity_rad_s);
        v = 0.0;
      }
      vote_[s * behavior_count_ + b] = v;
      weight_[s * behavior_count_ + b] = gain_[b] * v;
    }
  }
}

void MotorAccumulator::Accumulate(std::span<const BehaviorOutput> outputs, std::span<const double> gains) {
  if (outputs.size() != behavior_count_ || gains.size() != behavior_count_) {
    throw std::logic_error("MotorAccumulator: outputs/gains size differs from behavior_count");
  }
  Sanitize(outputs, gains);
  for (std::size_t s = 0; s < kServoCount; ++s) AccumulateServo(s, outputs);

  // per-behaviour summaries: vote/weight maxima and the median influence I[b]
  std::array<double, kServoCount> voted{};
  for (std::size_t b = 0; b < behavior_count_; ++b) {
    double vmax = 0.0;
    std::size_t n = 0;
    for (std::size_t s = 0; s < kServoCount; ++s) {
      const double v = vote_[s * behavior_count_ + b];
      vmax = std::max(vmax, v);
      if (v > 0.0) voted[n++] = servo_influence_[s * behavior_count_ + b];
    }
    max_vote_[b] = vmax;
    max_weight_[b] = gain_[b] * vmax;
    influence_[b] = n == 0 ? 0.0 : SmallMedian(&voted, n);
  }

  // eyebrows: the expression pattern with the largest weight wins as a whole
  int led_top = -1;
  double led_best = 0.0;
  for (std::size_t b = 0; b < behavior_count_; ++b) {
    double led_vote = outputs[b].led_vote;
    if (!std::isfinite(led_vote)) {
      Reject(b, Field::kLedVote, kServoCount, led_vote);
      led_vote = 0.0;
    }
    const double w = gain_[b] * std::clamp(led_vote, 0.0, 1.0);
    if (w > led_best) {
      led_best = w;
      led_top = static_cast<int>(b);
    }
  }
  if (led_top >= 0) commands_.led_level = outputs[static_cast<std::size_t>(led_top)].led_level;
}

// the rule of one channel (vote_channel.h) on servo s
void MotorAccumulator::AccumulateServo(std::size_t s, std::span<const BehaviorOutput> outputs) {
  const double* weight = &weight_[s * behavior_count_];
  for (std::size_t b = 0; b < behavior_count_; ++b) {
    const ServoVote& sv = outputs[b].servo[s];
    ChannelVote& v = channel_votes_[b];
    v.weight = weight[b];
    v.mode = sv.mode;
    // only read where weight > 0, so finite
    v.value = weight[b] > 0.0 ? std::clamp(sv.nominal_rad, -kMaxNominalRad, kMaxNominalRad) : 0.0;
    v.velocity = weight[b] > 0.0 ? std::clamp(sv.velocity_rad_s, 0.0, kMaxVelocityRadS) : 0.0;
  }
  const ChannelResult hold{commands_.target_rad[s], commands_.velocity_rad_s[s], top_[s]};
  const ChannelResult r = AccumulateChannel(
      channel_votes_, CooperativeMerge::kWeightedMedian, hold,
      std::span<double>(servo_influence_).subspan(s * behavior_count_, behavior_count_), &order_, switch_margin_);
  top_[s] = r.top;
  commands_.target_rad[s] = r.value;
  commands_.velocity_rad_s[s] = std::clamp(r.velocity, 0.0, kMaxVelocityRadS);  // rounding
}

}  // namespace mexi
