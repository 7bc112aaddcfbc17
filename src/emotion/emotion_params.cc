#include "emotion/emotion_params.h"

#include <cmath>

#include <fmt/format.h>

#include "common/input_error.h"

namespace mexi {

namespace {

int Line(const YAML::Node& node) { return node.Mark().line >= 0 ? node.Mark().line + 1 : 0; }

std::vector<std::string> ReadNames(const YamlSource& src, const YAML::Node& map, const char* key,
                                   bool required) {
  std::vector<std::string> names;
  const YAML::Node node = map[key];
  if (!node) {
    if (required) FailAt(src, map, fmt::format("missing '{}'", key));
    return names;
  }
  if (!node.IsSequence()) FailAt(src, node, fmt::format("'{}' must be a list of names", key));
  for (const auto& n : node) {
    if (!n.IsScalar()) FailAt(src, n, fmt::format("'{}' must be a list of names", key));
    names.push_back(n.as<std::string>());
  }
  return names;
}

PerceptType ReadPerceptType(const YamlSource& src, const YAML::Node& map) {
  const YAML::Node node = map["percept"];
  if (!node) FailAt(src, map, "missing 'percept'");
  if (!node.IsScalar()) FailAt(src, node, "'percept' must be a string");
  const std::string text = node.as<std::string>();
  for (int i = 0; i < kPerceptTypeCount; ++i) {
    const auto t = static_cast<PerceptType>(i);
    if (Name(t) == text) return t;
  }
  FailAt(src, node, fmt::format("unknown percept '{}' (face, toy, tux, noise)", text));
}

EmotionParams::Emotion ReadEmotion(const YamlSource& src, const YAML::Node& n) {
  CheckMapKeys(src, n, "an emotion", {"name", "initial", "threshold", "gain_on", "gain_fall_per_s",
                                      "decay_per_s", "base_decay_per_s", "behaviors"});
  EmotionParams::Emotion e;
  e.line = Line(n);
  e.name = ReadRequiredString(src, n, "name");
  e.initial = ReadDouble(src, n, "initial", e.initial, 0.0, 1.0);
  e.threshold = ReadDouble(src, n, "threshold", e.threshold, 0.0, 1.0);
  e.gain_on = ReadDouble(src, n, "gain_on", e.gain_on, 0.0, 1.0);
  e.gain_fall_per_s = ReadDouble(src, n, "gain_fall_per_s", e.gain_fall_per_s, 0.0, 1e6);
  e.decay_per_s = ReadDouble(src, n, "decay_per_s", e.decay_per_s, 0.0, 1e6);
  e.base_decay_per_s = ReadDouble(src, n, "base_decay_per_s", e.base_decay_per_s, 0.0, 1e6);
  e.behaviors = ReadNames(src, n, "behaviors", false);
  return e;
}

EmotionParams::Drive ReadDrive(const YamlSource& src, const YAML::Node& n) {
  CheckMapKeys(src, n, "a drive",
               {"name", "initial", "excitation_per_s", "upper_threshold", "lower_threshold",
                "satisfaction_per_s", "gain_rise_per_s", "gain_fall_per_s", "priority",
                "satisfied_by"});
  EmotionParams::Drive d;
  d.line = Line(n);
  d.name = ReadRequiredString(src, n, "name");
  d.initial = ReadDouble(src, n, "initial", d.initial, -1.0, 1.0);
  d.excitation_per_s = ReadDouble(src, n, "excitation_per_s", d.excitation_per_s, 0.0, 1e6);
  d.upper_threshold = ReadDouble(src, n, "upper_threshold", d.upper_threshold, -1.0, 1.0);
  d.lower_threshold = ReadDouble(src, n, "lower_threshold", d.lower_threshold, -1.0, 1.0);
  d.satisfaction_per_s = ReadDouble(src, n, "satisfaction_per_s", d.satisfaction_per_s, 0.0, 1e6);
  d.gain_rise_per_s = ReadDouble(src, n, "gain_rise_per_s", d.gain_rise_per_s, 0.0, 1e6);
  d.gain_fall_per_s = ReadDouble(src, n, "gain_fall_per_s", d.gain_fall_per_s, 0.0, 1e6);
  d.priority = static_cast<int>(ReadRequiredDouble(src, n, "priority", 1, 1000));
  if (static_cast<double>(d.priority) != n["priority"].as<double>()) {
    FailAt(src, n["priority"], "'priority' must be a whole number");
  }
  if (d.lower_threshold > d.upper_threshold) {
    FailAt(src, n, fmt::format("drive '{}': lower_threshold {} is above upper_threshold {}", d.name,
                               d.lower_threshold, d.upper_threshold));
  }
  d.satisfied_by = ReadNames(src, n, "satisfied_by", true);
  return d;
}

EmotionParams::Stimulus ReadStimulus(const YamlSource& src, const YAML::Node& n) {
  CheckMapKeys(src, n, "a stimulus",
               {"emotion", "on", "percept", "min_strength", "max_distance_m", "behavior", "drive",
                "level", "after_s", "rate_per_s", "set_to", "rearm_s"});
  EmotionParams::Stimulus s;
  s.line = Line(n);
  s.emotion = ReadRequiredString(src, n, "emotion");
  const std::string on = ReadRequiredString(src, n, "on");
  using K = EmotionParams::StimulusKind;
  if (on == "percept") {
    s.kind = K::kPercept;
  } else if (on == "percept_absent") {
    s.kind = K::kPerceptAbsent;
  } else if (on == "dominance_start") {
    s.kind = K::kDominanceStart;
  } else if (on == "drive_above") {
    s.kind = K::kDriveAbove;
  } else if (on == "drive_below") {
    s.kind = K::kDriveBelow;
  } else {
    FailAt(src, n["on"], fmt::format("unknown 'on: {}' (percept, percept_absent, dominance_start, "
                                     "drive_above, drive_below)", on));
  }
  if (s.kind == K::kPercept || s.kind == K::kPerceptAbsent) {
    s.percept = ReadPerceptType(src, n);
    s.min_strength = ReadDouble(src, n, "min_strength", s.min_strength, 0.0, 1.0);
    s.max_distance_m = ReadDouble(src, n, "max_distance_m", s.max_distance_m, 0.0,
                                  std::numeric_limits<double>::infinity());
  } else if (s.kind == K::kDominanceStart) {
    s.behavior = ReadRequiredString(src, n, "behavior");
    s.rearm_s = ReadDouble(src, n, "rearm_s", s.rearm_s, 0.0, 1e9);
  } else {
    s.drive = ReadRequiredString(src, n, "drive");
    s.level = ReadRequiredDouble(src, n, "level", -1.0, 1.0);
  }
  s.after_s = ReadDouble(src, n, "after_s", 0.0, 0.0, 1e9);
  const bool has_rate = static_cast<bool>(n["rate_per_s"]);
  const bool has_set = static_cast<bool>(n["set_to"]);
  if (has_rate == has_set) FailAt(src, n, "a stimulus needs exactly one of 'rate_per_s' and 'set_to'");
  if (s.kind == K::kDominanceStart && has_rate) {
    FailAt(src, n, "'on: dominance_start' is an event: use 'set_to'");
  }
  if (has_rate) s.rate_per_s = ReadRequiredDouble(src, n, "rate_per_s", -1e6, 1e6);
  if (has_set) s.set_to = ReadRequiredDouble(src, n, "set_to", 0.0, 1.0);
  return s;
}

}  // namespace

EmotionParams ParseEmotionParams(const YAML::Node& root, const YamlSource& src) {
  if (!root || !root.IsMap()) throw InputError(src.file, 0, "expected a map");
  CheckMapKeys(src, root, "emotion config",
               {"dominance", "emotions", "drives", "exploration", "stimuli", "interdependencies"});
  EmotionParams p;
  p.file = src.file;
  if (const YAML::Node d = root["dominance"]) {
    CheckMapKeys(src, d, "dominance", {"competitive_influence", "cooperative_influence"});
    p.dominance.competitive_influence =
        ReadDouble(src, d, "competitive_influence", p.dominance.competitive_influence, 0.0, 1.0);
    p.dominance.cooperative_influence =
        ReadDouble(src, d, "cooperative_influence", p.dominance.cooperative_influence, 0.0, 1.0);
  }
  const auto list = [&](const char* key, bool required) {
    const YAML::Node node = root[key];
    if (!node) {
      if (required) throw InputError(src.file, 0, fmt::format("missing '{}'", key));
      return YAML::Node(YAML::NodeType::Sequence);
    }
    if (!node.IsSequence()) FailAt(src, node, fmt::format("'{}' must be a list", key));
    return node;
  };
  for (const auto& n : list("emotions", true)) p.emotions.push_back(ReadEmotion(src, n));
  for (const auto& n : list("drives", false)) p.drives.push_back(ReadDrive(src, n));
  for (const auto& n : list("stimuli", false)) p.stimuli.push_back(ReadStimulus(src, n));
  for (const auto& n : list("interdependencies", false)) {
    CheckMapKeys(src, n, "an interdependency", {"from", "to", "rate_per_s"});
    EmotionParams::Interdependency link;
    link.line = Line(n);
    link.from = ReadRequiredString(src, n, "from");
    link.to = ReadRequiredString(src, n, "to");
    link.rate_per_s = ReadRequiredDouble(src, n, "rate_per_s", -1e6, 1e6);
    p.interdependencies.push_back(std::move(link));
  }
  if (const YAML::Node x = root["exploration"]) {
    CheckMapKeys(src, x, "exploration", {"name", "behaviors", "gain"});
    p.exploration.line = Line(x);
    p.exploration.name = ReadString(src, x, "name", p.exploration.name);
    p.exploration.behaviors = ReadNames(src, x, "behaviors", true);
    p.exploration.gain = ReadDouble(src, x, "gain", p.exploration.gain, 0.0, 1.0);
  }
  return p;
}

EmotionParams LoadEmotionParams(const std::string& path) {
  return ParseEmotionParams(LoadYamlFile(path), YamlSource{path});
}

}  // namespace mexi
