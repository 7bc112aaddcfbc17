#pragma once
// Lip sync read back from a run's outputs: when the sound starts (trace.csv `speech.speaking`),
// when the commanded lower lip corner first moves, and how well its drop follows the audio of
// speech.wav: the loudness per tick, computed here from the samples (RMS, gated and scaled to
// [0, 1] as config/speech.yaml's `mouth` says, not smoothed), not taken from the twin.
// Shared by the lip-sync tests of the sim backend (tests/run) and the pty backend
// (tests/integration).

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "speech/mouth_envelope.h"
#include "speech/speech_track.h"
#include "test_utils/run_outputs.h"

namespace mexi::testing {

/// Pearson correlation of a[i] and b[i + lag] over the i where both exist; NaN if either is flat.
inline double Correlation(const std::vector<double>& a, const std::vector<double>& b, int lag = 0) {
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  int n = 0;
  for (int i = 0; i < static_cast<int>(a.size()); ++i) {
    const int j = i + lag;
    if (j < 0 || j >= static_cast<int>(b.size())) continue;
    sa += a[i], sb += b[j], saa += a[i] * a[i], sbb += b[j] * b[j], sab += a[i] * b[j];
    ++n;
  }
  const double va = saa - sa * sa / n, vb = sbb - sb * sb / n;
  return (va <= 0 || vb <= 0) ? NAN : (sab - sa * sb / n) / std::sqrt(va * vb);
}

struct LipSync {
  int sound_tick = -1;           // first row with speech.speaking = 1
  int first_move_tick = -1;      // first row from a quiet start where the lower-left target moves
  int end_tick = -1;             // last row of the utterance's sound
  double first_drop_rad = 0.0;   // how far the lower lip dropped in sound_tick
  std::vector<double> loudness;  // per tick of the utterance: speech.wav's level in [0, 1]
  std::vector<double> drop_rad;  // per tick of the utterance: rest - lower-left target
  double correlation(int lag = 0) const { return Correlation(loudness, drop_rad, lag); }
};

/// The first utterance of a run (its trace and its speech.wav; `mouth`: the run's envelope settings).
inline LipSync AnalyzeLipSync(const TraceColumns& trace, const std::string& wav_path, const EnvelopeParams& mouth,
                              const std::string& servo = "mouth_lower_left") {
  LipSync ls;
  const auto& speaking = trace.at("speech.speaking");
  const auto& target = trace.at("servo." + servo + ".target");
  const int rows = static_cast<int>(speaking.size());
  for (int k = 0; k < rows && ls.sound_tick < 0; ++k) {
    if (speaking[k] == 1.0) ls.sound_tick = k;
  }
  if (ls.sound_tick < 1) return ls;
  ls.end_tick = ls.sound_tick;
  while (ls.end_tick + 1 < rows && speaking[ls.end_tick + 1] == 1.0) ++ls.end_tick;
  // the target before the sound is the rest the lips open from
  const double rest_rad = target[ls.sound_tick - 1];
  for (int k = ls.sound_tick; k < rows && ls.first_move_tick < 0; ++k) {
    if (std::abs(target[k] - target[k - 1]) > 1e-6) ls.first_move_tick = k;
  }
  ls.first_drop_rad = rest_rad - target[ls.sound_tick];
  const Utterance wav = ReadWav(wav_path);
  const std::vector<double> rms = TickRms(wav.pcm, wav.sample_rate_hz, mouth.period_s);
  for (int k = ls.sound_tick; k <= ls.end_tick && k < static_cast<int>(rms.size()); ++k) {
    const double level = (rms[k] - mouth.gate_rms) / (mouth.full_open_rms - mouth.gate_rms);
    ls.loudness.push_back(rms[k] <= mouth.gate_rms ? 0.0 : std::clamp(level, 0.0, 1.0));
    ls.drop_rad.push_back(rest_rad - target[k]);
  }
  return ls;
}

}  // namespace mexi::testing
