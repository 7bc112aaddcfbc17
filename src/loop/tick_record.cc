#include "loop/tick_record.h"

#include <fmt/format.h>

#include <limits>

namespace mexi {

namespace {
constexpr PerceptType kPerceptTypes[] = {PerceptType::kFace, PerceptType::kToy, PerceptType::kTux, PerceptType::kNoise};
constexpr const char* kTruthFields[] = {"visible", "distance",      "azimuth", "left_visible", "left_u",
                                        "left_v",  "right_visible", "right_u", "right_v"};
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

LoopTimes& LoopTimes::operator+=(const LoopTimes& o) {
  render_s += o.render_s;
  perception_s += o.perception_s;
  model_s += o.model_s;
  speech_s += o.speech_s;
  firmware_s += o.firmware_s;
  physics_s += o.physics_s;
  return *this;
}

TickSignals::TickSignals(const std::vector<std::string>& actor_names,
                         const std::vector<std::string>& model_signal_names)
    : actor_count_(actor_names.size()) {
  names_.push_back("t");
  for (PerceptType type : kPerceptTypes) {
    for (const char* what : {"strength", "distance", "azimuth", "track"}) {
      names_.push_back(fmt::format("percept.{}.{}", Name(type), what));
    }
  }
  for (const auto& actor : actor_names) {
    for (const char* what : kTruthFields) names_.push_back(fmt::format("truth.{}.{}", actor, what));
  }
  model_offset_ = names_.size();
  model_count_ = model_signal_names.size();
  names_.insert(names_.end(), model_signal_names.begin(), model_signal_names.end());
  for (std::size_t s = 0; s < kServoCount; ++s) {
    for (const char* what : {"target", "position", "pulse_us"})
      names_.push_back(fmt::format("servo.{}.{}", kServoNames[s], what));
  }
  for (std::size_t i = 0; i < kLedBlockCount; ++i) {
    names_.push_back(fmt::format("led.brow_{}_{}.level", i < kBrowBlocks ? "left" : "right", i % kBrowBlocks));
  }
  names_.push_back("bus.ok");
  names_.push_back("speech.opening");
  names_.push_back("speech.speaking");
}

void TickSignals::Fill(const TickRecord& r, std::span<double> values) const {
  std::size_t k = 0;
  values[k++] = r.t_s;
  for (PerceptType type : kPerceptTypes) {
    const Percept* p = r.percepts.Strongest(type);
    values[k++] = p ? p->strength : 0.0;
    values[k++] = p ? p->distance_m : kNaN;
    values[k++] = p ? p->azimuth_rad : kNaN;
    values[k++] = p ? static_cast<double>(p->track_id) : kNaN;
  }
  for (std::size_t i = 0; i < actor_count_; ++i) {
    const ActorTruth& a = r.truth[i];
    for (double v : {a.visible() ? 1.0 : 0.0, a.distance_m, a.azimuth_rad, a.eye[0].visible ? 1.0 : 0.0, a.eye[0].u_px,
                     a.eye[0].v_px, a.eye[1].visible ? 1.0 : 0.0, a.eye[1].u_px, a.eye[1].v_px}) {
      values[k++] = v;
    }
  }
  for (std::size_t i = 0; i < model_count_; ++i) values[k++] = i < r.model_signals.size() ? r.model_signals[i] : kNaN;
  for (std::size_t s = 0; s < kServoCount; ++s) {
    values[k++] = r.commands.target_rad[s];
    values[k++] = r.position_rad[s];
    values[k++] = r.pulse_us[s];
  }
  for (std::size_t i = 0; i < kLedBlockCount; ++i) values[k++] = r.commands.led_level[i];
  values[k++] = r.bus_status == BusStatus::kOk ? 1 : 0;
  values[k++] = r.speech ? r.speech->opening : kNaN;
  values[k++] = r.speech ? (r.speech->speaking ? 1 : 0) : kNaN;
}

}  // namespace mexi
