#pragma once
// Keeps simulated time in step with the wall clock for real-time runs (hardware backends, the
// live viewer): simulated time t may not run ahead of the wall clock times `speed`. A pause or
// a change of speed restarts the clock at the current simulated time, so the loop never races
// to catch up afterwards. Headless runs have no pacer and go as fast as they can.

#include <chrono>

#include "loop/tick_observer.h"

namespace mexi {

class WallClockPacer final : public TickGate {
 public:
  using Clock = std::chrono::steady_clock;

  /// The clock starts now at simulated time 0.
  explicit WallClockPacer(double speed = 1.0);

  /// Wall seconds until simulated time t_s is due; negative when the loop is late.
  double SecondsUntil(double t_s) const;
  /// Sleeps until t_s is due; returns at once when it is late.
  void WaitUntil(double t_s) const;
  /// From simulated time t_s on, runs at `speed` simulated seconds per wall second.
  void SetSpeed(double speed, double t_s);
  /// Restarts the clock: t_s is due now (after a pause or a single step).
  void Restart(double t_s);
  /// The gate of a real-time run: each tick waits until it is due.
  bool AwaitTick(const TickRecord& /*last*/, double t_s) override {
    WaitUntil(t_s);
    return true;
  }

  double speed() const { return speed_; }

 private:
  double speed_;
  double anchor_t_s_ = 0.0;
  Clock::time_point anchor_wall_;
};

}  // namespace mexi
