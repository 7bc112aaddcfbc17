// The real-time pacer: simulated time is due at wall time / speed; pauses and speed changes
// restart the clock instead of racing to catch up.

#include "loop/wall_clock_pacer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <thread>

namespace mexi {
namespace {

// generous: the machine is shared, and these are bounds on sleeping, not on speed
constexpr double kSlack_s = 0.05;

TEST(WallClockPacerTest, TimeIsDueAtWallTimeOverSpeed) {
  const WallClockPacer at_one(1.0);
  EXPECT_NEAR(at_one.SecondsUntil(1.0), 1.0, kSlack_s);
  const WallClockPacer at_two(2.0);
  EXPECT_NEAR(at_two.SecondsUntil(1.0), 0.5, kSlack_s);
  EXPECT_LT(at_two.SecondsUntil(0.0), 0.0 + 1e-9);
}

TEST(WallClockPacerTest, WaitUntilSleepsUntilDueAndNotWhenLate) {
  const WallClockPacer pacer(4.0);
  const auto t0 = WallClockPacer::Clock::now();
  pacer.WaitUntil(0.4);  // due 0.1 s after start
  const double waited_s = std::chrono::duration<double>(WallClockPacer::Clock::now() - t0).count();
  EXPECT_GE(waited_s, 0.1 - 1e-3);
  EXPECT_LE(pacer.SecondsUntil(0.4), 0.0);
  const auto t1 = WallClockPacer::Clock::now();
  pacer.WaitUntil(0.2);  // late: no sleep
  EXPECT_LT(std::chrono::duration<double>(WallClockPacer::Clock::now() - t1).count(), kSlack_s);
}

TEST(WallClockPacerTest, RestartMakesTheGivenTimeDueNow) {
  WallClockPacer pacer(1.0);
  // as after a 10 s pause at t = 3: t = 3 is due now, t = 4 a second later
  pacer.Restart(3.0);
  EXPECT_NEAR(pacer.SecondsUntil(3.0), 0.0, kSlack_s);
  EXPECT_NEAR(pacer.SecondsUntil(4.0), 1.0, kSlack_s);
}

TEST(WallClockPacerTest, SpeedChangeAppliesFromTheGivenTime) {
  WallClockPacer pacer(1.0);
  pacer.SetSpeed(4.0, 2.0);
  EXPECT_DOUBLE_EQ(pacer.speed(), 4.0);
  EXPECT_NEAR(pacer.SecondsUntil(2.0), 0.0, kSlack_s);
  EXPECT_NEAR(pacer.SecondsUntil(3.0), 0.25, kSlack_s);
  pacer.SetSpeed(0.5, 2.0);
  EXPECT_NEAR(pacer.SecondsUntil(3.0), 2.0, kSlack_s);
  EXPECT_THROW(pacer.SetSpeed(0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(WallClockPacer(-1.0), std::invalid_argument);
}

}  // namespace
}  // namespace mexi
