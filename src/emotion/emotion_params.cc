#include "emotion/emotion_params.h"

#include <cmath>

#include <fmt/format.h>

#include "common/input_error.h"
#include "common/yaml_fields.h"

namespace mexi {

namespace {

namespace y = mexi::yaml;

std::vector<std::string> ReadNames(const std::string& file, const YAML::Node& map, const char* key,
                                   std::string_view where, bool required) {
  const YAML::Node node = required ? y::Require(file, map, key, where) : y::Field(map, key);
  if (!node.IsDefined()) return {};
  return y::Strings(file, node, key);
}

std::string RequiredString(const std::string& file, const YAML::Node& map, const char* key, std::string_view where) {
  return y::String(file, y::Require(file, map, key, where), key);
}

double RequiredNumber(const std::string& file, const YAML::Node& map, const char* key, std::string_view where,
                      double lo, double hi) {
  return y::NumberIn(file, y::Require(file, map, key, where), key, lo, hi);
}

PerceptType ReadPerceptType(const std::string& file, const YAML::Node& map) {
  const YAML::Node node = y::Require(file, map, "percept", "a stimulus");
  const std::string text = y::String(file, node, "percept");
  for (int i = 0; i < kPerceptTypeCount; ++i) {
    const auto t = static_cast<PerceptType>(i);
    if (Name(t) == text) return t;
  }
  y::Fail(file, node, fmt::format("unknown percept '{}' (face, toy, tux, noise)", text));
}

EmotionParams::Emotion ReadEmotion(const std::string& file, const YAML::Node& n) {
  y::CheckKeys(
      file, n, "an emotion",
      {"name", "initial", "threshold", "gain_on", "gain_fall_per_s", "decay_per_s", "base_decay_per_s", "behaviors"});
  EmotionParams::Emotion e;
  e.line = y::LineOf(n);
  e.name = RequiredString(file, n, "name", "an emotion");
  y::Get(file, n, "initial", &e.initial, 0.0, 1.0);
  y::Get(file, n, "threshold", &e.threshold, 0.0, 1.0);
  y::Get(file, n, "gain_on", &e.gain_on, 0.0, 1.0);
  y::Get(file, n, "gain_fall_per_s", &e.gain_fall_per_s, 0.0, 1e6);
  y::Get(file, n, "decay_per_s", &e.decay_per_s, 0.0, 1e6);
  y::Get(file, n, "base_decay_per_s", &e.base_decay_per_s, 0.0, 1e6);
  e.behaviors = ReadNames(file, n, "behaviors", "an emotion", false);
  return e;
}

EmotionParams::Drive ReadDrive(const std::string& file, const YAML::Node& n) {
  y::CheckKeys(file, n, "a drive",
               {"name", "initial", "excitation_per_s", "upper_threshold", "lower_threshold", "satisfaction_per_s",
                "gain_rise_per_s", "gain_fall_per_s", "priority", "satisfied_by"});
  EmotionParams::Drive d;
  d.line = y::LineOf(n);
  d.name = RequiredString(file, n, "name", "a drive");
  y::Get(file, n, "initial", &d.initial, -1.0, 1.0);
  y::Get(file, n, "excitation_per_s", &d.excitation_per_s, 0.0, 1e6);
  y::Get(file, n, "upper_threshold", &d.upper_threshold, -1.0, 1.0);
  y::Get(file, n, "lower_threshold", &d.lower_threshold, -1.0, 1.0);
  y::Get(file, n, "satisfaction_per_s", &d.satisfaction_per_s, 0.0, 1e6);
  y::Get(file, n, "gain_rise_per_s", &d.gain_rise_per_s, 0.0, 1e6);
  y::Get(file, n, "gain_fall_per_s", &d.gain_fall_per_s, 0.0, 1e6);
  d.priority = static_cast<int>(y::Integer(file, y::Require(file, n, "priority", "a drive"), "priority", 1, 1000));
  if (d.lower_threshold > d.upper_threshold) {
    y::Fail(file, n,
            fmt::format("drive '{}': lower_threshold {} is above upper_threshold {}", d.name, d.lower_threshold,
                        d.upper_threshold));
  }
  d.satisfied_by = ReadNames(file, n, "satisfied_by", "a drive", true);
  return d;
}

EmotionParams::Stimulus ReadStimulus(const std::string& file, const YAML::Node& n) {
  y::CheckKeys(file, n, "a stimulus",
               {"emotion", "on", "percept", "min_strength", "max_distance_m", "behavior", "drive", "level", "after_s",
                "rate_per_s", "set_to", "rearm_s", "gain", "enabled"});
  EmotionParams::Stimulus s;
  s.line = y::LineOf(n);
  s.emotion = RequiredString(file, n, "emotion", "a stimulus");
  const std::string on = RequiredString(file, n, "on", "a stimulus");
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
    y::Fail(file, n["on"],
            fmt::format("unknown 'on: {}' (percept, percept_absent, dominance_start, "
                        "drive_above, drive_below)",
                        on));
  }
  if (s.kind == K::kPercept || s.kind == K::kPerceptAbsent) {
    s.percept = ReadPerceptType(file, n);
    y::Get(file, n, "min_strength", &s.min_strength, 0.0, 1.0);
    // no limit unless given (infinity); a given one is a finite distance
    y::Get(file, n, "max_distance_m", &s.max_distance_m, 0.0, 1e6);
  } else if (s.kind == K::kDominanceStart) {
    s.behavior = RequiredString(file, n, "behavior", "a stimulus");
    y::Get(file, n, "rearm_s", &s.rearm_s, 0.0, 1e9);
  } else {
    s.drive = RequiredString(file, n, "drive", "a stimulus");
    s.level = RequiredNumber(file, n, "level", "a stimulus", -1.0, 1.0);
    // optional: the drive's state only counts while a percept is present
    if (n["percept"]) {
      s.with_percept = true;
      s.percept = ReadPerceptType(file, n);
      y::Get(file, n, "min_strength", &s.min_strength, 0.0, 1.0);
      y::Get(file, n, "max_distance_m", &s.max_distance_m, 0.0, 1e6);
    }
  }
  y::Get(file, n, "after_s", &s.after_s, 0.0, 1e9);
  const bool has_rate = n["rate_per_s"].IsDefined();
  const bool has_set = n["set_to"].IsDefined();
  if (has_rate == has_set) y::Fail(file, n, "a stimulus needs exactly one of 'rate_per_s' and 'set_to'");
  if (s.kind == K::kDominanceStart && has_rate) {
    y::Fail(file, n, "'on: dominance_start' is an event: use 'set_to'");
  }
  if (has_rate) s.rate_per_s = RequiredNumber(file, n, "rate_per_s", "a stimulus", -1e6, 1e6);
  if (has_set) s.set_to = RequiredNumber(file, n, "set_to", "a stimulus", 0.0, 1.0);
  y::Get(file, n, "gain", &s.gain, 0.0, 1.0);
  y::Get(file, n, "enabled", &s.enabled);
  return s;
}

}  // namespace

EmotionParams ParseEmotionParams(const YAML::Node& root, const std::string& file) {
  y::CheckKeys(file, root, "emotion config",
               {"dominance", "emotions", "drives", "exploration", "stimuli", "interdependencies"});
  EmotionParams p;
  p.file = file;
  if (const YAML::Node d = root["dominance"]) {
    y::CheckKeys(file, d, "dominance", {"competitive_influence", "cooperative_influence"});
    y::Get(file, d, "competitive_influence", &p.dominance.competitive_influence, 0.0, 1.0);
    y::Get(file, d, "cooperative_influence", &p.dominance.cooperative_influence, 0.0, 1.0);
  }
  const auto list = [&](const char* key, bool required) {
    const YAML::Node node = required ? y::Require(file, root, key, "emotion config") : y::Field(root, key);
    return node.IsDefined() ? y::List(file, node, key) : YAML::Node(YAML::NodeType::Sequence);
  };
  for (const auto& n : list("emotions", true)) p.emotions.push_back(ReadEmotion(file, n));
  for (const auto& n : list("drives", false)) p.drives.push_back(ReadDrive(file, n));
  for (const auto& n : list("stimuli", false)) p.stimuli.push_back(ReadStimulus(file, n));
  for (const auto& n : list("interdependencies", false)) {
    y::CheckKeys(file, n, "an interdependency", {"from", "to", "rate_per_s"});
    EmotionParams::Interdependency link;
    link.line = y::LineOf(n);
    link.from = RequiredString(file, n, "from", "an interdependency");
    link.to = RequiredString(file, n, "to", "an interdependency");
    link.rate_per_s = RequiredNumber(file, n, "rate_per_s", "an interdependency", -1e6, 1e6);
    p.interdependencies.push_back(std::move(link));
  }
  if (const YAML::Node x = root["exploration"]) {
    y::CheckKeys(file, x, "exploration", {"name", "behaviors", "gain"});
    p.exploration.line = y::LineOf(x);
    y::Get(file, x, "name", &p.exploration.name);
    p.exploration.behaviors = ReadNames(file, x, "behaviors", "exploration", true);
    y::Get(file, x, "gain", &p.exploration.gain, 0.0, 1.0);
  }
  return p;
}

EmotionParams LoadEmotionParams(const std::string& path) { return ParseEmotionParams(y::LoadFile(path), path); }

}  // namespace mexi
