#include "emotion/emotion_engine.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>
#include <type_traits>
#include <variant>

#include <fmt/format.h>

#include "behavior/behavior_system.h"
#include "common/input_error.h"

namespace mexi {

namespace {
// one callable of several lambdas, for std::visit
template <typename... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <typename... F>
Overloaded(F...) -> Overloaded<F...>;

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

namespace {

// the index of the entry called `name` in `list`, or an InputError at the config's line
template <typename T>
std::size_t IndexOf(const std::vector<T>& list, const std::string& name, const char* what, const std::string& file,
                    int line, const char* where = "") {
  for (std::size_t k = 0; k < list.size(); ++k) {
    if (list[k].name == name) return k;
  }
  throw InputError(file, line, fmt::format("unknown {} '{}'{}", what, name, where));
}

}  // namespace

EmotionEngine::EmotionEngine(EmotionParams params, std::vector<BehaviorInfo> behaviors)
    : params_(std::move(params)), behaviors_(std::move(behaviors)) {
  CheckNamesAndPriorities();
  ResolveGainOwners();
  const std::string& file = params_.file;
  for (const auto& s : params_.stimuli) {
    Stimulus r{IndexOf(params_.emotions, s.emotion, "emotion", file, s.line), 0};
    std::visit(
        [&](const auto& on) {
          using On = std::decay_t<decltype(on)>;
          if constexpr (std::is_same_v<On, stimulus::OnDominanceStart>) {
            r.target = BehaviorIndex(on.behavior, s.line);
          } else if constexpr (std::is_base_of_v<stimulus::DriveLevel, On>) {
            r.target = IndexOf(params_.drives, on.drive, "drive", file, s.line);
          }
        },
        s.on);
    stimuli_.push_back(r);
  }
  for (const auto& link : params_.interdependencies) {
    links_.emplace_back(IndexOf(params_.emotions, link.from, "emotion", file, link.line),
                        IndexOf(params_.emotions, link.to, "emotion", file, link.line));
  }

  for (const auto& e : params_.emotions) signal_names_.push_back("emotion." + e.name);
  for (const auto& d : params_.drives) signal_names_.push_back("drive." + d.name);
  signal_names_.push_back("drive." + params_.exploration.name);

  stimulus_active_.resize(params_.stimuli.size());
  stimulus_started_.resize(params_.stimuli.size());
  started_.resize(behaviors_.size());
  prev_dominates_.resize(behaviors_.size());
  BuildComponents();
  Reset();
}

std::size_t EmotionEngine::BehaviorIndex(const std::string& name, int line) const {
  return IndexOf(behaviors_, name, "behaviour", params_.file, line, " (not in the behaviour config)");
}

void EmotionEngine::CheckNamesAndPriorities() const {
  const auto fail = [&](int line, const std::string& what) { throw InputError(params_.file, line, what); };
  const auto& emotions = params_.emotions;
  for (std::size_t e = 0; e < emotions.size(); ++e) {
    for (std::size_t k = 0; k < e; ++k) {
      if (emotions[k].name == emotions[e].name)
        fail(emotions[e].line, fmt::format("emotion '{}' twice", emotions[e].name));
    }
  }
  const auto& drives = params_.drives;
  for (std::size_t d = 0; d < drives.size(); ++d) {
    for (std::size_t k = 0; k < d; ++k) {
      if (drives[k].name == drives[d].name) fail(drives[d].line, fmt::format("drive '{}' twice", drives[d].name));
      if (drives[k].priority == drives[d].priority) {
        fail(drives[d].line, fmt::format("drives '{}' and '{}' share priority {}; priorities must differ",
                                         drives[k].name, drives[d].name, drives[d].priority));
      }
    }
  }
}

// a behaviour's gain has one owner: an emotion, a drive or the exploration drive
void EmotionEngine::ResolveGainOwners() {
  std::vector<std::string> owner(behaviors_.size());
  const auto claim = [&](const std::string& name, int line, const std::string& who) {
    const std::size_t b = BehaviorIndex(name, line);
    if (!owner[b].empty()) {
      throw InputError(params_.file, line,
                       fmt::format("behaviour '{}' is managed by both {} and {}", name, owner[b], who));
    }
    owner[b] = who;
    return b;
  };
  for (const auto& em : params_.emotions) {
    std::vector<std::size_t> list;
    for (const auto& name : em.behaviors) list.push_back(claim(name, em.line, "emotion " + em.name));
    emotion_behaviors_.push_back(std::move(list));
  }
  for (const auto& dr : params_.drives) {
    std::vector<std::size_t> list;
    for (const auto& name : dr.satisfied_by) list.push_back(claim(name, dr.line, "drive " + dr.name));
    drive_behaviors_.push_back(std::move(list));
  }
  for (const auto& name : params_.exploration.behaviors) {
    exploration_behaviors_.push_back(claim(name, params_.exploration.line, "drive " + params_.exploration.name));
  }
  for (std::size_t b = 0; b < behaviors_.size(); ++b) {
    if (!owner[b].empty()) configured_.push_back(b);
  }
}

EngineComponent::EngineComponent(std::string name_in, std::vector<std::string> channels,
                                 std::vector<ComponentBehavior> behaviors_in, CooperativeMerge merge)
    : name(std::move(name_in)),
      channel_names(std::move(channels)),
      behaviors(std::move(behaviors_in)),
      accumulator(channel_names.size(), behaviors.size(), merge) {
  for (const auto& b : behaviors) gains.push_back(b.gain);
}

int EngineComponent::Find(std::string_view behavior) const {
  for (std::size_t b = 0; b < behaviors.size(); ++b) {
    if (behaviors[b].name == behavior) return static_cast<int>(b);
  }
  return -1;
}

namespace {
// the strongest percept of the type is there (min_strength, max_distance_m)
bool Present(const stimulus::PerceptPresence& s, const PerceptFrame& percepts) {
  const Percept* p = percepts.Strongest(s.type);
  bool present = p != nullptr && p->strength >= s.min_strength && p->strength > 0.0;
  if (present && std::isfinite(s.max_distance_m)) {
    present = !std::isnan(p->distance_m) && p->distance_m <= s.max_distance_m;
  }
  return present;
}

// a drive's percept, when it has one, must be present too
bool PresentIfAny(const stimulus::DriveLevel& d, const PerceptFrame& percepts) {
  return !d.percept || Present(*d.percept, percepts);
}

std::string StimulusName(const EmotionParams::Stimulus& s, std::size_t k) {
  const std::string_view on = std::visit([](const auto& o) { return o.kOn; }, s.on);
  return fmt::format("stimulus{}.{}.{}", k, s.emotion, on);
}
}  // namespace

// builds the behaviours of the four components from the config entries (see the header); in
// each, the listing order decides ties
void EmotionEngine::BuildComponents() {
  // excitation and evaluation share the channels: emotions, then drives
  std::vector<std::string> channels;
  for (const auto& e : params_.emotions) channels.push_back(e.name);
  for (const auto& d : params_.drives) channels.push_back(d.name);
  excitation_ =
      std::make_unique<EngineComponent>("excitation", channels, ExcitationBehaviors(), CooperativeMerge::kWeightedSum);
  evaluation_ = std::make_unique<EngineComponent>("evaluation", channels, EvaluationBehaviors(channels),
                                                  CooperativeMerge::kWeightedSum);
  std::vector<ComponentBehavior> claims;
  for (std::size_t d = 0; d < params_.drives.size(); ++d) {
    claims.push_back({"claim." + params_.drives[d].name, ComponentRule::kDriveClaim, 0, d});
  }
  conflict_ = std::make_unique<EngineComponent>("conflict", std::vector<std::string>{"drive"}, std::move(claims),
                                                CooperativeMerge::kWeightedMedian);
  // configuration: one channel per managed Behavior System gain
  std::vector<std::string> gain_channels;
  for (std::size_t b : configured_) gain_channels.push_back("gain." + behaviors_[b].name);
  configuration_ = std::make_unique<EngineComponent>("configuration", std::move(gain_channels),
                                                     ConfigurationBehaviors(), CooperativeMerge::kWeightedMedian);
}

std::vector<ComponentBehavior> EmotionEngine::ExcitationBehaviors() const {
  using R = ComponentRule;
  const std::size_t n_emotions = params_.emotions.size();
  std::vector<ComponentBehavior> excite;
  for (std::size_t d = 0; d < params_.drives.size(); ++d) {
    excite.push_back({"excite." + params_.drives[d].name, R::kDriveExcitation, n_emotions + d, d});
  }
  for (std::size_t e = 0; e < n_emotions; ++e) {
    excite.push_back({"base_decay." + params_.emotions[e].name, R::kEmotionBaseDecay, e, e});
    excite.push_back({"decay." + params_.emotions[e].name, R::kEmotionDecay, e, e});
  }
  return excite;
}

std::vector<ComponentBehavior> EmotionEngine::EvaluationBehaviors(const std::vector<std::string>& channels) const {
  using R = ComponentRule;
  const std::size_t n_emotions = params_.emotions.size();
  // set stimuli first: on a tie of weights the one listed first wins, so a set beats the hold
  std::vector<ComponentBehavior> eval;
  for (std::size_t k = 0; k < params_.stimuli.size(); ++k) {
    const auto& s = params_.stimuli[k];
    if (s.enabled && !std::isnan(s.set_to)) {
      // gain 1: a set must outrank the hold (weight 1) to win
      eval.push_back({StimulusName(s, k), R::kStimulusSet, stimuli_[k].emotion, k, 1.0});
    }
  }
  for (std::size_t c = 0; c < channels.size(); ++c) {
    eval.push_back({"hold." + channels[c], R::kHold, c, c});
    eval.push_back({"excitation." + channels[c], R::kExcite, c, c});
  }
  for (std::size_t d = 0; d < params_.drives.size(); ++d) {
    eval.push_back({"satisfy." + params_.drives[d].name, R::kSatisfy, n_emotions + d, d});
  }
  for (std::size_t k = 0; k < params_.stimuli.size(); ++k) {
    const auto& s = params_.stimuli[k];
    if (s.enabled && std::isnan(s.set_to)) {
      eval.push_back({StimulusName(s, k), R::kStimulusRate, stimuli_[k].emotion, k, s.gain});
    }
  }
  for (std::size_t k = 0; k < links_.size(); ++k) {
    const auto& l = params_.interdependencies[k];
    eval.push_back({"link." + l.from + "." + l.to, R::kInterdependency, links_[k].second, k});
  }
  return eval;
}

std::vector<ComponentBehavior> EmotionEngine::ConfigurationBehaviors() const {
  using R = ComponentRule;
  const auto channel_of = [&](std::size_t b) {
    return static_cast<std::size_t>(std::find(configured_.begin(), configured_.end(), b) - configured_.begin());
  };
  std::vector<ComponentBehavior> conf;
  for (std::size_t e = 0; e < params_.emotions.size(); ++e) {
    for (std::size_t b : emotion_behaviors_[e]) {
      const std::string& who = params_.emotions[e].name + "." + behaviors_[b].name;
      conf.push_back({"shows." + who, R::kEmotionShows, channel_of(b), e});
      conf.push_back({"fades." + who, R::kEmotionFades, channel_of(b), e});
    }
  }
  for (std::size_t d = 0; d < params_.drives.size(); ++d) {
    for (std::size_t b : drive_behaviors_[d]) {
      const std::string& who = params_.drives[d].name + "." + behaviors_[b].name;
      conf.push_back({"raises." + who, R::kDriveRaises, channel_of(b), d});
      conf.push_back({"lowers." + who, R::kDriveLowers, channel_of(b), d});
    }
  }
  for (std::size_t b : exploration_behaviors_) {
    conf.push_back(
        {"holds." + params_.exploration.name + "." + behaviors_[b].name, R::kExplorationHolds, channel_of(b), 0});
  }
  return conf;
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
  std::fill(stimulus_active_.begin(), stimulus_active_.end(), false);
  std::fill(stimulus_started_.begin(), stimulus_started_.end(), false);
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
  const std::size_t t = stimuli_[k].target;
  return std::visit(Overloaded{[&](const stimulus::OnPercept& on) { return Present(on, percepts); },
                               [&](const stimulus::OnPerceptAbsent& on) { return !Present(on, percepts); },
                               [&](const stimulus::OnDominanceStart& on) {
                                 return started_[t] && state_.dominance_gap_s[t] >= on.rearm_s - kEps;
                               },
                               [&](const stimulus::OnDriveAbove& on) {
                                 return state_.drive[t] >= on.level - kEps && PresentIfAny(on, percepts);
                               },
                               [&](const stimulus::OnDriveBelow& on) {
                                 return state_.drive[t] <= on.level + kEps && PresentIfAny(on, percepts);
                               }},
                    params_.stimuli[k].on);
}

// the input of Evaluation: which behaviours dominate the actions performed (paper §5.2)
void EmotionEngine::EvaluateDominance(double t_s, const BehaviorFeedback& feedback) {
  for (std::size_t b = 0; b < behaviors_.size(); ++b) {
    const double threshold = behaviors_[b].mode == VoteMode::kCompetitive ? params_.dominance.competitive_influence
                                                                          : params_.dominance.cooperative_influence;
    const double influence = b < feedback.influence.size() ? feedback.influence[b] : 0.0;
    const bool dominates = influence > 0.0 && influence >= threshold - kEps;
    started_[b] = dominates && !prev_dominates_[b];
    if (started_[b]) {
      const double last = state_.last_dominated_s[b];
      state_.dominance_gap_s[b] = std::isnan(last) ? std::numeric_limits<double>::infinity() : t_s - last;
    }
    if (dominates) state_.last_dominated_s[b] = t_s;
    state_.dominates[b] = dominates;
    prev_dominates_[b] = dominates;
  }
  bool any_satisfied = false;
  for (std::size_t d = 0; d < params_.drives.size(); ++d) {
    bool satisfied = false;
    for (std::size_t b : drive_behaviors_[d]) satisfied = satisfied || state_.dominates[b];
    state_.drive_satisfied[d] = satisfied;
    any_satisfied = any_satisfied || satisfied;
  }
  for (std::size_t e = 0; e < params_.emotions.size(); ++e) {
    for (std::size_t b : emotion_behaviors_[e]) {
      if (state_.dominates[b]) state_.decay_on[e] = true;
    }
  }
  state_.exploration = any_satisfied ? 0.0 : 1.0;
}

// which stimuli hold (and have held for after_s), and which started to this tick
void EmotionEngine::UpdateStimuli(double t_s, double dt_s, const PerceptFrame& percepts) {
  for (std::size_t k = 0; k < params_.stimuli.size(); ++k) {
    const auto& s = params_.stimuli[k];
    double& since = state_.condition_since_s[k];
    const bool holds = s.enabled && Condition(k, percepts);
    const bool was_active = !std::isnan(since) && t_s - dt_s - since >= s.after_s - kEps;
    stimulus_active_[k] = false;
    stimulus_started_[k] = false;
    if (!holds) {
      since = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    if (std::isnan(since)) since = t_s;
    stimulus_active_[k] = t_s - since >= s.after_s - kEps;
    stimulus_started_[k] = stimulus_active_[k] && !was_active;
  }
}

void EmotionEngine::RunExcitation() {
  using R = ComponentRule;
  EngineComponent& c = *excitation_;
  c.accumulator.ClearVotes();
  for (std::size_t b = 0; b < c.behaviors.size(); ++b) {
    const ComponentBehavior& cb = c.behaviors[b];
    switch (cb.rule) {
      case R::kDriveExcitation:
        c.accumulator.Vote(cb.channel, b, params_.drives[cb.source].excitation_per_s, 1.0);
        break;
      case R::kEmotionBaseDecay:
        c.accumulator.Vote(cb.channel, b, -params_.emotions[cb.source].base_decay_per_s, 1.0);
        break;
      case R::kEmotionDecay:
        c.accumulator.Vote(cb.channel, b, -params_.emotions[cb.source].decay_per_s,
                           state_.decay_on[cb.source] ? 1.0 : 0.0);
        break;
      default: break;
    }
  }
  // a channel nobody votes on has no rate
  for (std::size_t ch = 0; ch < c.channel_names.size(); ++ch) c.accumulator.SetHold(ch, 0.0);
  c.accumulator.Accumulate(c.gains);
}

void EmotionEngine::RunEvaluation(double dt_s) {
  using R = ComponentRule;
  const std::size_t n_emotions = params_.emotions.size();
  const auto strength = [&](std::size_t ch) {
    return ch < n_emotions ? state_.emotion[ch] : state_.drive[ch - n_emotions];
  };
  EngineComponent& c = *evaluation_;
  c.accumulator.ClearVotes();
  for (std::size_t b = 0; b < c.behaviors.size(); ++b) {
    const ComponentBehavior& cb = c.behaviors[b];
    switch (cb.rule) {
      case R::kStimulusSet:
        c.accumulator.Vote(cb.channel, b, params_.stimuli[cb.source].set_to, stimulus_started_[cb.source] ? 1.0 : 0.0,
                           VoteMode::kCompetitive);
        break;
      case R::kHold: c.accumulator.Vote(cb.channel, b, strength(cb.channel), 1.0); break;
      case R::kExcite: c.accumulator.Vote(cb.channel, b, excitation_->accumulator.value(cb.channel) * dt_s, 1.0); break;
      case R::kSatisfy:
        c.accumulator.Vote(cb.channel, b, -params_.drives[cb.source].satisfaction_per_s * dt_s,
                           state_.drive_satisfied[cb.source] ? 1.0 : 0.0);
        break;
      case R::kStimulusRate:
        c.accumulator.Vote(cb.channel, b, params_.stimuli[cb.source].rate_per_s * dt_s,
                           stimulus_active_[cb.source] ? 1.0 : 0.0);
        break;
      case R::kInterdependency:
        // links read the start-of-tick strengths
        c.accumulator.Vote(cb.channel, b, params_.interdependencies[cb.source].rate_per_s * dt_s,
                           state_.emotion[links_[cb.source].first]);
        break;
      default: break;
    }
  }
  c.accumulator.Accumulate(c.gains);
  for (std::size_t ch = 0; ch < c.channel_names.size(); ++ch) {
    const int top = c.accumulator.top(ch);
    if (ch >= n_emotions) {
      state_.drive[ch - n_emotions] = std::clamp(c.accumulator.value(ch), -1.0, 1.0);
      continue;
    }
    double& x = state_.emotion[ch];
    x = std::clamp(c.accumulator.value(ch), 0.0, 1.0);
    // a set stimulus won: a new episode, decay waits until its behaviour dominates again
    if (top >= 0 && c.behaviors[static_cast<std::size_t>(top)].rule == R::kStimulusSet) {
      state_.decay_on[ch] = false;
    }
    if (x <= 0.0) state_.decay_on[ch] = false;
  }
}

// needy: at/above upper (and not at/below lower); sated: the reverse
GainTrend EmotionEngine::TrendOf(std::size_t d, int winner, const BehaviorFeedback& feedback) const {
  const auto& dp = params_.drives[d];
  const double x = state_.drive[d];
  const bool above = x >= dp.upper_threshold - kEps;
  const bool below = x <= dp.lower_threshold + kEps;
  bool actionable = false;
  for (std::size_t b : drive_behaviors_[d]) {
    actionable = actionable || (b < feedback.max_vote.size() && feedback.max_vote[b] > 0.0);
  }
  if (above && !below) {
    // a needy drive that lost the conflict yields: its gains fall
    const bool yields = actionable && winner >= 0 && static_cast<std::size_t>(winner) != d;
    return yields ? GainTrend::kFalling : GainTrend::kRising;
  }
  if (below && !above) return GainTrend::kFalling;
  return GainTrend::kHolding;
}

// conflict: needy drives with something to act on claim the one channel by priority; returns
// the winning drive or -1
int EmotionEngine::RunConflict(const BehaviorFeedback& feedback) {
  EngineComponent& k = *conflict_;
  k.accumulator.ClearVotes();
  for (std::size_t b = 0; b < k.behaviors.size(); ++b) {
    const std::size_t d = k.behaviors[b].source;
    bool actionable = false;
    for (std::size_t x : drive_behaviors_[d]) {
      actionable = actionable || (x < feedback.max_vote.size() && feedback.max_vote[x] > 0.0);
    }
    // TrendOf without a winner: rising exactly when needy
    const bool claims = actionable && TrendOf(d, -1, feedback) == GainTrend::kRising;
    k.accumulator.Vote(0, b, static_cast<double>(d), claims ? 1.0 / params_.drives[d].priority : 0.0,
                       VoteMode::kCompetitive);
  }
  k.accumulator.Accumulate(k.gains);
  const int top = k.accumulator.top(0);
  return top < 0 ? -1 : static_cast<int>(k.behaviors[static_cast<std::size_t>(top)].source);
}

void EmotionEngine::RunConflictAndConfiguration(double dt_s, const BehaviorFeedback& feedback,
                                                std::span<double> gains) {
  using R = ComponentRule;
  const int winner = RunConflict(feedback);
  for (std::size_t d = 0; d < params_.drives.size(); ++d) state_.trend[d] = TrendOf(d, winner, feedback);

  EngineComponent& c = *configuration_;
  c.accumulator.ClearVotes();
  for (std::size_t b = 0; b < c.behaviors.size(); ++b) {
    const ComponentBehavior& cb = c.behaviors[b];
    const std::size_t s = cb.source;
    switch (cb.rule) {
      case R::kEmotionShows:
      case R::kEmotionFades: {
        const auto& ep = params_.emotions[s];
        const bool shown = state_.emotion[s] >= ep.threshold - kEps;
        if (cb.rule == R::kEmotionShows) {
          c.accumulator.Vote(cb.channel, b, ep.gain_on, shown ? 1.0 : 0.0, VoteMode::kCompetitive);
        } else {
          c.accumulator.Vote(cb.channel, b, 0.0, shown ? 0.0 : 1.0, VoteMode::kCooperative, ep.gain_fall_per_s);
        }
        break;
      }
      case R::kDriveRaises:
        c.accumulator.Vote(cb.channel, b, 1.0, state_.trend[s] == GainTrend::kRising ? 1.0 : 0.0,
                           VoteMode::kCooperative, params_.drives[s].gain_rise_per_s);
        break;
      case R::kDriveLowers:
        c.accumulator.Vote(cb.channel, b, 0.0, state_.trend[s] == GainTrend::kFalling ? 1.0 : 0.0,
                           VoteMode::kCooperative, params_.drives[s].gain_fall_per_s);
        break;
      case R::kExplorationHolds:
        c.accumulator.Vote(cb.channel, b, params_.exploration.gain, 1.0, VoteMode::kCompetitive);
        break;
      default: break;
    }
  }
  c.accumulator.Accumulate(c.gains);
  // like Action Control with a servo: the gain moves to the merged target at the merged
  // velocity (0 = at once); a channel nobody voted on holds
  for (std::size_t ch = 0; ch < configured_.size(); ++ch) {
    const ChannelResult& r = c.accumulator.result(ch);
    if (r.top < 0) continue;
    double& g = gains[configured_[ch]];
    if (r.velocity <= 0.0) {
      g = r.value;
    } else if (r.value > g) {
      g = std::min(r.value, g + r.velocity * dt_s);
    } else {
      g = std::max(r.value, g - r.velocity * dt_s);
    }
  }
}

void EmotionEngine::Update(double t_s, double dt_s, const PerceptFrame& percepts, const BehaviorFeedback& feedback,
                           std::span<double> gains) {
  EvaluateDominance(t_s, feedback);
  UpdateStimuli(t_s, dt_s, percepts);
  RunExcitation();
  RunEvaluation(dt_s);
  RunConflictAndConfiguration(dt_s, feedback, gains);
}

}  // namespace mexi
