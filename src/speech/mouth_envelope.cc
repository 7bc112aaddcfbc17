#include "speech/mouth_envelope.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mexi {

namespace {

double Rms(std::span<const int16_t> samples) {
  if (samples.empty()) return 0.0;
  double sum = 0.0;
  for (const int16_t s : samples) sum += static_cast<double>(s) * s;
  return std::sqrt(sum / static_cast<double>(samples.size())) / 32768.0;
}

std::size_t SamplesPerTick(int sample_rate_hz, double period_s) {
  if (sample_rate_hz <= 0 || !(period_s > 0.0)) {
    throw std::invalid_argument("sample rate and tick period must be positive");
  }
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(sample_rate_hz * period_s)));
}

}  // namespace

std::vector<double> TickRms(std::span<const int16_t> pcm, int sample_rate_hz, double period_s) {
  const std::size_t n = SamplesPerTick(sample_rate_hz, period_s);
  std::vector<double> rms;
  rms.reserve(pcm.size() / n + 1);
  for (std::size_t i = 0; i < pcm.size(); i += n) rms.push_back(Rms(pcm.subspan(i, std::min(n, pcm.size() - i))));
  return rms;
}

MouthEnvelope::MouthEnvelope(const EnvelopeParams& params)
    : params_(params),
      attack_alpha_(params.attack_s > 0.0 ? 1.0 - std::exp(-params.period_s / params.attack_s) : 1.0),
      release_alpha_(params.release_s > 0.0 ? 1.0 - std::exp(-params.period_s / params.release_s) : 1.0) {
  if (!(params.period_s > 0.0) || !(params.full_open_rms > params.gate_rms) || params.gate_rms < 0.0 ||
      params.attack_s < 0.0 || params.release_s < 0.0) {
    throw std::invalid_argument("envelope: need period_s > 0, full_open_rms > gate_rms >= 0, attack/release >= 0");
  }
}

double MouthEnvelope::Smooth(double level) {
  const double alpha = level > opening_ ? attack_alpha_ : release_alpha_;
  opening_ += (level - opening_) * alpha;
  // let a released mouth close fully instead of creeping towards 0
  if (opening_ < 1e-3) opening_ = 0.0;
  return opening_;
}

double MouthEnvelope::Update(std::span<const int16_t> tick_samples) {
  const double rms = Rms(tick_samples);
  const double level =
      rms <= params_.gate_rms
          ? 0.0
          : std::clamp((rms - params_.gate_rms) / (params_.full_open_rms - params_.gate_rms), 0.0, 1.0);
  return Smooth(level);
}

std::vector<double> MouthEnvelope::Openings(std::span<const int16_t> pcm, int sample_rate_hz) const {
  const std::size_t n = SamplesPerTick(sample_rate_hz, params_.period_s);
  MouthEnvelope follower(params_);
  std::vector<double> out;
  out.reserve(pcm.size() / n + 1);
  for (std::size_t i = 0; i < pcm.size(); i += n)
    out.push_back(follower.Update(pcm.subspan(i, std::min(n, pcm.size() - i))));
  return out;
}

MouthAngles MouthPose(double opening, const MouthShape& shape) {
  const double o = std::clamp(std::isfinite(opening) ? opening : 0.0, 0.0, 1.0);
  const double up = o * std::max(0.0, shape.upper_rad), down = o * std::max(0.0, shape.lower_rad);
  return {up, up, -down, -down};
}

MouthAngles ApplyMouthOffsets(const MouthAngles& base_rad, const MouthAngles& offsets_rad) {
  MouthAngles out;
  for (std::size_t i = 0; i < 4; ++i)
    out[i] = std::clamp(base_rad[i] + offsets_rad[i], -kMouthLimitRad, kMouthLimitRad);
  // per side (0: left, 1: right): the lower corner may not press into the upper one
  for (std::size_t side = 0; side < 2; ++side) {
    out[2 + side] = std::min(out[2 + side], out[side] + kMouthMaxLowerOverUpper);
  }
  return out;
}

}  // namespace mexi
