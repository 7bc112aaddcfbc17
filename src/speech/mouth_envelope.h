#pragma once
// The mouth follows the voice: the audio's RMS per loop tick, normalised to [0, 1] and smoothed
// with a fast attack and a slower release, becomes a mouth opening; MouthPose turns an opening
// into offsets for the four lip-corner servos.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace mexi {

/// How audio level becomes a mouth opening (config/speech.yaml, section `mouth`).
struct EnvelopeParams {
  double period_s = 0.04;       // one loop tick (25 Hz)
  double full_open_rms = 0.12;  // RMS (fraction of full scale) that opens the mouth fully
  double gate_rms = 0.005;      // below this RMS the tick counts as silence
  double attack_s = 0.02;       // time constant while the level rises
  double release_s = 0.06;      // time constant while it falls
};

/// RMS of each tick of `pcm` as a fraction of full scale (0..1); the last, partial tick is
/// included. The reference that openings are compared with in tests.
std::vector<double> TickRms(std::span<const int16_t> pcm, int sample_rate_hz, double period_s);

/// Streaming envelope follower: one Update per tick with that tick's samples.
///   level  = clamp((rms - gate) / (full_open - gate), 0, 1), 0 below the gate
///   open  += (level - open) * (1 - exp(-period / tau)), tau = attack if level > open else release
class MouthEnvelope {
 public:
  explicit MouthEnvelope(const EnvelopeParams& params = {});

  /// Consumes one tick of audio (any length, also empty = silence); returns the opening [0, 1].
  double Update(std::span<const int16_t> tick_samples);
  /// The openings of a whole utterance, one per tick (from a fresh follower).
  std::vector<double> Openings(std::span<const int16_t> pcm, int sample_rate_hz) const;

  double opening() const { return opening_; }
  void Reset() { opening_ = 0.0; }
  const EnvelopeParams& params() const { return params_; }

 private:
  double Smooth(double level);

  EnvelopeParams params_;
  double attack_alpha_;
  double release_alpha_;
  double opening_ = 0.0;
};

/// Mouth servo angles as {upper_left, upper_right, lower_left, lower_right} (rad); + lifts a
/// corner on every servo.
using MouthAngles = std::array<double, 4>;

/// How far a fully open mouth moves the corners, per emotion (config/speech.yaml `mouth_shape`).
struct MouthShape {
  double upper_rad = 0.12;  // lift of the upper corners at opening 1 (>= 0)
  double lower_rad = 0.30;  // drop of the lower corners at opening 1 (>= 0)
};

inline constexpr double kMouthLimitRad = 0.6;            // every mouth servo's range is +-0.6 rad
inline constexpr double kMouthMaxLowerOverUpper = 0.15;  // lower - upper <= 0.15 rad (firmware)

/// Offsets that open the mouth by `opening` (clamped to [0, 1]): upper corners up by
/// opening*upper_rad, lower corners down by opening*lower_rad. They only widen the gap between
/// the lips, so they never break the lower-below-upper limit of a valid pose.
MouthAngles MouthPose(double opening, const MouthShape& shape = {});

/// base + offsets, clamped to +-0.6 rad, with each lower corner kept at most 0.15 rad above
/// its upper corner (the coupled limit the firmware enforces).
MouthAngles ApplyMouthOffsets(const MouthAngles& base_rad, const MouthAngles& offsets_rad);

}  // namespace mexi
