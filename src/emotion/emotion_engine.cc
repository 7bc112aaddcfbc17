#include "emotion/emotion_engine.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "behavior/behavior_system.h"
#include "common/input_error.h"

namespace mexi {

namespace {
// rounding slack for "at/above a threshold" and "influence is 1"
constexpr double kEps = 1e-9;

std::vector<BehaviorInfo> InfoOf(const BehaviorSystem& system) {
  std::vector<BehaviorInfo> info;
  for (std::size_t b = 0; b < system.size(); ++b) {
    info.push_back({system.name(b), system.behavior(b).primary_mode()});
  }
  return info;
}
}  // namespace

EmotionEngine::EmotionEngine(EmotionParams params, const BehaviorSystem& behaviors)
    : EmotionEngine(std::move(params), InfoOf(behaviors)) {}

EmotionEngine::EmotionEngine(EmotionParams params, std::vector<BehaviorInfo> behaviors)
    : params_(std::move(params)), behaviors_(std::move(behaviors)) {
  const std::string& file = params_.file;
  const auto fail = [&](int line, const std::string& what) { throw InputError(file, line, what); };
  const auto behavior_index = [&](const std::string& name, int line) {
    for (std::size_t b = 0; b < behaviors_.size(); ++b) {
      if (behaviors_[b].name == name) return b;
    }
    fail(line, fmt::format("unknown behaviour '{}' (not in the behaviour config)", name));
    return std::size_t{0};
  };
  const auto emotion_index = [&](const std::string& name, int line) {
    for (std::size_t e = 0; e < params_.emotions.size(); ++e) {
      if (params_.emotions[e].name == name) return e;
    }
    fail(line, fmt::format("unknown emotion '{}'", name));
    return std::size_t{0};
  };
  const auto drive_index = [&](const std::string& name, int line) {
    for (std::size_t d = 0; d < params_.drives.size(); ++d) {
      if (params_.drives[d].name == name) return d;
    }
    fail(line, fmt::format("unknown drive '{}'", name));
    return std::size_t{0};
  };

  // a behaviour's gain has one owner: an emotion, a drive or the exploration drive
  std::vector<std::string> owner(behaviors_.size());
  const auto claim = [&](const std::string& name, int line, const std::string& who) {
    const std::size_t b = behavior_index(name, line);
    if (!owner[b].empty()) {
      fail(line, fmt::format("behaviour '{}' is managed by both {} and {}", name, owner[b], who));
    }
    owner[b] = who;
    return b;
  };

  for (std::size_t e = 0; e < params_.emotions.size(); ++e) {
    const auto& em = params_.emotions[e];
    for (std::size_t k = 0; k < e; ++k) {
      if (params_.emotions[k].name == em.name) fail(em.line, fmt::format("emotion '{}' twice", em.name));
    }
    std::vector<std::size_t> list;
    for (const auto& name : em.behaviors) list.push_back(claim(name, em.line, "emotion " + em.name));
    emotion_behaviors_.push_back(std::move(list));
  }
  for (std::size_t d = 0; d < params_.drives.size(); ++d) {
    const auto& dr = params_.drives[d];
    for (std::size_t k = 0; k < d; ++k) {
      if (params_.drives[k].name == dr.name) fail(dr.line, fmt::format("drive '{}' twice", dr.name));
      if (params_.drives[k].priority == dr.priority) {
        fail(dr.line, fmt::format("drives '{}' and '{}' share priority {}; priorities must differ",
                                  params_.drives[k].name, dr.name, dr.priority));
      }
    }
    std::vector<std::size_t> list;
    for (const auto& name : dr.satisfied_by) list.push_back(claim(name, dr.line, "drive " + dr.name));
    drive_behaviors_.push_back(std::move(list));
  }
  for (const auto& name : params_.exploration.behaviors) {
    exploration_behaviors_.push_back(
        claim(name, params_.exploration.line, "drive " + params_.exploration.name));
  }
  using K = EmotionParams::StimulusKind;
  for (const auto& s : params_.stimuli) {
    Stimulus r{emotion_index(s.emotion, s.line), 0};
    if (s.kind == K::kDominanceStart) r.target = behavior_index(s.behavior, s.line);
    if (s.kind == K::kDriveAbove || s.kind == K::kDriveBelow) r.target = drive_index(s.drive, s.line);
    stimuli_.push_back(r);
  }
  for (const auto& link : params_.interdependencies) {
    links_.emplace_back(emotion_index(link.from, link.line), emotion_index(link.to, link.line));
  }

  for (const auto& e : params_.emotions) signal_names_.push_back("emotion." + e.name);
  for (const auto& d : params_.drives) signal_names_.push_back("drive." + d.name);
  signal_names_.push_back("drive." + params_.exploration.name);

  rate_.resize(params_.emotions.size() + params_.drives.size());
  set_.resize(params_.emotions.size());
  started_.resize(behaviors_.size());
  prev_dominates_.resize(behaviors_.size());
  Reset();
}

void EmotionEngine::Reset() {
  state_.emotion.clear();
  for (const auto& e : params_.emotions) state_.emotion.push_back(e.initial);
  state_.decay_on.assign(params_.emotions.size(), false);
  state_.drive.clear();
  for (const auto& d : params_.drives) state_.drive.push_back(d.initial);
  state_.trend.assign(params_.drives.size(), GainTrend::kHolding);
  state_.drive_satisfied.assign(params_.drives.size(), false);
  state_.exploration = 0.0;
  state_.dominates.assign(behaviors_.size(), false);
  state_.condition_since_s.assign(params_.stimuli.size(), std::numeric_limits<double>::quiet_NaN());
  state_.last_dominated_s.assign(behaviors_.size(), std::numeric_limits<double>::quiet_NaN());
  state_.dominance_gap_s.assign(behaviors_.size(), std::numeric_limits<double>::infinity());
  prev_dominates_.assign(behaviors_.size(), false);
}

double EmotionEngine::Strength(std::string_view name) const {
  for (std::size_t e = 0; e < params_.emotions.size(); ++e) {
    if (params_.emotions[e].name == name) return state_.emotion[e];
  }
  for (std::size_t d = 0; d < params_.drives.size(); ++d) {
    if (params_.drives[d].name == name) return state_.drive[d];
  }
  if (params_.exploration.name == name) return state_.exploration;
  return std::numeric_limits<double>::quiet_NaN();
}

void EmotionEngine::ReadSignals(std::span<double> values) const {
  std::size_t k = 0;
  for (double e : state_.emotion) values[k++] = e;
  for (double d : state_.drive) values[k++] = d;
  values[k] = state_.exploration;
}

bool EmotionEngine::Condition(std::size_t k, const PerceptFrame& percepts) const {
  using K = EmotionParams::StimulusKind;
  const EmotionParams::Stimulus& s = params_.stimuli[k];
  switch (s.kind) {
    case K::kPercept:
    case K::kPerceptAbsent: {
      const Percept* p = percepts.Strongest(s.percept);
      bool present = p != nullptr && p->strength >= s.min_strength && p->strength > 0.0;
      if (present && std::isfinite(s.max_distance_m)) {
        present = !std::isnan(p->distance_m) && p->distance_m <= s.max_distance_m;
      }
      return s.kind == K::kPercept ? present : !present;
    }
    case K::kDominanceStart:
      return started_[stimuli_[k].target] &&
             state_.dominance_gap_s[stimuli_[k].target] >= s.rearm_s - kEps;
    case K::kDriveAbove:
      return state_.drive[stimuli_[k].target] >= s.level - kEps;
    case K::kDriveBelow:
      return state_.drive[stimuli_[k].target] <= s.level + kEps;
  }
  return false;
}

void EmotionEngine::Update(double t_s, double dt_s, const PerceptFrame& percepts,
                           const BehaviorFeedback& feedback, std::span<double> gains) {
  const std::size_t n_emotions = params_.emotions.size();
  const std::size_t n_drives = params_.drives.size();

  // 1. evaluation: dominance from the influence vector
  for (std::size_t b = 0; b < behaviors_.size(); ++b) {
    const double threshold = behaviors_[b].mode == VoteMode::kCompetitive
                                 ? params_.dominance.competitive_influence
                                 : params_.dominance.cooperative_influence;
    const double influence = b < feedback.influence.size() ? feedback.influence[b] : 0.0;
    const bool dominates = influence > 0.0 && influence >= threshold - kEps;
    started_[b] = dominates && !prev_dominates_[b];
    if (started_[b]) {
      const double last = state_.last_dominated_s[b];
      state_.dominance_gap_s[b] = std::isnan(last) ? std::numeric_limits<double>::infinity()
                                                   : t_s - last;
    }
    if (dominates) state_.last_dominated_s[b] = t_s;
    state_.dominates[b] = dominates;
    prev_dominates_[b] = dominates;
  }
  bool any_satisfied = false;
  for (std::size_t d = 0; d < n_drives; ++d) {
    bool satisfied = false;
    for (std::size_t b : drive_behaviors_[d]) satisfied = satisfied || state_.dominates[b];
    state_.drive_satisfied[d] = satisfied;
    any_satisfied = any_satisfied || satisfied;
  }
  for (std::size_t e = 0; e < n_emotions; ++e) {
    for (std::size_t b : emotion_behaviors_[e]) {
      if (state_.dominates[b]) state_.decay_on[e] = true;
    }
  }
  state_.exploration = any_satisfied ? 0.0 : 1.0;

  // 2. excitation: rates (summed) and set events (the largest wins)
  double* emotion_rate = rate_.data();
  double* drive_rate = rate_.data() + n_emotions;
  std::fill(set_.begin(), set_.end(), -1.0);
  for (std::size_t d = 0; d < n_drives; ++d) {
    const auto& dp = params_.drives[d];
    drive_rate[d] = dp.excitation_per_s - (state_.drive_satisfied[d] ? dp.satisfaction_per_s : 0.0);
  }
  for (std::size_t e = 0; e < n_emotions; ++e) {
    const auto& ep = params_.emotions[e];
    emotion_rate[e] = -ep.base_decay_per_s - (state_.decay_on[e] ? ep.decay_per_s : 0.0);
  }
  // links read the start-of-tick strengths
  for (std::size_t k = 0; k < links_.size(); ++k) {
    emotion_rate[links_[k].second] +=
        params_.interdependencies[k].rate_per_s * state_.emotion[links_[k].first];
  }
  for (std::size_t k = 0; k < stimuli_.size(); ++k) {
    const auto& s = params_.stimuli[k];
    double& since = state_.condition_since_s[k];
    const bool holds = Condition(k, percepts);
    const bool was_active = !std::isnan(since) && t_s - dt_s - since >= s.after_s - kEps;
    if (!holds) {
      since = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    if (std::isnan(since)) since = t_s;
    const bool active = t_s - since >= s.after_s - kEps;
    if (!active) continue;
    if (std::isnan(s.set_to)) {
      emotion_rate[stimuli_[k].emotion] += s.rate_per_s;
    } else if (!was_active) {
      set_[stimuli_[k].emotion] = std::max(set_[stimuli_[k].emotion], s.set_to);
    }
  }

  // 3. integration
  for (std::size_t d = 0; d < n_drives; ++d) {
    state_.drive[d] = std::clamp(state_.drive[d] + drive_rate[d] * dt_s, -1.0, 1.0);
  }
  for (std::size_t e = 0; e < n_emotions; ++e) {
    double& x = state_.emotion[e];
    x = std::clamp(x + emotion_rate[e] * dt_s, 0.0, 1.0);
    if (set_[e] >= 0.0) {
      // a new episode: decay waits until its behaviour dominates again
      x = set_[e];
      state_.decay_on[e] = false;
    }
    if (x <= 0.0) state_.decay_on[e] = false;
  }

  // 4. configuration: emotions set their behaviours' gains
  for (std::size_t e = 0; e < n_emotions; ++e) {
    const auto& ep = params_.emotions[e];
    const bool shown = state_.emotion[e] >= ep.threshold - kEps;
    for (std::size_t b : emotion_behaviors_[e]) {
      gains[b] = shown ? ep.gain_on : std::max(0.0, gains[b] - ep.gain_fall_per_s * dt_s);
    }
  }
  // drives: at/above upper rise, at/below lower fall; among the drives that want to rise
  // and have something to act on (a satisfying behaviour votes), only the one with the
  // best priority rises, the others yield (fall)
  int best_priority = std::numeric_limits<int>::max();
  const auto needy = [&](std::size_t d) {
    const auto& dp = params_.drives[d];
    const double x = state_.drive[d];
    return x >= dp.upper_threshold - kEps && !(x <= dp.lower_threshold + kEps);
  };
  const auto sated = [&](std::size_t d) {
    const auto& dp = params_.drives[d];
    const double x = state_.drive[d];
    return x <= dp.lower_threshold + kEps && !(x >= dp.upper_threshold - kEps);
  };
  const auto actionable = [&](std::size_t d) {
    for (std::size_t b : drive_behaviors_[d]) {
      if (b < feedback.max_vote.size() && feedback.max_vote[b] > 0.0) return true;
    }
    return false;
  };
  for (std::size_t d = 0; d < n_drives; ++d) {
    if (needy(d) && actionable(d)) best_priority = std::min(best_priority, params_.drives[d].priority);
  }
  for (std::size_t d = 0; d < n_drives; ++d) {
    const auto& dp = params_.drives[d];
    GainTrend trend = GainTrend::kHolding;
    if (needy(d)) {
      const bool yields = actionable(d) && dp.priority != best_priority;
      trend = yields ? GainTrend::kFalling : GainTrend::kRising;
    } else if (sated(d)) {
      trend = GainTrend::kFalling;
    }
    state_.trend[d] = trend;
    for (std::size_t b : drive_behaviors_[d]) {
      if (trend == GainTrend::kRising) gains[b] = std::min(1.0, gains[b] + dp.gain_rise_per_s * dt_s);
      if (trend == GainTrend::kFalling) gains[b] = std::max(0.0, gains[b] - dp.gain_fall_per_s * dt_s);
    }
  }
  for (std::size_t b : exploration_behaviors_) gains[b] = params_.exploration.gain;
}

}  // namespace mexi
