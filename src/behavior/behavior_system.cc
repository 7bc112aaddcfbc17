#include "behavior/behavior_system.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "common/input_error.h"

namespace mexi {

namespace {

// every entry's own keys are checked by its behaviour, when it is built
void ReadEntries(const yaml::Slot& s, BehaviorSystemConfig* config) {
  const std::vector<yaml::Key<BehaviorSpec>> keys = BehaviorSpecKeys();
  for (const auto& entry : yaml::List(s.file, s.value, s.what, 1)) {
    if (!entry.IsMap()) yaml::Fail(s.file, entry, "behaviors: an entry must be a mapping (key: value)");
    BehaviorSpec spec;
    spec.file = s.file;
    spec.node = static_cast<const YAML::Node&>(entry);
    yaml::ReadKeys({s.file, entry, "a behaviour"}, keys, &spec);
    for (const auto& other : config->behaviors) {
      if (other.name == spec.name) {
        throw InputError(s.file, spec.name_line, fmt::format("behaviour '{}' is listed twice", spec.name));
      }
    }
    config->behaviors.push_back(std::move(spec));
  }
}

}  // namespace

BehaviorSystemConfig ParseBehaviorSystemConfig(const YAML::Node& root, const std::string& file) {
  const yaml::Key<BehaviorSystemConfig> keys[] = {
      yaml::Required<BehaviorSystemConfig>("behaviors", ReadEntries),
      yaml::Optional("switch_margin", &BehaviorSystemConfig::switch_margin, 0.0, 1.0)};
  BehaviorSystemConfig config;
  yaml::Read({file, root, "behavior config"}, keys, &config);
  return config;
}

BehaviorSystemConfig LoadBehaviorSystemConfig(const std::string& path) {
  return ParseBehaviorSystemConfig(yaml::LoadFile(path), path);
}

BehaviorSystem::BehaviorSystem(const BehaviorSystemConfig& config, const BehaviorFactory& factory)
    : outputs_(config.behaviors.size()),
      value_warnings_(config.behaviors.size()),
      gain_warnings_(config.behaviors.size()),
      accumulator_(config.behaviors.size(), config.switch_margin) {
  for (const BehaviorSpec& spec : config.behaviors) {
    if (!factory.Has(spec.type)) {
      yaml::Fail(spec.file, spec.node, fmt::format("unknown behaviour type '{}'", spec.type));
    }
    behaviors_.push_back(factory.Create(spec));
    gains_.push_back(spec.gain);
  }
  accepted_gains_ = gains_;
}

std::optional<std::size_t> BehaviorSystem::Find(std::string_view name) const {
  for (std::size_t b = 0; b < behaviors_.size(); ++b) {
    if (behaviors_[b]->name() == name) return b;
  }
  return std::nullopt;
}

std::vector<std::string> BehaviorSystem::Names() const {
  std::vector<std::string> names;
  for (const auto& b : behaviors_) names.push_back(b->name());
  return names;
}

bool BehaviorSystem::WarnCounter::Add(std::uint64_t n) {
  count += n;
  if (n == 0 || count < next_log) return false;
  while (next_log <= count) next_log *= 10;
  return true;
}

namespace {
const char* FieldName(MotorAccumulator::Field f) {
  switch (f) {
    case MotorAccumulator::Field::kVote: return "vote";
    case MotorAccumulator::Field::kGain: return "gain";
    case MotorAccumulator::Field::kNominal: return "nominal value";
    case MotorAccumulator::Field::kVelocity: return "velocity";
    case MotorAccumulator::Field::kLedVote: return "LED vote";
  }
  return "value";
}
std::string_view WhereName(std::size_t servo) {
  return servo < kServoCount ? kServoNames[servo] : std::string_view("the eyebrows");
}
}  // namespace

void BehaviorSystem::set_gain(std::size_t b, double gain) {
  gains_[b] = gain;
  AcceptGains(last_t_s_);
}

void BehaviorSystem::AcceptGains(double t_s) {
  for (std::size_t b = 0; b < gains_.size(); ++b) {
    double& g = gains_[b];
    if (std::isfinite(g)) {
      g = std::clamp(g, 0.0, 1.0);
      accepted_gains_[b] = g;
      continue;
    }
    const double bad = g;
    g = accepted_gains_[b];
    ++rejected_gains_;
    if (gain_warnings_[b].Add(1)) {
      const auto& w = gain_warnings_[b];
      if (w.count == 1) {
        spdlog::warn(
            "behaviour {}: gain {} refused at t = {:.2f} s, it holds {} (further ones are counted, "
            "logged at 10, 100, ...)",
            name(b), bad, t_s, g);
      } else {
        spdlog::warn("behaviour {}: {} NaN or infinite gains refused so far (latest at t = {:.2f} s)", name(b), w.count,
                     t_s);
      }
    }
  }
}

void BehaviorSystem::Tick(const BehaviorInput& in) {
  last_t_s_ = in.t_s;
  AcceptGains(in.t_s);
  for (std::size_t b = 0; b < behaviors_.size(); ++b) behaviors_[b]->Tick(in, &outputs_[b]);
  accumulator_.Accumulate(outputs_, gains_);
  for (std::size_t b = 0; b < behaviors_.size(); ++b) {
    if (!value_warnings_[b].Add(accumulator_.rejected_last(b))) continue;
    const auto& r = accumulator_.first_rejection_last(b);
    const auto& w = value_warnings_[b];
    if (w.count == accumulator_.rejected_last(b)) {
      spdlog::warn(
          "behaviour {}: {} {} for {} at t = {:.2f} s dropped (that servo follows the other behaviours or "
          "holds; further ones are counted, logged at 10, 100, ...)",
          name(b), FieldName(r.field), r.value, WhereName(r.servo), in.t_s);
    } else {
      spdlog::warn("behaviour {}: {} NaN or infinite values dropped so far (latest: {} {} for {} at t = {:.2f} s)",
                   name(b), w.count, FieldName(r.field), r.value, WhereName(r.servo), in.t_s);
    }
  }
}

}  // namespace mexi
