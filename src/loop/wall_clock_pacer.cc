#include "loop/wall_clock_pacer.h"

#include <stdexcept>
#include <thread>

namespace mexi {

WallClockPacer::WallClockPacer(double speed) : speed_(speed), anchor_wall_(Clock::now()) {
  if (!(speed > 0)) throw std::invalid_argument("WallClockPacer: speed must be > 0");
}

double WallClockPacer::SecondsUntil(double t_s) const {
  const double due_s = (t_s - anchor_t_s_) / speed_;
  return due_s - std::chrono::duration<double>(Clock::now() - anchor_wall_).count();
}

void WallClockPacer::WaitUntil(double t_s) const {
  const double due_s = (t_s - anchor_t_s_) / speed_;
  std::this_thread::sleep_until(anchor_wall_ +
                                std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(due_s)));
}

void WallClockPacer::SetSpeed(double speed, double t_s) {
  if (!(speed > 0)) throw std::invalid_argument("WallClockPacer: speed must be > 0");
  if (speed == speed_) return;
  // t_s is due now: time lost before the change is not made up at the new speed
  Restart(t_s);
  speed_ = speed;
}

void WallClockPacer::Restart(double t_s) {
  anchor_t_s_ = t_s;
  anchor_wall_ = Clock::now();
}

}  // namespace mexi
