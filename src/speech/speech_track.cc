#include "speech/speech_track.h"

#include <sndfile.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <limits>
#include <stdexcept>

#include "common/whole_file.h"

namespace mexi {

SpeechTrack::SpeechTrack(int sample_rate_hz, double duration_s) : sample_rate_hz_(sample_rate_hz) {
  if (sample_rate_hz <= 0 || !(duration_s >= 0.0) || duration_s > 24 * 3600.0) {
    throw std::invalid_argument("speech track: need a positive sample rate and a duration in [0, 1 day]");
  }
  sample_count_ = static_cast<std::size_t>(std::llround(duration_s * sample_rate_hz));
}

std::size_t SpeechTrack::SampleAt(double t_s) const {
  if (!(t_s > 0.0)) return 0;
  return std::min(sample_count_, static_cast<std::size_t>(std::llround(t_s * sample_rate_hz_)));
}

std::pair<std::size_t, std::size_t> SpeechTrack::Range(double start_s, double duration_s) const {
  const std::size_t a = SampleAt(start_s);
  return {a, std::max(a, SampleAt(start_s + duration_s))};
}

double SpeechTrack::Add(double start_s, const Utterance& utterance) {
  if (utterance.sample_rate_hz != sample_rate_hz_) {
    throw std::invalid_argument("speech track: utterance at " + std::to_string(utterance.sample_rate_hz) +
                                " Hz, track at " + std::to_string(sample_rate_hz_) + " Hz");
  }
  const std::size_t first = SampleAt(start_s);
  const std::size_t n = std::min(utterance.pcm.size(), sample_count_ - first);
  if (n > 0) Mix(first, std::span<const int16_t>(utterance.pcm).first(n));
  const double end_s = std::max(0.0, start_s) + utterance.duration_s();
  spans_s_.emplace_back(std::max(0.0, start_s), end_s);
  busy_until_s_ = std::max(busy_until_s_, end_s);
  return end_s;
}

void SpeechTrack::Mix(std::size_t first, std::span<const int16_t> samples) {
  const std::size_t last = first + samples.size();
  // the pieces that overlap [first, last) or touch it: [lo, hi) (ends are sorted like starts)
  const auto lo = std::partition_point(pieces_.begin(), pieces_.end(), [&](const Piece& p) { return p.end() < first; });
  const auto hi = std::partition_point(lo, pieces_.end(), [&](const Piece& p) { return p.start <= last; });
  if (lo == hi) {  // into silence: 0 + s needs no clamp
    pieces_.insert(lo, Piece{first, std::vector<int16_t>(samples.begin(), samples.end())});
    return;
  }
  // grow the first piece met over [min start, max end), move the others' samples into it
  Piece& into = *lo;
  const std::size_t start = std::min(first, into.start), end = std::max(last, std::prev(hi)->end());
  if (into.start > start) {
    into.pcm.insert(into.pcm.begin(), into.start - start, int16_t{0});
    into.start = start;
  }
  into.pcm.resize(end - start, int16_t{0});
  for (auto it = std::next(lo); it != hi; ++it) {
    std::copy(it->pcm.begin(), it->pcm.end(), into.pcm.begin() + static_cast<std::ptrdiff_t>(it->start - start));
  }
  int16_t* out = into.pcm.data() + (first - start);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const int sum = static_cast<int>(out[i]) + samples[i];
    out[i] = static_cast<int16_t>(std::clamp(sum, -32768, 32767));
  }
  pieces_.erase(std::next(lo), hi);
}

void SpeechTrack::CopyInto(std::size_t first, std::span<int16_t> out) const {
  std::fill(out.begin(), out.end(), int16_t{0});
  const std::size_t last = first + out.size();
  auto it = std::partition_point(pieces_.begin(), pieces_.end(), [&](const Piece& p) { return p.end() <= first; });
  for (; it != pieces_.end() && it->start < last; ++it) {
    const std::size_t a = std::max(first, it->start), b = std::min(last, it->end());
    std::copy(it->pcm.begin() + static_cast<std::ptrdiff_t>(a - it->start),
              it->pcm.begin() + static_cast<std::ptrdiff_t>(b - it->start),
              out.begin() + static_cast<std::ptrdiff_t>(a - first));
  }
}

std::span<const int16_t> SpeechTrack::Window(double start_s, double period_s) const {
  const auto [a, b] = Range(start_s, period_s);
  if (a == b) return {};
  // inside one piece: straight into it
  const auto it = std::partition_point(pieces_.begin(), pieces_.end(), [&](const Piece& p) { return p.end() <= a; });
  if (it != pieces_.end() && it->start <= a && b <= it->end()) {
    return std::span<const int16_t>(it->pcm).subspan(a - it->start, b - a);
  }
  // silence or a piece's edge: mixed into the scratch buffer, grown with some slack (a tick's
  // length varies by a sample with the rounding of its times)
  const std::size_t n = b - a;
  if (scratch_.capacity() < n) scratch_.reserve(n + n / 4);
  scratch_.resize(n);
  CopyInto(a, scratch_);
  return scratch_;
}

bool SpeechTrack::IsSpeaking(double t_s) const {
  for (const auto& [a, b] : spans_s_) {
    if (t_s >= a && t_s < b) return true;
  }
  return false;
}

std::size_t SpeechTrack::stored_samples() const {
  std::size_t n = 0;
  for (const Piece& p : pieces_) n += p.pcm.size();
  return n;
}

std::vector<int16_t> SpeechTrack::Samples(double start_s, double duration_s) const {
  const auto [a, b] = Range(start_s, duration_s);
  std::vector<int16_t> out(b - a);
  CopyInto(a, out);
  return out;
}

std::vector<int16_t> SpeechTrack::Samples() const {
  std::vector<int16_t> out(sample_count_);
  CopyInto(0, out);
  return out;
}

void SpeechTrack::WriteRange(const std::string& path, std::size_t a, std::size_t b) const {
  SF_INFO info{};
  info.samplerate = sample_rate_hz_;
  info.channels = 1;
  info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  errno = 0;
  SNDFILE* file = sf_open(path.c_str(), SFM_WRITE, &info);
  if (file == nullptr) {
    throw WriteError(errno != 0 ? errno : EIO, "cannot write " + path + ": " + sf_strerror(nullptr));
  }
  // in chunks of 64 Ki samples (128 KB), silence included: the file is exactly [a, b)
  constexpr std::size_t kChunk = std::size_t{1} << 16;
  std::vector<int16_t> chunk(std::min(kChunk, b - a));
  bool short_write = false;
  int error = 0;
  for (std::size_t pos = a; pos < b && !short_write; pos += kChunk) {
    const std::span<int16_t> part = std::span<int16_t>(chunk).first(std::min(kChunk, b - pos));
    CopyInto(pos, part);
    const auto n = static_cast<sf_count_t>(part.size());
    short_write = sf_write_short(file, part.data(), n) != n;
    if (short_write) error = errno;
  }
  const int close_error = sf_close(file);
  if (close_error != 0 && error == 0) error = errno;
  if (short_write || close_error != 0) {
    // a file cut short is no WAV: none is left
    std::remove(path.c_str());
    throw WriteError(error != 0 ? error : EIO, "cannot write " + path + ": " + std::strerror(error != 0 ? error : EIO));
  }
}

void SpeechTrack::WriteWav(const std::string& path) const { WriteRange(path, 0, sample_count_); }

void SpeechTrack::WriteWav(const std::string& path, double start_s, double duration_s) const {
  const auto [a, b] = Range(start_s, duration_s);
  WriteRange(path, a, b);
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
  ToolStatus s = RunTool(
      {"ffmpeg", "-nostdin", "-y", "-i", video_mp4, "-i", wav, "-c:v", "copy", "-c:a", "aac", "-shortest", out_mp4},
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
