#pragma once
// A scenario (SPEC §3, docs/scenario-format.md): a scripted scene with actors on keyframed
// paths, sounds, scripted servo targets and the expectations a run must meet.
// Plain data; LoadScenario() parses and validates it and throws InputError (file, line, what).

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/servo_names.h"
#include "common/servo_types.h"
#include "scenario/expectation.h"

namespace mexi {

// caps on a scenario (docs/scenario-format.md#caps), each far above any real scene: more is
// refused at the first entry over the cap (file:line). The actor cap sits well below what was
// measured to break a run (docs/reliability.md#input-faults-and-what-each-does): 197 Tux fill the
// renderer's 2000 visual geoms (a MuJoCo warning, exit 1), 1651 balls overflow MuJoCo's stack
// when the scene compiles (exit 2).
inline constexpr std::size_t kMaxActors = 100;
inline constexpr std::size_t kMaxKeyframes = 10000;  // per actor's path
inline constexpr std::size_t kMaxSounds = 10000;
inline constexpr std::size_t kMaxServoKeyframes = 10000;
inline constexpr std::size_t kMaxExpectations = 1000;
// a seed is 32 bits: what std::mt19937 and std::seed_seq take whole (the scenario's and --seed)
inline constexpr std::uint64_t kMaxSeed = 4294967295u;

enum class ActorType { kFace, kTux, kToy, kBall };
enum class Interpolation { kLinear, kSmooth };

std::string_view Name(ActorType type);

struct Keyframe {
  double t_s = 0.0;
  Eigen::Vector3d pos_m = Eigen::Vector3d::Zero();  // world frame, metres
  std::optional<double> yaw_rad;                    // heading of the actor's front; unset: it faces the head
};

struct ActorSpec {
  std::string name;
  ActorType type = ActorType::kBall;
  std::string texture;                    // faces: photo:<name> | lfw:<0-99> | drawn:<name>
  std::optional<Eigen::Vector3d> color;   // rgb 0..1 (balls, the toy's first ball)
  std::optional<Eigen::Vector3d> color2;  // the toy's second ball
  double size_m = 0.0;                    // 0 = the type's default (docs/scenario-format.md)
  Interpolation interpolation = Interpolation::kLinear;
  std::vector<Keyframe> path;  // sorted by t, at least one
  int line = 0;                // where it was declared (for later errors)
};

struct SoundSpec {
  double t_s = 0.0;
  Eigen::Vector3d pos_m = Eigen::Vector3d::Zero();
  double loudness = 1.0;  // 0..1 at 1 m
  double duration_s = 1.0;
};

// scripted servo targets: from t on, these servos move to these angles at this speed
struct ServoKeyframe {
  double t_s = 0.0;
  std::array<std::optional<double>, kServoCount> target_rad;
  double velocity_rad_s = 0.0;  // 0 = as fast as the servo can
  std::optional<LedLevels> led_level;
  int line = 0;
};

struct Scenario {
  std::string file;  // where it was loaded from
  std::string name;  // the file's stem unless given
  double duration_s = 10.0;
  std::uint64_t seed = 1;
  std::vector<ActorSpec> actors;
  std::vector<SoundSpec> sounds;
  std::vector<ServoKeyframe> servo_script;  // sorted by t
  std::vector<Expectation> expectations;
};

/// Loads and validates a scenario file. @throws InputError naming the file, line and problem.
Scenario LoadScenario(const std::string& path);
/// The same, from YAML text (tests); `file` names it in errors.
Scenario ParseScenario(const std::string& yaml_text, const std::string& file);

/// The actor's position at time t (clamped to the path's ends).
Eigen::Vector3d PositionAt(const ActorSpec& actor, double t_s);
/// The actor's heading at t if its path sets one.
std::optional<double> YawAt(const ActorSpec& actor, double t_s);

}  // namespace mexi
