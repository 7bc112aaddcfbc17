#include "speech/speech_track.h"

#include <sndfile.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mexi {

SpeechTrack::SpeechTrack(int sample_rate_hz, double duration_s) : sample_rate_hz_(sample_rate_hz) {
  if (sample_rate_hz <= 0 || !(duration_s >= 0.0) || duration_s > 24 * 3600.0) {
    throw std::invalid_argument("speech track: need a positive sample rate and a duration in [0, 1 day]");
  }
  pcm_.assign(static_cast<std::size_t>(std::llround(duration_s * sample_rate_hz)), 0);
}

std::size_t SpeechTrack::SampleAt(double t_s) const {
  if (!(t_s > 0.0)) return 0;
  return std::min(pcm_.size(), static_cast<std::size_t>(std::llround(t_s * sample_rate_hz_)));
}

double SpeechTrack::Add(double start_s, const Utterance& utterance) {
  if (utterance.sample_rate_hz != sample_rate_hz_) {
    throw std::invalid_argument("speech track: utterance at " + std::to_string(utterance.sample_rate_hz) +
                                " Hz, track at " + std::to_string(sample_rate_hz_) + " Hz");
  }
  const std::size_t first = SampleAt(start_s);
  const std::size_t n = std::min(utterance.pcm.size(), pcm_.size() - first);
  for (std::size_t i = 0; i < n; ++i) {
    const int sum = static_cast<int>(pcm_[first + i]) + utterance.pcm[i];
    pcm_[first + i] = static_cast<int16_t>(std::clamp(sum, -32768, 32767));
  }
  const double end_s = std::max(0.0, start_s) + utterance.duration_s();
  spans_s_.emplace_back(std::max(0.0, start_s), end_s);
  busy_until_s_ = std::max(busy_until_s_, end_s);
  return end_s;
}

std::span<const int16_t> SpeechTrack::Window(double start_s, double period_s) const {
  const std::size_t a = SampleAt(start_s), b = SampleAt(start_s + period_s);
  return std::span<const int16_t>(pcm_).subspan(a, b - a);
}

bool SpeechTrack::IsSpeaking(double t_s) const {
  for (const auto& [a, b] : spans_s_) {
    if (t_s >= a && t_s < b) return true;
  }
  return false;
}

namespace {
void WriteMonoWav(const std::string& path, int sample_rate_hz, std::span<const int16_t> pcm) {
  SF_INFO info{};
  info.samplerate = sample_rate_hz;
  info.channels = 1;
  info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  SNDFILE* file = sf_open(path.c_str(), SFM_WRITE, &info);
  if (file == nullptr) throw std::runtime_error("cannot write " + path + ": " + sf_strerror(nullptr));
  const sf_count_t written = sf_write_short(file, pcm.data(), static_cast<sf_count_t>(pcm.size()));
  const int close_error = sf_close(file);
  if (written != static_cast<sf_count_t>(pcm.size()) || close_error != 0) {
    throw std::runtime_error("cannot write " + path + ": short write");
  }
}
}  // namespace

void SpeechTrack::WriteWav(const std::string& path) const { WriteMonoWav(path, sample_rate_hz_, pcm_); }

void SpeechTrack::WriteWav(const std::string& path, double start_s, double duration_s) const {
  WriteMonoWav(path, sample_rate_hz_, Window(start_s, duration_s));
}

Utterance ReadWav(const std::string& path) {
  SF_INFO info{};
  SNDFILE* file = sf_open(path.c_str(), SFM_READ, &info);
  if (file == nullptr) throw std::runtime_error("cannot read " + path + ": " + sf_strerror(nullptr));
  std::vector<int16_t> frames(static_cast<std::size_t>(info.frames) * info.channels);
  const sf_count_t got = sf_readf_short(file, frames.data(), info.frames);
  sf_close(file);
  Utterance u;
  u.sample_rate_hz = info.samplerate;
  u.pcm.resize(static_cast<std::size_t>(got));
  for (sf_count_t i = 0; i < got; ++i) {
    int sum = 0;
    for (int c = 0; c < info.channels; ++c) sum += frames[static_cast<std::size_t>(i * info.channels + c)];
    u.pcm[static_cast<std::size_t>(i)] = static_cast<int16_t>(sum / info.channels);
  }
  return u;
}

ToolStatus MuxAudio(const std::string& video_mp4, const std::string& wav, const std::string& out_mp4,
                    const std::string& log_path) {
  if (video_mp4 == out_mp4) {
    ToolStatus s;
    s.message = "mux: the output must not be the input video (" + out_mp4 + ")";
    return s;
  }
  if (!ToolInPath("ffmpeg")) {
    ToolStatus s;
    s.message = "mux: ffmpeg not found in PATH; the video stays silent (apt-get install ffmpeg)";
    return s;
  }
  ToolStatus s = RunTool({"ffmpeg", "-nostdin", "-y", "-i", video_mp4, "-i", wav, "-c:v", "copy", "-c:a", "aac",
                          "-shortest", out_mp4},
                         log_path);
  if (!s.ok && !log_path.empty()) s.message += " (see " + log_path + ")";
  return s;
}

ToolStatus PlayOnSoundCard(const std::string& wav, bool wait) {
  if (!ToolInPath("aplay")) {
    ToolStatus s;
    s.message = "aplay not found in PATH (apt-get install alsa-utils); no sound";
    return s;
  }
  return RunTool({"aplay", "-q", wav}, "", wait);
}

}  // namespace mexi
