#pragma once
// The run's sound track: utterances placed at simulated times, mixed into one mono track as long
// as the run, written as speech.wav beside the trace and muxed into the video.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "speech/speech_synth.h"
#include "speech/subprocess.h"

namespace mexi {

class SpeechTrack {
 public:
  /// An empty (silent) track of `duration_s` at `sample_rate_hz`. @throws std::invalid_argument.
  SpeechTrack(int sample_rate_hz, double duration_s);

  /// Mixes `utterance` in from `start_s` on (saturating int16 sum, so overlaps are kept, not
  /// replaced); the part past the end of the track is cut. Returns the end time (s).
  /// @throws std::invalid_argument when the utterance's sample rate differs from the track's.
  double Add(double start_s, const Utterance& utterance);

  /// The samples of [start_s, start_s + period_s), clipped to the track: one loop tick, for the
  /// mouth envelope.
  std::span<const int16_t> Window(double start_s, double period_s) const;

  /// True while some utterance is playing at `t_s`.
  bool IsSpeaking(double t_s) const;
  /// When the last added utterance ends (0 when none).
  double busy_until_s() const { return busy_until_s_; }

  /// Writes a mono 16-bit PCM WAV with libsndfile. @throws std::runtime_error.
  void WriteWav(const std::string& path) const;
  /// Writes [start_s, start_s + duration_s) of the track (one utterance, for the sound card).
  void WriteWav(const std::string& path, double start_s, double duration_s) const;

  const std::vector<int16_t>& pcm() const { return pcm_; }
  int sample_rate_hz() const { return sample_rate_hz_; }
  double duration_s() const { return static_cast<double>(pcm_.size()) / sample_rate_hz_; }

 private:
  std::size_t SampleAt(double t_s) const;

  int sample_rate_hz_;
  std::vector<int16_t> pcm_;
  std::vector<std::pair<double, double>> spans_s_;  // [start, end) of each utterance
  double busy_until_s_ = 0.0;
};

/// Reads a WAV (any libsndfile format) as mono int16; several channels are averaged.
/// @throws std::runtime_error when it cannot be read.
Utterance ReadWav(const std::string& path);

/// Muxes `wav` into `video_mp4` as AAC, writing `out_mp4` (which must differ from the input):
/// ffmpeg -y -i video -i wav -c:v copy -c:a aac -shortest out. ffmpeg's output goes to
/// `log_path` when given. Does not throw: a missing ffmpeg or a failed run is in the status.
ToolStatus MuxAudio(const std::string& video_mp4, const std::string& wav, const std::string& out_mp4,
                    const std::string& log_path = "");

/// Hardware mode: plays `wav` on the default sound card with `aplay`. With `wait` it returns
/// when playback ended; without, at once (the loop keeps its pace; WaitTool collects it).
/// Best effort: returns a status (aplay missing, no card) and never throws.
ToolStatus PlayOnSoundCard(const std::string& wav, bool wait = false);

}  // namespace mexi
