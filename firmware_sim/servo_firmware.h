#pragma once
// The Action Control firmware (SPEC §7): parses the wire protocol, ramps every channel
// towards its target at its speed and acceleration limits, enforces per-channel and
// coupled limits, latches 50 Hz PWM frames and runs a serial watchdog.
//
// Written as it would run on a small controller: fixed arrays, no heap, no exceptions,
// no clock. Time is passed in (microseconds since an arbitrary origin, monotonic).

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware_sim/command_parser.h"
#include "firmware_sim/firmware_config.h"
#include "firmware_sim/protocol.h"

namespace mexi::fw {

/// The pulse widths one 50 Hz PWM frame sends; 0 = channel off (no pulse).
struct PwmFrame {
  std::uint32_t index{0};     // frames since Reset; a new index means a new frame
  std::uint64_t start_us{0};  // when the frame's pulses start
  std::array<std::uint16_t, kMaxChannels> pulse_qus{};
};

class ServoFirmware {
 public:
  /// Internal update rate of the ramps: 1 kHz.
  static constexpr std::uint32_t kTickPeriodUs = 1000;
  /// Fixed-point position: 1 qus = kFxPerQus units, so speed and acceleration steps
  /// per tick are integers (speed s -> 80 s per tick, acceleration a -> a per tick^2).
  static constexpr std::int32_t kFxPerQus = 800;
  static constexpr std::size_t kTxCapacity = 64;

  explicit ServoFirmware(const FirmwareConfig& config);

  /// Power-on state at now_us: channels at home (or off), no limits, no errors.
  void Reset(std::uint64_t now_us);

  /// A byte arrived from the UART at now_us (runs the ramps up to now_us first).
  void ReceiveByte(std::uint8_t byte, std::uint64_t now_us);

  /// Runs the ramps, frames and watchdog up to now_us.
  void AdvanceTo(std::uint64_t now_us);

  /// One internal update at tick time now_us (public for the benchmark).
  void Tick(std::uint64_t now_us);

  /// The UART in front of the firmware dropped bytes (host faster than the baud rate).
  void ReportRxOverflow() { errors_ |= kErrSerialRxBufferFull; }

  /// Moves up to max bytes of pending replies into out; returns how many.
  std::size_t ReadTx(std::uint8_t* out, std::size_t max);
  std::size_t tx_pending() const { return tx_count_; }

  bool ok() const { return config_status_ == ConfigStatus::kOk; }
  ConfigStatus config_status() const { return config_status_; }
  const FirmwareConfig& config() const { return config_; }

  const PwmFrame& pwm_frame() const { return frame_; }
  std::uint64_t now_us() const { return now_us_; }

  // channel state; 0 = off for position and target
  std::uint16_t position_qus(std::size_t ch) const;
  std::uint16_t target_qus(std::size_t ch) const { return channels_[ch].target_qus; }
  std::uint16_t speed(std::size_t ch) const { return channels_[ch].speed; }
  std::uint16_t acceleration(std::size_t ch) const { return channels_[ch].accel; }
  bool moving() const;
  /// Error bits without clearing them (Get Errors clears).
  std::uint16_t errors() const { return errors_; }
  std::uint8_t led_level(std::size_t block) const { return led_levels_[block]; }
  bool watchdog_tripped() const { return watchdog_tripped_; }
  /// Complete valid commands so far.
  std::uint32_t command_count() const { return command_count_; }

 private:
  struct Channel {
    bool on{false};
    bool safe_home{false};  // going home after the watchdog: speed capped
    bool held{false};       // stopped short of its target by a coupled limit
    std::uint16_t target_qus{0};
    std::uint16_t speed{0};  // qus per 10 ms, 0 = unlimited
    std::uint16_t accel{0};  // speed units per 80 ms, 0 = unlimited
    std::int32_t pos_fx{0};
    std::int32_t vel_fx{0};  // signed, fx per tick
  };

  void Execute(const Command& cmd);
  void SetTarget(std::size_t ch, std::uint16_t target_qus);
  void GoHome(bool safe);
  void Reply(std::uint8_t byte);
  // the ramp's next position and velocity for one channel, ignoring coupled limits
  std::int32_t StepChannel(std::size_t ch, std::int32_t* next_vel_fx) const;
  // candidate_fx moved back so that no coupled limit is violated (or made worse)
  std::int32_t HoldCoupled(std::size_t ch, std::int32_t candidate_fx, bool from_off) const;

  FirmwareConfig config_;
  ConfigStatus config_status_;
  CommandParser parser_;
  std::array<Channel, kMaxChannels> channels_{};
  std::array<std::uint8_t, kLedBlocks> led_levels_{};
  PwmFrame frame_{};
  std::uint64_t now_us_{0};
  std::uint64_t next_tick_us_{0};
  std::uint64_t last_valid_us_{0};
  bool watchdog_tripped_{false};
  std::uint16_t errors_{0};
  std::uint32_t command_count_{0};
  std::array<std::uint8_t, kTxCapacity> tx_{};
  std::size_t tx_head_{0};
  std::size_t tx_count_{0};
};

}  // namespace mexi::fw
