#pragma once
// The one clock a tick's parts read: wall time, for the stage times that summary.json reports,
// never for the logic (which sees only simulated time). Each Lap() gives the seconds since the
// previous lap, or since the clock was made.

#include <chrono>

namespace mexi {

class StageClock {
 public:
  double Lap() {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return s;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace mexi
