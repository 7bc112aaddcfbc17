#pragma once
// The "sim" backend: the Action Control firmware in-process behind an emulated UART,
// advanced in simulated time. Commands travel as Maestro bytes at the configured baud
// rate; the firmware's 50 Hz PWM frames are what the MuJoCo servos follow.
//
// How the simulator uses it (src/sim owns MuJoCo; this class knows nothing of it; the loop's
// FirmwarePlant, src/rig/servo_plants.h, is the one place that does this):
//   each physics step at time t:   bus.Advance(t);
//   when bus.frame_index() changed: for each servo s with bus.pulse_us(s) > 0,
//                                   ctrl[s] = calibration.AngleFromPulseUs(s, bus.pulse_us(s));
//                                   (pulse 0 = no pulse: the servo is limp; keep its ctrl)
//   eyebrow LEDs:                   bus.led_levels() (0..255 per block)
// Time must not go backwards; Write/Read at t also advance to t.

#include <cstdint>
#include <vector>

#include "firmware_sim/emulated_board.h"
#include "hardware/maestro_session.h"
#include "hardware/servo_bus.h"

namespace mexi {

class SimServoBus final : public ServoBus {
 public:
  SimServoBus(const ServoCalibration& calibration, const ServoBusOptions& options);
  std::string_view backend() const override { return "sim"; }

  /// Runs wire and firmware up to t_s (seconds of simulated time).
  void Advance(double t_s);

  /// The PWM frame in force now (latched every 20 ms), by channel.
  const fw::PwmFrame& pwm_frame() const { return board_.firmware().pwm_frame(); }
  /// Increments with every new 20 ms frame.
  std::uint32_t frame_index() const { return pwm_frame().index; }
  /// This frame's pulse width for a servo (SPEC order), us; 0 = no pulse.
  double pulse_us(std::size_t servo) const;
  /// Eyebrow LED levels as the firmware shows them (7-bit on the wire, 0 and 255 exact).
  LedLevels led_levels() const;

  const fw::ServoFirmware& firmware() const { return board_.firmware(); }
  const ServoCalibration& calibration() const { return calibration_; }

 protected:
  BusStatus OnConfigure() override;
  BusStatus OnActivate(double t_s) override;
  BusStatus OnWrite(double t_s, const ServoCommands& commands) override;
  BusStatus OnRead(double t_s, ServoStates* states) override;

 private:
  static std::uint64_t ToUs(double t_s);

  ServoCalibration calibration_;
  MaestroSession session_;
  fw::EmulatedBoard board_;
  MaestroEncoder encoder_;
  std::vector<std::uint8_t> rx_;
  bool queries_pending_{false};
  ServoStates reported_{};
};

}  // namespace mexi
