#pragma once
// The run's sound track: utterances placed at simulated times, mixed into one mono track as long
// as the run, written as speech.wav beside the trace and muxed into the video.
//
// The track is sparse: only the utterances' samples are stored, as sorted, disjoint pieces
// (overlapping or touching utterances are merged into one piece); the silence between them is
// not stored. MEXI speaks a few seconds a minute, and a dense track of a one-hour run at
// 22 050 Hz was 159 MB of int16 zeros (a run's memory budget is 300 MB, docs/performance.md).
// What it gives back (Window, WriteWav, Samples) is sample for sample what the dense track gave.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "speech/speech_synth.h"
#include "speech/subprocess.h"

namespace mexi {

class SpeechTrack {
 public:
  /// An empty (silent) track of `duration_s` at `sample_rate_hz`: nothing is stored yet.
  /// @throws std::invalid_argument.
  SpeechTrack(int sample_rate_hz, double duration_s);

  /// Mixes `utterance` in from `start_s` on (saturating int16 sum, so overlaps are kept, not
  /// replaced); the part past the end of the track is cut. Returns the end time (s).
  /// @throws std::invalid_argument when the utterance's sample rate differs from the track's.
  double Add(double start_s, const Utterance& utterance);

  /// The samples of [start_s, start_s + period_s), clipped to the track: one loop tick, for the
  /// mouth envelope. A window inside one piece is a span into it (no copy); any other (silence,
  /// or across a piece's edge) is mixed into a scratch buffer that the track owns, which grows to
  /// the largest window asked for and is then reused (no allocation per tick). The span is valid
  /// until the next Window or Add. Not thread-safe (the scratch buffer), although const.
  std::span<const int16_t> Window(double start_s, double period_s) const;

  /// True while some utterance is playing at `t_s`.
  bool IsSpeaking(double t_s) const;
  /// When the last added utterance ends (0 when none).
  double busy_until_s() const { return busy_until_s_; }

  /// Writes the whole track (silence included: a mono 16-bit PCM WAV exactly the track's
  /// length) with libsndfile, in chunks (the whole track is never held in memory).
  /// @throws WriteError (a std::runtime_error) naming the path; a file cut short is removed.
  void WriteWav(const std::string& path) const;
  /// Writes [start_s, start_s + duration_s) of the track (one utterance, for the sound card).
  void WriteWav(const std::string& path, double start_s, double duration_s) const;

  /// A copy of [start_s, start_s + duration_s), clipped to the track as Window is (for tests).
  std::vector<int16_t> Samples(double start_s, double duration_s) const;
  /// A copy of the whole track, silence included (for tests: it costs the track's full length).
  std::vector<int16_t> Samples() const;

  int sample_rate_hz() const { return sample_rate_hz_; }
  /// The track's length in samples (stored or not).
  std::size_t sample_count() const { return sample_count_; }
  double duration_s() const { return static_cast<double>(sample_count_) / sample_rate_hz_; }
  /// How many samples are stored (the pieces' total): what the track costs in memory.
  std::size_t stored_samples() const;
  /// How many disjoint pieces the utterances make.
  std::size_t piece_count() const { return pieces_.size(); }

 private:
  /// Utterance samples from sample `start` on; pieces never overlap or touch.
  struct Piece {
    std::size_t start = 0;
    std::vector<int16_t> pcm;
    std::size_t end() const { return start + pcm.size(); }
  };

  std::size_t SampleAt(double t_s) const;
  /// The sample range [a, b) that [start_s, start_s + duration_s) covers, clipped to the track.
  std::pair<std::size_t, std::size_t> Range(double start_s, double duration_s) const;
  /// Saturating-adds `samples` at sample `first` (inside the track), merging the pieces it meets.
  void Mix(std::size_t first, std::span<const int16_t> samples);
  /// Fills `out` with the track's samples from sample `first` on (zeros where nothing is stored).
  void CopyInto(std::size_t first, std::span<int16_t> out) const;
  void WriteRange(const std::string& path, std::size_t a, std::size_t b) const;

  int sample_rate_hz_;
  std::size_t sample_count_ = 0;
  std::vector<Piece> pieces_;                       // sorted by start
  std::vector<std::pair<double, double>> spans_s_;  // [start, end) of each utterance
  double busy_until_s_ = 0.0;
  mutable std::vector<int16_t> scratch_;  // Window's buffer across pieces and silence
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
