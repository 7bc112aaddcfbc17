#include "scenario/scenario.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "common/yaml_keys.h"

namespace mexi {

namespace y = mexi::yaml;

std::string_view Name(ActorType type) {
  switch (type) {
    case ActorType::kFace: return "face";
    case ActorType::kTux: return "tux";
    case ActorType::kToy: return "toy";
    case ActorType::kBall: return "ball";
  }
  return "?";
}

namespace {

// positions farther than this from the head are almost certainly a typo (mm for m)
constexpr double kMaxCoordinate_m = 50.0;
constexpr double kMaxDuration_s = 24.0 * 3600.0;

bool IsIdentifier(const std::string& s) {
  if (s.empty() || s.size() > 40) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  });
}

// the entry at `index` of a list capped at `cap` entries: the first one over is refused at its line
void CheckCount(const std::string& file, const YAML::Node& entry, std::size_t index, std::size_t cap,
                const std::string& list, const char* what) {
  if (index < cap) return;
  y::Fail(file, entry, fmt::format("{}: more than {} {} (the cap, docs/scenario-format.md#caps)", list, cap, what));
}

// photo:<name> names a file in <data>/faces: a plain name, never a path out of it
bool IsPhotoName(const std::string& name) {
  if (name.empty() || name.size() > 64 || name.front() == '.') return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
           c == '.';
  });
}

void CheckTexture(const std::string& file, const YAML::Node& node, const std::string& texture) {
  const auto colon = texture.find(':');
  const std::string scheme = texture.substr(0, colon);
  const std::string rest = colon == std::string::npos ? "" : texture.substr(colon + 1);
  if (colon == std::string::npos || rest.empty() || (scheme != "photo" && scheme != "lfw" && scheme != "drawn")) {
    y::Fail(file, node, fmt::format("texture '{}': expected photo:<name>, lfw:<0-99> or drawn:<name>", texture));
  }
  if (scheme == "photo" && (!IsPhotoName(rest) || rest.find("..") != std::string::npos)) {
    y::Fail(file, node,
            fmt::format("texture '{}': a photo is a file of data/faces named by letters, digits, '_', '-' "
                        "and '.' (no '/', no '..': nothing outside data/ is read)",
                        texture));
  }
  if (scheme == "lfw") {
    const bool digits = std::all_of(rest.begin(), rest.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (!digits || rest.size() > 2) {
      y::Fail(file, node, fmt::format("texture '{}': lfw:<n> needs a face number 0-99", texture));
    }
  }
}

Keyframe ParseKeyframe(const std::string& file, const YAML::Node& node) {
  const y::Key<Keyframe> keys[] = {
      y::Required("t", &Keyframe::t_s, 0.0, kMaxDuration_s, "keyframe t"),
      y::Required("pos", &Keyframe::pos_m, -kMaxCoordinate_m, kMaxCoordinate_m, "keyframe pos"),
      y::Optional("yaw", &Keyframe::yaw_rad, -10.0, 10.0)};
  Keyframe k;
  y::Read({file, node, "keyframe"}, keys, &k);
  return k;
}

void ReadActorName(const y::Slot& s, ActorSpec* a) {
  a->name = y::String(s.file, s.value, s.what);
  if (!IsIdentifier(a->name)) {
    y::Fail(s.file, s.value,
            fmt::format("actor name '{}': use letters, digits and '_' only (it names trace columns)", a->name));
  }
}

void ReadActorType(const y::Slot& s, ActorSpec* a) {
  const YAML::Node node = s.Require("actor " + a->name);
  const std::string type = y::String(s.file, node, s.what);
  if (type == "face") {
    a->type = ActorType::kFace;
  } else if (type == "tux") {
    a->type = ActorType::kTux;
  } else if (type == "toy") {
    a->type = ActorType::kToy;
  } else if (type == "ball") {
    a->type = ActorType::kBall;
  } else {
    y::Fail(s.file, node, fmt::format("unknown actor type '{}' (expected face, tux, toy or ball)", type));
  }
}

// faces need a texture, nothing else carries one
void ReadTexture(const y::Slot& s, ActorSpec* a) {
  if (!s.value.IsDefined()) {
    if (a->type == ActorType::kFace)
      y::Fail(s.file, s.map, fmt::format("face actor '{}': missing field 'texture'", a->name));
    return;
  }
  if (a->type != ActorType::kFace) y::Fail(s.file, s.value, "only face actors carry a texture");
  a->texture = y::String(s.file, s.value, s.what);
  CheckTexture(s.file, s.value, a->texture);
}

void ReadInterpolation(const y::Slot& s, ActorSpec* a) {
  const std::string v = y::String(s.file, s.value, s.what);
  if (v == "linear") {
    a->interpolation = Interpolation::kLinear;
  } else if (v == "smooth") {
    a->interpolation = Interpolation::kSmooth;
  } else {
    y::Fail(s.file, s.value, fmt::format("interpolation '{}': expected linear or smooth", v));
  }
}

// a path that sets a yaw anywhere sets it everywhere: keyframes without one hold the
// previous one's (the first ones take the first given)
void FillYaw(std::vector<Keyframe>* path) {
  const auto given = std::find_if(path->begin(), path->end(), [](const Keyframe& k) { return k.yaw_rad.has_value(); });
  if (given == path->end()) return;
  double last = *given->yaw_rad;
  for (auto& k : *path) {
    if (k.yaw_rad)
      last = *k.yaw_rad;
    else
      k.yaw_rad = last;
  }
}

void ReadPath(const y::Slot& s, ActorSpec* a) {
  const YAML::Node path = s.Require("actor " + a->name);
  if (!path.IsSequence() || path.size() == 0) {
    y::Fail(s.file, path, fmt::format("actor '{}': path must be a list of at least one keyframe", a->name));
  }
  for (std::size_t i = 0; i < path.size(); ++i) {
    CheckCount(s.file, path[i], i, kMaxKeyframes, fmt::format("actor '{}': path", a->name), "keyframes");
    Keyframe kf = ParseKeyframe(s.file, path[i]);
    if (!a->path.empty() && kf.t_s <= a->path.back().t_s) {
      y::Fail(
          s.file, path[i],
          fmt::format("actor '{}': keyframes out of order (t = {} after t = {})", a->name, kf.t_s, a->path.back().t_s));
    }
    a->path.push_back(kf);
  }
  FillYaw(&a->path);
}

ActorSpec ParseActor(const std::string& file, const YAML::Node& node) {
  const y::Key<ActorSpec> keys[] = {y::Required<ActorSpec>("name", ReadActorName, "actor name"),
                                    y::Always<ActorSpec>("type", ReadActorType, "actor type"),
                                    y::Always<ActorSpec>("texture", ReadTexture),
                                    y::Optional("color", &ActorSpec::color, 0.0, 1.0),
                                    y::Optional("color2", &ActorSpec::color2, 0.0, 1.0),
                                    y::Optional("size", &ActorSpec::size_m, 0.01, 2.0),
                                    y::Last(y::Always<ActorSpec>("path", ReadPath)),
                                    y::Optional<ActorSpec>("interpolation", ReadInterpolation)};
  ActorSpec a;
  a.line = y::LineOf(node);
  y::Read({file, node, "actor"}, keys, &a);
  return a;
}

SoundSpec ParseSound(const std::string& file, const YAML::Node& node) {
  const y::Key<SoundSpec> keys[] = {
      y::Required("t", &SoundSpec::t_s, 0.0, kMaxDuration_s, "sound t"),
      y::Required("pos", &SoundSpec::pos_m, -kMaxCoordinate_m, kMaxCoordinate_m, "sound pos"),
      y::Optional("loudness", &SoundSpec::loudness, 0.0, 10.0),
      y::Optional("duration", &SoundSpec::duration_s, 1e-3, 3600.0)};
  SoundSpec s;
  y::Read({file, node, "sound"}, keys, &s);
  return s;
}

void ReadTargets(const y::Slot& s, ServoKeyframe* k) {
  if (!s.value.IsMap()) y::Fail(s.file, s.value, "targets: expected a mapping servo_name: angle_rad");
  for (const auto& kv : s.value) {
    if (!kv.first.IsScalar()) y::Fail(s.file, kv.first, "targets: a servo name must be a plain name");
    const auto name = kv.first.Scalar();
    const auto index = ServoIndex(name);
    if (!index) y::Fail(s.file, kv.first, fmt::format("unknown servo '{}' (names: docs/model.md)", name));
    k->target_rad[*index] = y::NumberIn(s.file, kv.second, name, -3.2, 3.2);
  }
}

// levels are read as numbers and rounded (a scripted 127.6 is 128)
void ReadLeds(const y::Slot& s, ServoKeyframe* k) {
  const auto levels = y::Vector<std::array<double, kLedBlockCount>>(s.file, s.value, s.what, kLedBlockCount, 0, 255);
  LedLevels l{};
  for (std::size_t i = 0; i < kLedBlockCount; ++i) l[i] = static_cast<std::uint8_t>(std::lround(levels[i]));
  k->led_level = l;
}

ServoKeyframe ParseServoKeyframe(const std::string& file, const YAML::Node& node) {
  const y::Key<ServoKeyframe> keys[] = {y::Required("t", &ServoKeyframe::t_s, 0.0, kMaxDuration_s, "servo keyframe t"),
                                        y::Optional<ServoKeyframe>("targets", ReadTargets),
                                        y::Optional("velocity", &ServoKeyframe::velocity_rad_s, 0.0, 100.0),
                                        y::Optional<ServoKeyframe>("leds", ReadLeds)};
  ServoKeyframe k;
  k.line = y::LineOf(node);
  y::Read({file, node, "servo keyframe"}, keys, &k);
  return k;
}

std::pair<double, double> ParseWindow(const std::string& file, const YAML::Node& node) {
  const auto w = y::Vector<std::array<double, 2>>(file, node, "within", 2, 0, kMaxDuration_s);
  if (w[1] < w[0]) y::Fail(file, node, "within: [from, to] with from <= to");
  return {w[0], w[1]};
}

// the kind's part of an expectation (the parser sets the kind first)
EventExpectation& EventOf(Expectation* e) { return std::get<EventExpectation>(e->check); }
RangeExpectation& RangeOf(Expectation* e) { return std::get<RangeExpectation>(e->check); }

// every kind may be given a name (its default comes with the kind's key)
y::Key<Expectation> NameKey() {
  return y::Last(y::Optional<Expectation>(
      "name", [](const y::Slot& s, Expectation* e) { e->name = y::String(s.file, s.value, s.what); }));
}

void ReadCondition(const y::Slot& s, Expectation* e) {
  const std::string text = y::String(s.file, s.value, s.what);
  std::string error;
  const auto c = ParseCondition(text, &error);
  if (!c) y::Fail(s.file, s.value, fmt::format("event '{}': {}", text, error));
  EventExpectation event;
  event.condition = *c;
  e->check = std::move(event);
  e->name = text;
}

// within: [from, to], the kind's window
template <typename Kind>
void ReadWithin(const y::Slot& s, Expectation* e) {
  TimeWindow& w = std::get<Kind>(e->check).within;
  std::tie(w.from_s, w.to_s) = ParseWindow(s.file, s.value);
}

std::vector<y::Key<Expectation>> EventKeys() {
  return {y::Optional<Expectation>("event", ReadCondition), NameKey(),
          y::Optional<Expectation>(
              "after",
              [](const y::Slot& s, Expectation* e) { EventOf(e).after_event = y::String(s.file, s.value, s.what); }),
          y::Optional<Expectation>("within", ReadWithin<EventExpectation>),
          y::Optional<Expectation>("occurrence", [](const y::Slot& s, Expectation* e) {
            EventOf(e).occurrence = static_cast<int>(y::Integer(s.file, s.value, s.what, 1, 100000));
          })};
}

void ReadSignal(const y::Slot& s, Expectation* e) {
  RangeExpectation range;
  range.signal = y::String(s.file, s.value, s.what);
  e->name = "range " + range.signal;
  e->check = std::move(range);
}

// max, and min (read just before) below it
void ReadMax(const y::Slot& s, Expectation* e) {
  RangeExpectation& r = RangeOf(e);
  if (s.value.IsDefined()) r.max = y::Number(s.file, s.value, s.what);
  if (r.min > r.max) y::Fail(s.file, s.map, "range: min is above max");
}

void ReadBetween(const y::Slot& s, Expectation* e) {
  const YAML::Node& b = s.value;
  if (!b.IsSequence() || b.size() != 2) y::Fail(s.file, b, "between: expected [from_event, to_event]");
  RangeOf(e).from_event = y::String(s.file, b[0], s.what);
  RangeOf(e).to_event = y::String(s.file, b[1], s.what);
}

void ReadTrend(const y::Slot& s, Expectation* e) {
  const std::string trend = y::String(s.file, s.value, s.what);
  if (trend == "rising") {
    RangeOf(e).trend = RangeExpectation::Trend::kRising;
  } else if (trend == "falling") {
    RangeOf(e).trend = RangeExpectation::Trend::kFalling;
  } else {
    y::Fail(s.file, s.value, fmt::format("trend: '{}' is neither 'rising' nor 'falling'", trend));
  }
}

// min_change and slack: a number that only a trend can use
y::Key<Expectation> TrendTolerance(std::string_view key, double RangeExpectation::*member) {
  return y::Optional<Expectation>(key, [member](const y::Slot& s, Expectation* e) {
    RangeExpectation& r = RangeOf(e);
    r.*member = y::NumberIn(s.file, s.value, s.what, 0.0, 1e9);
    if (r.trend == RangeExpectation::Trend::kNone) y::Fail(s.file, s.map, "range: min_change and slack need a trend");
  });
}

// the shape of a range expectation (docs/scenario-format.md)
std::vector<y::Key<Expectation>> RangeKeys() {
  return {y::Optional<Expectation>("range", ReadSignal),
          NameKey(),
          y::Optional<Expectation>(
              "min", [](const y::Slot& s, Expectation* e) { RangeOf(e).min = y::Number(s.file, s.value, s.what); }),
          y::Always<Expectation>("max", ReadMax),
          y::Optional<Expectation>("within", ReadWithin<RangeExpectation>),
          y::Optional<Expectation>("between", ReadBetween),
          y::Optional<Expectation>("max_step",
                                   [](const y::Slot& s, Expectation* e) {
                                     RangeOf(e).max_step = y::NumberIn(s.file, s.value, s.what, 0.0, 1e9);
                                   }),
          y::Optional<Expectation>("trend", ReadTrend),
          TrendTolerance("min_change", &RangeExpectation::min_change),
          TrendTolerance("slack", &RangeExpectation::slack)};
}

void ReadOrder(const y::Slot& s, Expectation* e) {
  const YAML::Node& o = s.value;
  if (!o.IsSequence() || o.size() < 2) y::Fail(s.file, o, "order: expected a list of at least two event names");
  OrderExpectation order;
  for (const auto& n : o) order.events.push_back(y::String(s.file, n, "order entry"));
  e->check = std::move(order);
  e->name = "order";
}

std::vector<y::Key<Expectation>> OrderKeys() { return {y::Optional<Expectation>("order", ReadOrder), NameKey()}; }

// the kind is the first of its keys that the entry has: event, range or order
Expectation ParseExpectation(const std::string& file, const YAML::Node& node) {
  if (!node.IsMap()) y::Fail(file, node, "expectation: expected a mapping with event, range or order");
  Expectation e;
  e.line = y::LineOf(node);
  const std::pair<std::string_view, std::vector<y::Key<Expectation>>> kinds[] = {
      {"event expectation", EventKeys()}, {"range expectation", RangeKeys()}, {"order expectation", OrderKeys()}};
  for (const auto& [where, keys] : kinds) {
    if (!y::Field(node, keys.front().name).IsDefined()) continue;
    y::Read({file, node, where}, keys, &e);
    return e;
  }
  y::Fail(file, node, "expectation: needs one of 'event', 'range' or 'order'");
}

// the list under a root key; absent or empty: an empty sequence
YAML::Node ListOrEmpty(const y::Slot& s) {
  if (s.value.IsNull()) return YAML::Node(YAML::NodeType::Sequence);
  if (!s.value.IsSequence()) y::Fail(s.file, s.value, fmt::format("{}: expected a list", s.key));
  return s.value;
}

void ReadScenarioName(const y::Slot& s, Scenario* scenario) {
  scenario->name = y::String(s.file, s.value, s.what);
  if (!IsIdentifier(scenario->name)) {
    y::Fail(s.file, s.value, "name: use letters, digits and '_' only (it names the output folder)");
  }
}

void ReadActors(const y::Slot& s, Scenario* scenario) {
  const YAML::Node actors = ListOrEmpty(s);
  std::set<std::string> names;
  for (std::size_t i = 0; i < actors.size(); ++i) {
    CheckCount(s.file, actors[i], i, kMaxActors, "actors", "actors");
    ActorSpec actor = ParseActor(s.file, actors[i]);
    if (!names.insert(actor.name).second) {
      y::Fail(s.file, actors[i], fmt::format("actor '{}' is declared twice", actor.name));
    }
    scenario->actors.push_back(std::move(actor));
  }
}

void ReadSounds(const y::Slot& s, Scenario* scenario) {
  const YAML::Node sounds = ListOrEmpty(s);
  for (std::size_t i = 0; i < sounds.size(); ++i) {
    CheckCount(s.file, sounds[i], i, kMaxSounds, "sounds", "sounds");
    scenario->sounds.push_back(ParseSound(s.file, sounds[i]));
  }
}

void ReadServoScript(const y::Slot& s, Scenario* scenario) {
  const YAML::Node script = ListOrEmpty(s);
  std::vector<ServoKeyframe>& out = scenario->servo_script;
  for (std::size_t i = 0; i < script.size(); ++i) {
    CheckCount(s.file, script[i], i, kMaxServoKeyframes, "servo_script", "keyframes");
    ServoKeyframe k = ParseServoKeyframe(s.file, script[i]);
    if (!out.empty() && k.t_s < out.back().t_s) {
      y::Fail(s.file, script[i],
              fmt::format("servo_script: keyframes out of order (t = {} after t = {})", k.t_s, out.back().t_s));
    }
    out.push_back(k);
  }
}

// the events an expectation names (after, between, order) must be declared above it
void CheckEventReferences(const std::string& file, const YAML::Node& node, const Expectation& e,
                          const std::set<std::string>& events) {
  const EventExpectation* event = e.event();
  if (event && event->after_event && !events.count(*event->after_event)) {
    y::Fail(file, node, fmt::format("after: '{}' is not an event declared above", *event->after_event));
  }
  if (const RangeExpectation* range = e.range()) {
    for (const auto& ev : {range->from_event, range->to_event}) {
      if (ev && !events.count(*ev))
        y::Fail(file, node, fmt::format("between: '{}' is not an event declared above", *ev));
    }
  }
  if (const OrderExpectation* order = e.order()) {
    for (const auto& name : order->events) {
      if (!events.count(name)) y::Fail(file, node, fmt::format("order: '{}' is not an event declared above", name));
    }
  }
}

void ReadExpectations(const y::Slot& s, Scenario* scenario) {
  const YAML::Node expect = ListOrEmpty(s);
  std::set<std::string> events;
  for (std::size_t i = 0; i < expect.size(); ++i) {
    const YAML::Node n = expect[i];
    CheckCount(s.file, n, i, kMaxExpectations, "expect", "expectations");
    Expectation e = ParseExpectation(s.file, n);
    CheckEventReferences(s.file, n, e, events);
    if (e.event() && !events.insert(e.name).second) {
      y::Fail(s.file, n, fmt::format("event name '{}' is used twice", e.name));
    }
    scenario->expectations.push_back(std::move(e));
  }
}

}  // namespace

Scenario ParseScenario(const std::string& yaml_text, const std::string& file) {
  const YAML::Node root = y::LoadText(yaml_text, file);
  const y::Key<Scenario> keys[] = {y::Optional<Scenario>("name", ReadScenarioName),
                                   y::Required("duration", &Scenario::duration_s, 0.04, kMaxDuration_s),
                                   y::Optional("seed", &Scenario::seed, 0, kMaxSeed),
                                   y::Optional<Scenario>("actors", ReadActors),
                                   y::Optional<Scenario>("sounds", ReadSounds),
                                   y::Optional<Scenario>("servo_script", ReadServoScript),
                                   y::Optional<Scenario>("expect", ReadExpectations)};
  Scenario s;
  s.file = file;
  s.name = std::filesystem::path(file).stem().string();
  y::Read({file, root, "scenario"}, keys, &s);
  return s;
}

Scenario LoadScenario(const std::string& path) { return ParseScenario(y::ReadTextFile(path), path); }

namespace {
// index of the segment [k, k+1] that holds t, and the fraction within it
template <typename Fn>
auto Interpolate(const ActorSpec& a, double t_s, Fn&& value) {
  const auto& p = a.path;
  if (t_s <= p.front().t_s || p.size() == 1) return value(p.front());
  if (t_s >= p.back().t_s) return value(p.back());
  const auto it = std::upper_bound(p.begin(), p.end(), t_s, [](double t, const Keyframe& k) { return t < k.t_s; });
  const Keyframe& k1 = *it;
  const Keyframe& k0 = *(it - 1);
  double u = (t_s - k0.t_s) / (k1.t_s - k0.t_s);
  // smooth: ease in and out of every keyframe (zero velocity at keyframes)
  if (a.interpolation == Interpolation::kSmooth) u = u * u * (3.0 - 2.0 * u);
  return decltype(value(k0))((1.0 - u) * value(k0) + u * value(k1));
}
}  // namespace

Eigen::Vector3d PositionAt(const ActorSpec& actor, double t_s) {
  return Interpolate(actor, t_s, [](const Keyframe& k) -> Eigen::Vector3d { return k.pos_m; });
}

std::optional<double> YawAt(const ActorSpec& actor, double t_s) {
  // the parser fills every keyframe's yaw when any has one
  if (!actor.path.front().yaw_rad) return std::nullopt;
  return Interpolate(actor, t_s, [](const Keyframe& k) -> double { return *k.yaw_rad; });
}

}  // namespace mexi
