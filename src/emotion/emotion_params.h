#pragma once
// Immutable parameters of the Emotion Engine (SPEC §6, paper §5), loaded from
// config/emotion.yaml. Behaviour names are resolved against the Behavior System when the
// engine is built.

#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "common/percept.h"

namespace mexi {

/// What a stimulus reacts to: one type per `on:` kind (kOn names it).
namespace stimulus {

/// The strongest percept of a type counts as present: strength >= min_strength (and
/// distance_m <= max_distance_m when given).
struct PerceptPresence {
  PerceptType type = PerceptType::kFace;
  double min_strength = 0.0;
  double max_distance_m = std::numeric_limits<double>::infinity();  // no limit unless given
};

/// A drive's strength against a level, and optionally a percept present too (e.g. forced on).
struct DriveLevel {
  std::string drive;
  double level = 0.0;
  std::optional<PerceptPresence> percept;
};

struct OnPercept : PerceptPresence {
  static constexpr std::string_view kOn = "percept";
};
struct OnPerceptAbsent : PerceptPresence {
  static constexpr std::string_view kOn = "percept_absent";
};
/// The behaviour starts to dominate after rearm_s without (a one-frame perception dropout is
/// no new encounter).
struct OnDominanceStart {
  static constexpr std::string_view kOn = "dominance_start";
  std::string behavior;
  double rearm_s = 0.0;
};
struct OnDriveAbove : DriveLevel {  // drive >= level
  static constexpr std::string_view kOn = "drive_above";
};
struct OnDriveBelow : DriveLevel {  // drive <= level
  static constexpr std::string_view kOn = "drive_below";
};

using On = std::variant<OnPercept, OnPerceptAbsent, OnDominanceStart, OnDriveAbove, OnDriveBelow>;

}  // namespace stimulus

struct EmotionParams {
  /// An emotion, strength in [0, 1].
  struct Emotion {
    std::string name;
    double initial = 0.0;
    double threshold = 1.0;  // at/above: its behaviours' gains are set to gain_on
    double gain_on = 1.0;
    double gain_fall_per_s = 0.25;       // below threshold: gains fall to 0 at this rate
    double decay_per_s = 0.1;            // negative excitation once switched on by Evaluation
    double base_decay_per_s = 0.0;       // negative excitation that is always on
    std::vector<std::string> behaviors;  // show it; their dominance switches decay on
    int line = 0;
  };

  /// A homeostatic drive, strength in [-1, 1] (0 = homeostasis).
  struct Drive {
    std::string name;
    double initial = 0.0;
    double excitation_per_s = 0.02;   // positive time-triggered excitation
    double upper_threshold = 0.0;     // at/above: satisfying gains rise
    double lower_threshold = 0.0;     // at/below: satisfying gains fall
    double satisfaction_per_s = 0.1;  // decrease while a satisfying behaviour dominates
    double gain_rise_per_s = 0.1;
    double gain_fall_per_s = 0.1;
    int priority = 1;  // 1 = most important; unique
    std::vector<std::string> satisfied_by;
    int line = 0;
  };

  /// The exploratory drive: keeps its behaviours' gain constant; reported as a strength.
  struct Exploration {
    std::string name = "exploration";
    std::vector<std::string> behaviors;
    double gain = 1.0;
    int line = 0;
  };

  /// A rule that raises (rate_per_s) or sets (set_to) an emotion.
  struct Stimulus {
    std::string emotion;
    stimulus::On on;
    double after_s = 0.0;                                      // the condition must have held this long
    double rate_per_s = 0.0;                                   // while it holds, or
    double set_to = std::numeric_limits<double>::quiet_NaN();  // once when it starts to hold
    double gain = 1.0;    // g of its Evaluation behaviour (rate stimuli; sets always win)
    bool enabled = true;  // false: parsed and checked, but not built
    int line = 0;
  };

  /// d(to)/dt += rate_per_s * strength(from): negative inhibits, positive enforces.
  struct Interdependency {
    std::string from;
    std::string to;
    double rate_per_s = 0.0;
    int line = 0;
  };

  /// Evaluation: when a behaviour dominates the actions performed.
  struct Dominance {
    double competitive_influence = 1.0;  // competitive behaviours: I >= this (i.e. 1)
    double cooperative_influence = 0.5;  // cooperative behaviours: I >= this
  };

  std::string file;  // for errors at construction
  Dominance dominance;
  std::vector<Emotion> emotions;
  std::vector<Drive> drives;
  Exploration exploration;
  std::vector<Stimulus> stimuli;
  std::vector<Interdependency> interdependencies;
};

/// Parses the root of an emotion.yaml document. @throws InputError with the line.
EmotionParams ParseEmotionParams(const YAML::Node& root, const std::string& file);
/// Loads and parses an emotion.yaml file. @throws InputError.
EmotionParams LoadEmotionParams(const std::string& path);

}  // namespace mexi
