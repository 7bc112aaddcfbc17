#include "emotion/emotion_params.h"

#include <cmath>
#include <optional>
#include <type_traits>
#include <variant>

#include <fmt/format.h>

#include "common/input_error.h"
#include "common/yaml_keys.h"

namespace mexi {

namespace {

namespace y = mexi::yaml;

using Params = EmotionParams;

Params::Emotion ReadEmotion(const std::string& file, const YAML::Node& n) {
  using E = Params::Emotion;
  const y::Key<E> keys[] = {y::Required("name", &E::name),
                            y::Optional("initial", &E::initial, 0.0, 1.0),
                            y::Optional("threshold", &E::threshold, 0.0, 1.0),
                            y::Optional("gain_on", &E::gain_on, 0.0, 1.0),
                            y::Optional("gain_fall_per_s", &E::gain_fall_per_s, 0.0, 1e6),
                            y::Optional("decay_per_s", &E::decay_per_s, 0.0, 1e6),
                            y::Optional("base_decay_per_s", &E::base_decay_per_s, 0.0, 1e6),
                            y::Optional("behaviors", &E::behaviors)};
  E e;
  e.line = y::LineOf(n);
  y::Read({file, n, "an emotion"}, keys, &e);
  return e;
}

Params::Drive ReadDrive(const std::string& file, const YAML::Node& n) {
  using D = Params::Drive;
  const y::Key<D> keys[] = {y::Required("name", &D::name),
                            y::Optional("initial", &D::initial, -1.0, 1.0),
                            y::Optional("excitation_per_s", &D::excitation_per_s, 0.0, 1e6),
                            y::Optional("upper_threshold", &D::upper_threshold, -1.0, 1.0),
                            y::Optional("lower_threshold", &D::lower_threshold, -1.0, 1.0),
                            y::Optional("satisfaction_per_s", &D::satisfaction_per_s, 0.0, 1e6),
                            y::Optional("gain_rise_per_s", &D::gain_rise_per_s, 0.0, 1e6),
                            y::Optional("gain_fall_per_s", &D::gain_fall_per_s, 0.0, 1e6),
                            y::Required("priority", &D::priority, 1, 1000),
                            y::Required("satisfied_by", &D::satisfied_by)};
  D d;
  d.line = y::LineOf(n);
  y::Read({file, n, "a drive"}, keys, &d);
  if (d.lower_threshold > d.upper_threshold) {
    y::Fail(file, n,
            fmt::format("drive '{}': lower_threshold {} is above upper_threshold {}", d.name, d.lower_threshold,
                        d.upper_threshold));
  }
  return d;
}

using Stimulus = Params::Stimulus;

// `on: <kind>` picks the alternative whose kOn it is
template <typename... On>
bool SetOn(std::string_view on, std::variant<On...>* v) {
  return ((on == On::kOn ? (v->template emplace<On>(), true) : false) || ...);
}

void ReadOn(const y::Slot& s, Stimulus* st) {
  const std::string on = y::String(s.file, s.value, s.what);
  if (!SetOn(on, &st->on)) {
    y::Fail(s.file, s.value,
            fmt::format("unknown 'on: {}' (percept, percept_absent, dominance_start, drive_above, drive_below)", on));
  }
}

// the percept a stimulus watches: its own (percept kinds), a drive's optional one, or none
stimulus::PerceptPresence* PresenceOf(stimulus::On* on) {
  return std::visit(
      [](auto& o) -> stimulus::PerceptPresence* {
        using On = std::decay_t<decltype(o)>;
        if constexpr (std::is_base_of_v<stimulus::PerceptPresence, On>) {
          return &o;
        } else if constexpr (std::is_base_of_v<stimulus::DriveLevel, On>) {
          return o.percept ? &*o.percept : nullptr;
        } else {
          return nullptr;
        }
      },
      *on);
}

stimulus::DriveLevel* DriveOf(stimulus::On* on) {
  return std::visit(
      [](auto& o) -> stimulus::DriveLevel* {
        if constexpr (std::is_base_of_v<stimulus::DriveLevel, std::decay_t<decltype(o)>>) return &o;
        return nullptr;
      },
      *on);
}

PerceptType PerceptTypeOf(const y::Slot& s) {
  const YAML::Node node = s.Require();
  const std::string text = y::String(s.file, node, s.what);
  for (int i = 0; i < kPerceptTypeCount; ++i) {
    const auto t = static_cast<PerceptType>(i);
    if (Name(t) == text) return t;
  }
  y::Fail(s.file, node, fmt::format("unknown percept '{}' (face, toy, tux, noise)", text));
}

// required by the percept kinds, optional for the drive kinds (the drive counts only while it is
// present), not read for dominance_start
void ReadPercept(const y::Slot& s, Stimulus* st) {
  if (auto* d = DriveOf(&st->on)) {
    if (s.value.IsDefined()) d->percept.emplace().type = PerceptTypeOf(s);
  } else if (auto* p = PresenceOf(&st->on)) {
    p->type = PerceptTypeOf(s);
  }
}

// a number of the watched percept (PresenceOf), ignored when there is none
y::Key<Stimulus> PresenceNumber(std::string_view key, double stimulus::PerceptPresence::*member, double hi) {
  return y::Optional<Stimulus>(key, [member, hi](const y::Slot& s, Stimulus* st) {
    if (auto* p = PresenceOf(&st->on)) p->*member = y::NumberIn(s.file, s.value, s.what, 0.0, hi);
  });
}

void ReadBehavior(const y::Slot& s, Stimulus* st) {
  if (auto* d = std::get_if<stimulus::OnDominanceStart>(&st->on)) d->behavior = y::String(s.file, s.Require(), s.what);
}

void ReadRearm(const y::Slot& s, Stimulus* st) {
  if (auto* d = std::get_if<stimulus::OnDominanceStart>(&st->on)) {
    d->rearm_s = y::NumberIn(s.file, s.value, s.what, 0.0, 1e9);
  }
}

void ReadDriveName(const y::Slot& s, Stimulus* st) {
  if (auto* d = DriveOf(&st->on)) d->drive = y::String(s.file, s.Require(), s.what);
}

void ReadDriveLevel(const y::Slot& s, Stimulus* st) {
  if (auto* d = DriveOf(&st->on)) d->level = y::NumberIn(s.file, s.Require(), s.what, -1.0, 1.0);
}

// exactly one of rate_per_s and set_to, checked before either value is read
void ReadRateOrSet(const y::Slot& rate, const y::Slot& set, Stimulus* st) {
  const bool has_rate = rate.value.IsDefined();
  const bool has_set = set.value.IsDefined();
  if (has_rate == has_set) y::Fail(set.file, set.map, "a stimulus needs exactly one of 'rate_per_s' and 'set_to'");
  if (has_rate && std::holds_alternative<stimulus::OnDominanceStart>(st->on)) {
    y::Fail(set.file, set.map, "'on: dominance_start' is an event: use 'set_to'");
  }
  if (has_rate) st->rate_per_s = y::NumberIn(rate.file, rate.Require(), rate.what, -1e6, 1e6);
  if (has_set) st->set_to = y::NumberIn(set.file, set.Require(), set.what, 0.0, 1.0);
}

Stimulus ReadStimulus(const std::string& file, const YAML::Node& n) {
  std::optional<y::Slot> rate;  // read with set_to
  const y::Key<Stimulus> keys[] = {
      y::Required("emotion", &Stimulus::emotion),
      y::Required<Stimulus>("on", ReadOn),
      y::Always<Stimulus>("percept", ReadPercept),
      PresenceNumber("min_strength", &stimulus::PerceptPresence::min_strength, 1.0),
      PresenceNumber("max_distance_m", &stimulus::PerceptPresence::max_distance_m, 1e6),
      y::Always<Stimulus>("behavior", ReadBehavior),
      y::Always<Stimulus>("drive", ReadDriveName),
      y::Always<Stimulus>("level", ReadDriveLevel),
      y::Optional("after_s", &Stimulus::after_s, 0.0, 1e9),
      y::Always<Stimulus>("rate_per_s", [&rate](const y::Slot& s, Stimulus*) { rate.emplace(s); }),
      y::Always<Stimulus>("set_to", [&rate](const y::Slot& s, Stimulus* st) { ReadRateOrSet(*rate, s, st); }),
      y::Optional<Stimulus>("rearm_s", ReadRearm),
      y::Optional("gain", &Stimulus::gain, 0.0, 1.0),
      y::Optional("enabled", &Stimulus::enabled)};
  Stimulus st;
  st.line = y::LineOf(n);
  y::Read({file, n, "a stimulus"}, keys, &st);
  return st;
}

Params::Interdependency ReadInterdependency(const std::string& file, const YAML::Node& n) {
  using I = Params::Interdependency;
  const y::Key<I> keys[] = {y::Required("from", &I::from), y::Required("to", &I::to),
                            y::Required("rate_per_s", &I::rate_per_s, -1e6, 1e6)};
  I link;
  link.line = y::LineOf(n);
  y::Read({file, n, "an interdependency"}, keys, &link);
  return link;
}

void ReadDominance(const y::Slot& s, Params* p) {
  using D = Params::Dominance;
  const y::Key<D> keys[] = {y::Optional("competitive_influence", &D::competitive_influence, 0.0, 1.0),
                            y::Optional("cooperative_influence", &D::cooperative_influence, 0.0, 1.0)};
  y::Read({s.file, s.value, "dominance"}, keys, &p->dominance);
}

void ReadExploration(const y::Slot& s, Params* p) {
  using X = Params::Exploration;
  const y::Key<X> keys[] = {y::Optional("name", &X::name), y::Required("behaviors", &X::behaviors),
                            y::Optional("gain", &X::gain, 0.0, 1.0)};
  p->exploration.line = y::LineOf(s.value);
  y::Read({s.file, s.value, "exploration"}, keys, &p->exploration);
}

// a list whose entries `read` reads: the emotions, drives, stimuli, interdependencies
template <typename E>
y::KeyReader<Params> Each(std::vector<E> Params::*list, E (*read)(const std::string&, const YAML::Node&)) {
  return [list, read](const y::Slot& s, Params* p) {
    for (const auto& n : y::List(s.file, s.value, s.what)) (p->*list).push_back(read(s.file, n));
  };
}

}  // namespace

EmotionParams ParseEmotionParams(const YAML::Node& root, const std::string& file) {
  const y::Key<Params> keys[] = {
      y::Optional<Params>("dominance", ReadDominance),
      y::Required<Params>("emotions", Each(&Params::emotions, ReadEmotion)),
      y::Optional<Params>("drives", Each(&Params::drives, ReadDrive)),
      y::Last(y::Optional<Params>("exploration", ReadExploration)),
      y::Optional<Params>("stimuli", Each(&Params::stimuli, ReadStimulus)),
      y::Optional<Params>("interdependencies", Each(&Params::interdependencies, ReadInterdependency))};
  EmotionParams p;
  p.file = file;
  y::Read({file, root, "emotion config"}, keys, &p);
  return p;
}

EmotionParams LoadEmotionParams(const std::string& path) { return ParseEmotionParams(y::LoadFile(path), path); }

}  // namespace mexi
