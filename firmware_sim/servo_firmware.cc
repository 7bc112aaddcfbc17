#include "firmware_sim/servo_firmware.h"

namespace mexi::fw {

namespace {

constexpr std::int64_t kUnlimited = std::int64_t{1} << 40;
constexpr std::uint16_t kMaxAcceleration = 255;

std::int64_t Abs(std::int64_t v) { return v < 0 ? -v : v; }
std::int64_t Sign(std::int64_t v) { return (v > 0) - (v < 0); }
std::int64_t Min(std::int64_t a, std::int64_t b) { return a < b ? a : b; }
std::int64_t Max(std::int64_t a, std::int64_t b) { return a > b ? a : b; }

}  // namespace

ServoFirmware::ServoFirmware(const FirmwareConfig& config)
    : config_(config),
      config_status_(ValidateConfig(config)),
      parser_(config_status_ == ConfigStatus::kOk ? config.channel_count : 0, config.device_number) {
  Reset(0);
}

void ServoFirmware::Reset(std::uint64_t now_us) {
  for (std::size_t ch = 0; ch < kMaxChannels; ++ch) {
    Channel& c = channels_[ch];
    c = Channel{};
    if (ok() && ch < config_.channel_count) {
      c.on = config_.start_at_home;
      c.target_qus = c.on ? config_.channels[ch].home_qus : 0;
      c.pos_fx = config_.channels[ch].home_qus * kFxPerQus;
    }
  }
  led_levels_.fill(0);
  parser_.Reset();
  now_us_ = now_us;
  next_tick_us_ = (now_us / kTickPeriodUs + 1) * kTickPeriodUs;
  last_valid_us_ = now_us;
  watchdog_tripped_ = false;
  errors_ = 0;
  command_count_ = 0;
  tx_head_ = 0;
  tx_count_ = 0;
  frame_ = PwmFrame{};
  frame_.start_us = now_us;
  for (std::size_t ch = 0; ch < kMaxChannels; ++ch) frame_.pulse_qus[ch] = position_qus(ch);
}

std::uint16_t ServoFirmware::position_qus(std::size_t ch) const {
  const Channel& c = channels_[ch];
  if (!c.on) return 0;
  return static_cast<std::uint16_t>((c.pos_fx + kFxPerQus / 2) / kFxPerQus);
}

bool ServoFirmware::moving() const {
  for (std::size_t ch = 0; ch < config_.channel_count && ok(); ++ch) {
    const Channel& c = channels_[ch];
    if (!c.on) continue;
    // a channel held by a coupled limit has stopped short of its target
    if (c.vel_fx != 0) return true;
    if (c.pos_fx != c.target_qus * kFxPerQus && !c.held) return true;
  }
  return false;
}

void ServoFirmware::ReceiveByte(std::uint8_t byte, std::uint64_t now_us) {
  if (!ok()) return;
  AdvanceTo(now_us);
  const ParseResult r = parser_.Feed(byte);
  errors_ |= r.error_bits;
  if (r.command_ready) Execute(parser_.command());
}

void ServoFirmware::AdvanceTo(std::uint64_t now_us) {
  if (!ok()) return;
  while (next_tick_us_ <= now_us) {
    Tick(next_tick_us_);
    next_tick_us_ += kTickPeriodUs;
  }
  if (now_us > now_us_) now_us_ = now_us;
}

void ServoFirmware::Tick(std::uint64_t now_us) {
  now_us_ = now_us;

  // watchdog: a silent line sends every servo home, slowly
  if (config_.watchdog_timeout_us != 0 && !watchdog_tripped_ &&
      now_us - last_valid_us_ >= config_.watchdog_timeout_us) {
    watchdog_tripped_ = true;
    errors_ |= kErrSerialTimeout;
    GoHome(/*safe=*/true);
  }

  // channels in order: each commit keeps every coupled limit that held before it
  for (std::size_t ch = 0; ch < config_.channel_count; ++ch) {
    Channel& c = channels_[ch];
    if (!c.on) continue;
    std::int32_t vel_fx = 0;
    const std::int32_t free_fx = StepChannel(ch, &vel_fx);
    const std::int32_t held_fx = HoldCoupled(ch, free_fx, /*from_off=*/false);
    c.held = held_fx != free_fx;
    c.vel_fx = c.held ? 0 : vel_fx;
    c.pos_fx = held_fx;
  }

  if (now_us % kPwmPeriodUs == 0) {
    ++frame_.index;
    frame_.start_us = now_us;
    for (std::size_t ch = 0; ch < kMaxChannels; ++ch) frame_.pulse_qus[ch] = position_qus(ch);
  }
}

std::int32_t ServoFirmware::StepChannel(std::size_t ch, std::int32_t* next_vel_fx) const {
  const Channel& c = channels_[ch];
  const std::int64_t pos = c.pos_fx;
  const std::int64_t d = std::int64_t{c.target_qus} * kFxPerQus - pos;
  const std::int64_t v = c.vel_fx;

  std::int64_t speed = c.speed;
  if (c.safe_home && config_.home_speed != 0 && (speed == 0 || speed > config_.home_speed)) {
    speed = config_.home_speed;
  }
  // speed s qus per 10 ms = 80 s fx per 1 ms tick
  const std::int64_t vmax = speed == 0 ? kUnlimited : speed * kFxPerQus / 10;
  const std::int64_t a = c.accel;  // a speed units per 80 ms = a fx per tick^2

  if (a == 0) {
    const std::int64_t step = Min(Abs(d), vmax);
    *next_vel_fx = static_cast<std::int32_t>(step == Abs(d) ? 0 : Sign(d) * step);
    return static_cast<std::int32_t>(pos + Sign(d) * step);
  }
  if (d == 0 && v == 0) {
    *next_vel_fx = 0;
    return c.pos_fx;
  }

  // moving away from (or past) the target: brake first
  if (v != 0 && Sign(v) != Sign(d)) {
    const std::int64_t sp = Max(Abs(v) - a, 0);
    const std::int64_t lo = std::int64_t{config_.channels[ch].min_qus} * kFxPerQus;
    const std::int64_t hi = std::int64_t{config_.channels[ch].max_qus} * kFxPerQus;
    std::int64_t next = pos + Sign(v) * sp;
    if (next < lo || next > hi) {
      next = Max(lo, Min(hi, next));
      *next_vel_fx = 0;
    } else {
      *next_vel_fx = static_cast<std::int32_t>(Sign(v) * sp);
    }
    return static_cast<std::int32_t>(next);
  }

  // trapezoid: speed up while the rest can still be braked at a, cruise, then slow down
  const std::int64_t dist = Abs(d);
  const auto brake = [a](std::int64_t s) { return s * s / (2 * a); };
  std::int64_t sp = Abs(v);
  const std::int64_t up = Min(sp + a, vmax);
  if (sp > vmax) {
    sp = Max(sp - a, vmax);
  } else if (dist - up >= brake(up)) {
    sp = up;
  } else if (dist - sp < brake(sp)) {
    sp -= a;
  }
  if (sp <= 0) sp = Min(a, dist);  // creep over the last few fx
  const std::int64_t step = Min(sp, dist);
  *next_vel_fx = static_cast<std::int32_t>(step == dist ? 0 : Sign(d) * sp);
  return static_cast<std::int32_t>(pos + Sign(d) * step);
}

std::int32_t ServoFirmware::HoldCoupled(std::size_t ch, std::int32_t candidate_fx, bool from_off) const {
  std::int64_t cand = candidate_fx;
  const std::int64_t old = channels_[ch].pos_fx;
  for (std::size_t i = 0; i < config_.coupled_limit_count; ++i) {
    const CoupledLimit& l = config_.coupled_limits[i];
    std::size_t other = 0;
    std::int64_t s_self = 0;
    std::int64_t s_other = 0;
    if (l.ch_a == ch) {
      other = l.ch_b;
      s_self = l.sign_a;
      s_other = l.sign_b;
    } else if (l.ch_b == ch) {
      other = l.ch_a;
      s_self = l.sign_b;
      s_other = l.sign_a;
    } else {
      continue;
    }
    if (!channels_[other].on) continue;
    const std::int64_t home_self = std::int64_t{config_.channels[ch].home_qus} * kFxPerQus;
    const std::int64_t home_other = std::int64_t{config_.channels[other].home_qus} * kFxPerQus;
    const std::int64_t rest = s_other * (channels_[other].pos_fx - home_other);
    const std::int64_t max_fx = std::int64_t{l.max_sum_qus} * kFxPerQus;
    const auto lhs = [&](std::int64_t p) { return s_self * (p - home_self) + rest; };
    if (lhs(cand) <= max_fx) continue;
    if (!from_off && lhs(old) >= max_fx) {
      // already at (or beyond) the limit: only moves that ease it are allowed
      if (lhs(cand) > lhs(old)) cand = old;
    } else {
      // stop exactly on the limit
      cand = home_self + s_self * (max_fx - rest);
    }
  }
  return static_cast<std::int32_t>(cand);
}

void ServoFirmware::SetTarget(std::size_t ch, std::uint16_t target_qus) {
  Channel& c = channels_[ch];
  c.safe_home = false;
  if (target_qus == 0) {
    // Maestro semantics: target 0 stops the pulses; the servo goes limp
    c.on = false;
    c.target_qus = 0;
    c.vel_fx = 0;
    c.held = false;
    return;
  }
  const ChannelConfig& cc = config_.channels[ch];
  if (target_qus < cc.min_qus) target_qus = cc.min_qus;
  if (target_qus > cc.max_qus) target_qus = cc.max_qus;
  c.target_qus = target_qus;
  if (!c.on) {
    // the position of an unpowered servo is unknown: the first target applies at once
    c.on = true;
    c.vel_fx = 0;
    c.pos_fx = HoldCoupled(ch, target_qus * kFxPerQus, /*from_off=*/true);
  }
  c.held = false;
}

void ServoFirmware::GoHome(bool safe) {
  for (std::size_t ch = 0; ch < config_.channel_count; ++ch) {
    Channel& c = channels_[ch];
    if (!c.on) continue;  // an unpowered servo stays unpowered
    c.target_qus = config_.channels[ch].home_qus;
    c.safe_home = safe;
    c.held = false;
  }
}

void ServoFirmware::Reply(std::uint8_t byte) {
  if (tx_count_ == kTxCapacity) return;  // host not reading: drop, as a full UART would
  tx_[(tx_head_ + tx_count_) % kTxCapacity] = byte;
  ++tx_count_;
}

std::size_t ServoFirmware::ReadTx(std::uint8_t* out, std::size_t max) {
  std::size_t n = 0;
  while (n < max && tx_count_ > 0) {
    out[n++] = tx_[tx_head_];
    tx_head_ = (tx_head_ + 1) % kTxCapacity;
    --tx_count_;
  }
  return n;
}

void ServoFirmware::Execute(const Command& cmd) {
  ++command_count_;
  last_valid_us_ = now_us_;
  watchdog_tripped_ = false;
  switch (cmd.type) {
    case CommandType::kSetTarget:
    case CommandType::kSetMultipleTargets:
      for (std::size_t i = 0; i < cmd.count; ++i) SetTarget(cmd.first + i, cmd.values[i]);
      break;
    case CommandType::kSetSpeed:
      channels_[cmd.first].speed = cmd.values[0];
      channels_[cmd.first].safe_home = false;
      break;
    case CommandType::kSetAcceleration:
      channels_[cmd.first].accel = cmd.values[0] > kMaxAcceleration ? kMaxAcceleration : cmd.values[0];
      break;
    case CommandType::kGetPosition: {
      const std::uint16_t p = position_qus(cmd.first);
      Reply(static_cast<std::uint8_t>(p & 0xFF));
      Reply(static_cast<std::uint8_t>(p >> 8));
      break;
    }
    case CommandType::kGetMovingState: Reply(moving() ? 1 : 0); break;
    case CommandType::kGetErrors:
      Reply(static_cast<std::uint8_t>(errors_ & 0xFF));
      Reply(static_cast<std::uint8_t>(errors_ >> 8));
      errors_ = 0;
      break;
    case CommandType::kGoHome: GoHome(/*safe=*/false); break;
    case CommandType::kSetLedLevels:
      for (std::size_t i = 0; i < cmd.count; ++i) {
        led_levels_[cmd.first + i] = static_cast<std::uint8_t>(cmd.values[i]);
      }
      break;
    case CommandType::kNone: break;
  }
}

}  // namespace mexi::fw
