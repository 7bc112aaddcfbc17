#pragma once
// What a behaviour that speaks (Speak) needs from outside the Behavior System: the model
// tower's state of the previous tick and the voice. Apart from speak.h so that every behaviour
// can be connected to it (Behavior::ConnectSpeech) without knowing Speak.

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

#include "common/servo_names.h"

namespace mexi {

/// The four mouth servos in the order {upper_left, upper_right, lower_left, lower_right}.
using MouthPoseRad = std::array<double, 4>;
inline constexpr std::array<Servo, 4> kMouthServos = {Servo::kMouthUpperLeft, Servo::kMouthUpperRight,
                                                      Servo::kMouthLowerLeft, Servo::kMouthLowerRight};

/// What Speak needs from outside the Behavior System: the model tower's state of the previous
/// tick (the accumulator and the Emotion Engine run after the behaviours) and the voice. The
/// run's speech (rig/speech_director.h) implements it; without one, Speak stays silent.
class SpeechPort {
 public:
  virtual ~SpeechPort() = default;
  virtual std::optional<std::size_t> BehaviorIndex(std::string_view name) const = 0;
  virtual std::optional<std::size_t> EmotionIndex(std::string_view name) const = 0;
  virtual double Influence(std::size_t behavior) const = 0;  // I[b] of the last tick
  virtual double Emotion(std::size_t emotion) const = 0;     // strength of the last tick
  virtual double EmotionThreshold(std::size_t emotion) const = 0;
  /// Starts `utterance` (a trigger of config/speech.yaml) with its sound at t_s; false when it
  /// is unknown, cooling down, or MEXI is still speaking.
  virtual bool Say(std::string_view utterance, double t_s) = 0;
  /// Whether sound plays in the tick [t_s, t_s + period).
  virtual bool Speaking(double t_s) const = 0;
  /// The mouth the accumulator commanded in the last tick (what the lips open from).
  virtual MouthPoseRad LastMouthCommand() const = 0;
  /// Once per tick, in time order: `rest_rad` opened by that tick's audio envelope (the lip
  /// limits kept), and the opening in [0, 1] through *opening.
  virtual MouthPoseRad Mouth(double t_s, const MouthPoseRad& rest_rad, double* opening) = 0;
};

}  // namespace mexi
