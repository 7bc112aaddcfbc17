#include "scenario/scenario.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "common/yaml_fields.h"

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
  y::CheckKeys(file, node, "keyframe", {"t", "pos", "yaw"});
  Keyframe k;
  k.t_s = y::NumberIn(file, y::Require(file, node, "t", "keyframe"), "keyframe t", 0.0, kMaxDuration_s);
  k.pos_m = y::Vector<Eigen::Vector3d>(file, y::Require(file, node, "pos", "keyframe"), "keyframe pos", 3,
                                       -kMaxCoordinate_m, kMaxCoordinate_m);
  if (auto yaw = y::Field(node, "yaw"); yaw.IsDefined()) k.yaw_rad = y::NumberIn(file, yaw, "yaw", -10, 10);
  return k;
}

ActorType ParseActorType(const std::string& file, const YAML::Node& node, const std::string& name) {
  const auto type_node = y::Require(file, node, "type", "actor " + name);
  const std::string type = y::String(file, type_node, "actor type");
  if (type == "face") return ActorType::kFace;
  if (type == "tux") return ActorType::kTux;
  if (type == "toy") return ActorType::kToy;
  if (type == "ball") return ActorType::kBall;
  y::Fail(file, type_node, fmt::format("unknown actor type '{}' (expected face, tux, toy or ball)", type));
}

// the fields that say how an actor looks and moves: texture, colours, size, interpolation
void ParseActorLook(const std::string& file, const YAML::Node& node, ActorSpec* a) {
  if (auto t = y::Field(node, "texture"); t.IsDefined()) {
    if (a->type != ActorType::kFace) y::Fail(file, t, "only face actors carry a texture");
    a->texture = y::String(file, t, "texture");
    CheckTexture(file, t, a->texture);
  } else if (a->type == ActorType::kFace) {
    y::Fail(file, node, fmt::format("face actor '{}': missing field 'texture'", a->name));
  }
  if (auto c = y::Field(node, "color"); c.IsDefined()) a->color = y::Vector<Eigen::Vector3d>(file, c, "color", 3, 0, 1);
  if (auto c = y::Field(node, "color2"); c.IsDefined())
    a->color2 = y::Vector<Eigen::Vector3d>(file, c, "color2", 3, 0, 1);
  if (auto s = y::Field(node, "size"); s.IsDefined()) a->size_m = y::NumberIn(file, s, "size", 0.01, 2.0);
  if (auto i = y::Field(node, "interpolation"); i.IsDefined()) {
    const std::string v = y::String(file, i, "interpolation");
    if (v == "linear")
      a->interpolation = Interpolation::kLinear;
    else if (v == "smooth")
      a->interpolation = Interpolation::kSmooth;
    else
      y::Fail(file, i, fmt::format("interpolation '{}': expected linear or smooth", v));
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

std::vector<Keyframe> ParsePath(const std::string& file, const YAML::Node& node, const std::string& name) {
  const auto path = y::Require(file, node, "path", "actor " + name);
  if (!path.IsSequence() || path.size() == 0) {
    y::Fail(file, path, fmt::format("actor '{}': path must be a list of at least one keyframe", name));
  }
  std::vector<Keyframe> keyframes;
  for (std::size_t i = 0; i < path.size(); ++i) {
    CheckCount(file, path[i], i, kMaxKeyframes, fmt::format("actor '{}': path", name), "keyframes");
    Keyframe kf = ParseKeyframe(file, path[i]);
    if (!keyframes.empty() && kf.t_s <= keyframes.back().t_s) {
      y::Fail(
          file, path[i],
          fmt::format("actor '{}': keyframes out of order (t = {} after t = {})", name, kf.t_s, keyframes.back().t_s));
    }
    keyframes.push_back(kf);
  }
  FillYaw(&keyframes);
  return keyframes;
}

ActorSpec ParseActor(const std::string& file, const YAML::Node& node) {
  y::CheckKeys(file, node, "actor", {"name", "type", "texture", "color", "color2", "size", "path", "interpolation"});
  ActorSpec a;
  a.line = y::LineOf(node);
  a.name = y::String(file, y::Require(file, node, "name", "actor"), "actor name");
  if (!IsIdentifier(a.name)) {
    y::Fail(file, node["name"],
            fmt::format("actor name '{}': use letters, digits and '_' only (it names trace columns)", a.name));
  }
  a.type = ParseActorType(file, node, a.name);
  ParseActorLook(file, node, &a);
  a.path = ParsePath(file, node, a.name);
  return a;
}

SoundSpec ParseSound(const std::string& file, const YAML::Node& node) {
  y::CheckKeys(file, node, "sound", {"t", "pos", "loudness", "duration"});
  SoundSpec s;
  s.t_s = y::NumberIn(file, y::Require(file, node, "t", "sound"), "sound t", 0, kMaxDuration_s);
  s.pos_m = y::Vector<Eigen::Vector3d>(file, y::Require(file, node, "pos", "sound"), "sound pos", 3, -kMaxCoordinate_m,
                                       kMaxCoordinate_m);
  if (auto l = y::Field(node, "loudness"); l.IsDefined()) s.loudness = y::NumberIn(file, l, "loudness", 0, 10);
  if (auto d = y::Field(node, "duration"); d.IsDefined()) s.duration_s = y::NumberIn(file, d, "duration", 1e-3, 3600);
  return s;
}

ServoKeyframe ParseServoKeyframe(const std::string& file, const YAML::Node& node) {
  y::CheckKeys(file, node, "servo keyframe", {"t", "targets", "velocity", "leds"});
  ServoKeyframe k;
  k.line = y::LineOf(node);
  k.t_s = y::NumberIn(file, y::Require(file, node, "t", "servo keyframe"), "servo keyframe t", 0, kMaxDuration_s);
  if (auto targets = y::Field(node, "targets"); targets.IsDefined()) {
    if (!targets.IsMap()) y::Fail(file, targets, "targets: expected a mapping servo_name: angle_rad");
    for (const auto& kv : targets) {
      if (!kv.first.IsScalar()) y::Fail(file, kv.first, "targets: a servo name must be a plain name");
      const auto name = kv.first.Scalar();
      const auto index = ServoIndex(name);
      if (!index) y::Fail(file, kv.first, fmt::format("unknown servo '{}' (names: docs/model.md)", name));
      k.target_rad[*index] = y::NumberIn(file, kv.second, name, -3.2, 3.2);
    }
  }
  if (auto v = y::Field(node, "velocity"); v.IsDefined()) k.velocity_rad_s = y::NumberIn(file, v, "velocity", 0, 100);
  if (auto leds = y::Field(node, "leds"); leds.IsDefined()) {
    const auto levels = y::Vector<std::array<double, kLedBlockCount>>(file, leds, "leds", kLedBlockCount, 0, 255);
    LedLevels l{};
    for (std::size_t i = 0; i < kLedBlockCount; ++i) l[i] = static_cast<std::uint8_t>(std::lround(levels[i]));
    k.led_level = l;
  }
  return k;
}

std::pair<double, double> ParseWindow(const std::string& file, const YAML::Node& node) {
  const auto w = y::Vector<std::array<double, 2>>(file, node, "within", 2, 0, kMaxDuration_s);
  if (w[1] < w[0]) y::Fail(file, node, "within: [from, to] with from <= to");
  return {w[0], w[1]};
}

EventExpectation ParseEvent(const std::string& file, const YAML::Node& node, const YAML::Node& ev, std::string* name) {
  y::CheckKeys(file, node, "event expectation", {"event", "name", "after", "within", "occurrence"});
  EventExpectation e;
  const std::string text = y::String(file, ev, "event");
  std::string error;
  auto c = ParseCondition(text, &error);
  if (!c) y::Fail(file, ev, fmt::format("event '{}': {}", text, error));
  e.condition = *c;
  *name = text;
  if (auto a = y::Field(node, "after"); a.IsDefined()) e.after_event = y::String(file, a, "after");
  if (auto w = y::Field(node, "within"); w.IsDefined()) std::tie(e.within.from_s, e.within.to_s) = ParseWindow(file, w);
  if (auto oc = y::Field(node, "occurrence"); oc.IsDefined())
    e.occurrence = static_cast<int>(y::Integer(file, oc, "occurrence", 1, 100000));
  return e;
}

// the shape fields of a range expectation (docs/scenario-format.md)
void ParseRangeShape(const std::string& file, const YAML::Node& node, RangeExpectation* e) {
  if (auto b = y::Field(node, "between"); b.IsDefined()) {
    if (!b.IsSequence() || b.size() != 2) y::Fail(file, b, "between: expected [from_event, to_event]");
    e->from_event = y::String(file, b[0], "between");
    e->to_event = y::String(file, b[1], "between");
  }
  if (auto m = y::Field(node, "max_step"); m.IsDefined()) e->max_step = y::NumberIn(file, m, "max_step", 0.0, 1e9);
  if (auto t = y::Field(node, "trend"); t.IsDefined()) {
    const std::string trend = y::String(file, t, "trend");
    if (trend == "rising") {
      e->trend = RangeExpectation::Trend::kRising;
    } else if (trend == "falling") {
      e->trend = RangeExpectation::Trend::kFalling;
    } else {
      y::Fail(file, t, fmt::format("trend: '{}' is neither 'rising' nor 'falling'", trend));
    }
  }
  y::Get(file, node, "min_change", &e->min_change, 0.0, 1e9);
  y::Get(file, node, "slack", &e->slack, 0.0, 1e9);
  if (e->trend == RangeExpectation::Trend::kNone && (node["min_change"] || node["slack"])) {
    y::Fail(file, node, "range: min_change and slack need a trend");
  }
}

RangeExpectation ParseRange(const std::string& file, const YAML::Node& node, const YAML::Node& r, std::string* name) {
  y::CheckKeys(file, node, "range expectation",
               {"range", "name", "min", "max", "within", "between", "max_step", "trend", "min_change", "slack"});
  RangeExpectation e;
  e.signal = y::String(file, r, "range");
  *name = "range " + e.signal;
  if (auto mn = y::Field(node, "min"); mn.IsDefined()) e.min = y::Number(file, mn, "min");
  if (auto mx = y::Field(node, "max"); mx.IsDefined()) e.max = y::Number(file, mx, "max");
  if (e.min > e.max) y::Fail(file, node, "range: min is above max");
  if (auto w = y::Field(node, "within"); w.IsDefined()) std::tie(e.within.from_s, e.within.to_s) = ParseWindow(file, w);
  ParseRangeShape(file, node, &e);
  return e;
}

Expectation ParseExpectation(const std::string& file, const YAML::Node& node) {
  if (!node.IsMap()) y::Fail(file, node, "expectation: expected a mapping with event, range or order");
  Expectation e;
  e.line = y::LineOf(node);
  if (auto ev = y::Field(node, "event"); ev.IsDefined()) {
    e.check = ParseEvent(file, node, ev, &e.name);
  } else if (auto r = y::Field(node, "range"); r.IsDefined()) {
    e.check = ParseRange(file, node, r, &e.name);
  } else if (auto o = y::Field(node, "order"); o.IsDefined()) {
    y::CheckKeys(file, node, "order expectation", {"order", "name"});
    if (!o.IsSequence() || o.size() < 2) y::Fail(file, o, "order: expected a list of at least two event names");
    OrderExpectation order;
    for (const auto& n : o) order.events.push_back(y::String(file, n, "order entry"));
    e.check = std::move(order);
    e.name = "order";
  } else {
    y::Fail(file, node, "expectation: needs one of 'event', 'range' or 'order'");
  }
  if (auto n = y::Field(node, "name"); n.IsDefined()) e.name = y::String(file, n, "name");
  return e;
}

}  // namespace

namespace {

void ParseHeader(const std::string& file, const YAML::Node& root, Scenario* s) {
  s->file = file;
  s->name = std::filesystem::path(file).stem().string();
  if (auto n = y::Field(root, "name"); n.IsDefined()) {
    s->name = y::String(file, n, "name");
    if (!IsIdentifier(s->name)) y::Fail(file, n, "name: use letters, digits and '_' only (it names the output folder)");
  }
  s->duration_s = y::NumberIn(file, y::Require(file, root, "duration", "scenario"), "duration", 0.04, kMaxDuration_s);
  if (auto seed = y::Field(root, "seed"); seed.IsDefined()) {
    s->seed = static_cast<std::uint64_t>(y::Integer(file, seed, "seed", 0, static_cast<long long>(kMaxSeed)));
  }
}

// the list under `key`; an absent or empty one: an empty sequence
YAML::Node OptionalList(const std::string& file, const YAML::Node& root, const char* key) {
  auto list = y::Field(root, key);
  if (!list.IsDefined() || list.IsNull()) return YAML::Node(YAML::NodeType::Sequence);
  if (!list.IsSequence()) y::Fail(file, list, fmt::format("{}: expected a list", key));
  return list;
}

void ParseActors(const std::string& file, const YAML::Node& root, Scenario* s) {
  const auto actors = OptionalList(file, root, "actors");
  std::set<std::string> names;
  for (std::size_t i = 0; i < actors.size(); ++i) {
    CheckCount(file, actors[i], i, kMaxActors, "actors", "actors");
    ActorSpec actor = ParseActor(file, actors[i]);
    if (!names.insert(actor.name).second) {
      y::Fail(file, actors[i], fmt::format("actor '{}' is declared twice", actor.name));
    }
    s->actors.push_back(std::move(actor));
  }
}

void ParseSounds(const std::string& file, const YAML::Node& root, Scenario* s) {
  const auto sounds = OptionalList(file, root, "sounds");
  for (std::size_t i = 0; i < sounds.size(); ++i) {
    CheckCount(file, sounds[i], i, kMaxSounds, "sounds", "sounds");
    s->sounds.push_back(ParseSound(file, sounds[i]));
  }
}

void ParseServoScript(const std::string& file, const YAML::Node& root, Scenario* s) {
  const auto script = OptionalList(file, root, "servo_script");
  for (std::size_t i = 0; i < script.size(); ++i) {
    CheckCount(file, script[i], i, kMaxServoKeyframes, "servo_script", "keyframes");
    ServoKeyframe k = ParseServoKeyframe(file, script[i]);
    if (!s->servo_script.empty() && k.t_s < s->servo_script.back().t_s) {
      y::Fail(
          file, script[i],
          fmt::format("servo_script: keyframes out of order (t = {} after t = {})", k.t_s, s->servo_script.back().t_s));
    }
    s->servo_script.push_back(k);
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

void ParseExpectations(const std::string& file, const YAML::Node& root, Scenario* s) {
  const auto expect = OptionalList(file, root, "expect");
  std::set<std::string> events;
  for (std::size_t i = 0; i < expect.size(); ++i) {
    const YAML::Node n = expect[i];
    CheckCount(file, n, i, kMaxExpectations, "expect", "expectations");
    Expectation e = ParseExpectation(file, n);
    CheckEventReferences(file, n, e, events);
    if (e.event() && !events.insert(e.name).second) {
      y::Fail(file, n, fmt::format("event name '{}' is used twice", e.name));
    }
    s->expectations.push_back(std::move(e));
  }
}

}  // namespace

Scenario ParseScenario(const std::string& yaml_text, const std::string& file) {
  const YAML::Node root = y::LoadText(yaml_text, file);
  y::CheckKeys(file, root, "scenario", {"name", "duration", "seed", "actors", "sounds", "servo_script", "expect"});
  Scenario s;
  ParseHeader(file, root, &s);
  ParseActors(file, root, &s);
  ParseSounds(file, root, &s);
  ParseServoScript(file, root, &s);
  ParseExpectations(file, root, &s);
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
