#include "behavior/accumulator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace mexi {
namespace {

constexpr VoteMode kCoop = VoteMode::kCooperative;
constexpr VoteMode kComp = VoteMode::kCompetitive;

void SetVote(BehaviorOutput* out, std::size_t s, double c, double v, VoteMode m, double vel = 1.0) {
  out->servo[s] = ServoVote{c, v, m, vel};
}

GTEST_TEST(MotorAccumulator, CompetitiveTopTakesAll) {
  std::vector<BehaviorOutput> out(3);
  SetVote(&out[0], 0, 0.1, 0.5, kCoop, 0.8);
  SetVote(&out[1], 0, 0.7, 0.8, kComp, 2.0);
  SetVote(&out[2], 0, -0.2, 1.0, kCoop, 0.5);
  const std::vector<double> gains = {1.0, 1.0, 0.3};
  MotorAccumulator dut(3);
  dut.Accumulate(out, gains);
  EXPECT_EQ(dut.commands().target_rad[0], 0.7);
  EXPECT_EQ(dut.commands().velocity_rad_s[0], 2.0);
  EXPECT_EQ(dut.top(0), 1);
  EXPECT_EQ(dut.servo_influence(0, 0), 0.0);
  EXPECT_EQ(dut.servo_influence(0, 1), 1.0);
  EXPECT_EQ(dut.servo_influence(0, 2), 0.0);
  // each votes on one servo only: I[b] = i[0,b]
  EXPECT_EQ(dut.influence()[1], 1.0);
  EXPECT_EQ(dut.influence()[0], 0.0);
  EXPECT_DOUBLE_EQ(dut.max_weight()[2], 0.3);
  EXPECT_DOUBLE_EQ(dut.max_vote()[2], 1.0);
}

// LookAround (cooperative, w 0.5) against FollowFace (competitive, its weight the face's
// strength): with a margin the winner stays until the other is ahead by more than it
GTEST_TEST(MotorAccumulator, TheSwitchMarginKeepsTheLastWinner) {
  const std::vector<double> gains = {1.0, 1.0};
  const auto tick = [&](MotorAccumulator* dut, double face) {
    std::vector<BehaviorOutput> out(2);
    SetVote(&out[0], 0, 0.4, 0.5, kCoop);
    SetVote(&out[1], 0, -0.2, face, kComp);
    dut->Accumulate(out, gains);
    return dut->top(0);
  };
  MotorAccumulator paper(2), damped(2, 0.1);
  // the face's weight wavers around LookAround's: the paper's rule swaps on every tick
  int paper_swaps = 0, damped_swaps = 0, paper_last = tick(&paper, 0.45), damped_last = tick(&damped, 0.45);
  for (double face : {0.55, 0.45, 0.58, 0.42, 0.55, 0.47}) {
    const int p = tick(&paper, face), d = tick(&damped, face);
    paper_swaps += p != paper_last;
    damped_swaps += d != damped_last;
    paper_last = p;
    damped_last = d;
  }
  EXPECT_EQ(paper_swaps, 6);
  EXPECT_EQ(damped_swaps, 0);
  EXPECT_EQ(damped_last, 0);
  EXPECT_EQ(damped.commands().target_rad[0], 0.4);
  // a clear lead wins, and then holds against a small lead the other way
  EXPECT_EQ(tick(&damped, 0.61), 1);
  EXPECT_EQ(damped.commands().target_rad[0], -0.2);
  EXPECT_EQ(damped.servo_influence(0, 1), 1.0);
  EXPECT_EQ(tick(&damped, 0.41), 1);
  EXPECT_EQ(tick(&damped, 0.39), 0);
  // a winner without weight keeps nothing; a reset forgets the winner
  EXPECT_EQ(tick(&damped, 0.65), 1);
  std::vector<BehaviorOutput> none(2);
  SetVote(&none[0], 0, 0.4, 0.5, kCoop);
  damped.Accumulate(none, gains);
  EXPECT_EQ(damped.top(0), 0);
  EXPECT_EQ(tick(&damped, 0.58), 0);
  damped.ResetHold(ServoCommands{});
  EXPECT_EQ(tick(&damped, 0.52), 1);
}

GTEST_TEST(MotorAccumulator, WeightedMedianOddCount) {
  // cooperative top (w 0.5); the competitive one (w 0.4) is left out of the median
  std::vector<BehaviorOutput> out(4);
  SetVote(&out[0], 3, 0.1, 0.5, kCoop, 1.0);
  SetVote(&out[1], 3, 0.9, 0.4, kComp, 5.0);
  SetVote(&out[2], 3, -0.2, 0.3, kCoop, 2.0);
  SetVote(&out[3], 3, 0.5, 0.1, kCoop, 4.0);
  const std::vector<double> gains(4, 1.0);
  MotorAccumulator dut(4);
  dut.Accumulate(out, gains);
  // sorted: -0.2 (0.3), 0.1 (0.5), 0.5 (0.1); half of 0.9 = 0.45 reached at 0.1
  EXPECT_EQ(dut.commands().target_rad[3], 0.1);
  EXPECT_DOUBLE_EQ(dut.commands().velocity_rad_s[3], (0.5 * 1.0 + 0.3 * 2.0 + 0.1 * 4.0) / 0.9);
  EXPECT_DOUBLE_EQ(dut.servo_influence(3, 0), 0.5 / 0.9);
  EXPECT_EQ(dut.servo_influence(3, 1), 0.0);
  EXPECT_DOUBLE_EQ(dut.servo_influence(3, 2), 0.3 / 0.9);
  EXPECT_DOUBLE_EQ(dut.servo_influence(3, 3), 0.1 / 0.9);
}

GTEST_TEST(MotorAccumulator, WeightedMedianEvenCount) {
  std::vector<BehaviorOutput> out(4);
  SetVote(&out[0], 5, 0.4, 0.2, kCoop);
  SetVote(&out[1], 5, 0.1, 0.3, kCoop);
  SetVote(&out[2], 5, 0.3, 0.1, kCoop);
  SetVote(&out[3], 5, -0.2, 0.4, kCoop);
  MotorAccumulator dut(4);
  dut.Accumulate(out, std::vector<double>(4, 1.0));
  // sorted: -0.2 (0.4), 0.1 (0.3), 0.3 (0.1), 0.4 (0.2); cumulative 0.4, 0.7 >= 0.5
  EXPECT_EQ(dut.commands().target_rad[5], 0.1);

  // two equal weights: the cumulative weight reaches exactly half at the lower value
  std::vector<BehaviorOutput> two(2);
  SetVote(&two[0], 5, 0.2, 0.5, kCoop);
  SetVote(&two[1], 5, -0.1, 0.5, kCoop);
  MotorAccumulator dut2(2);
  dut2.Accumulate(two, std::vector<double>(2, 1.0));
  EXPECT_EQ(dut2.commands().target_rad[5], -0.1);
  EXPECT_EQ(dut2.servo_influence(5, 0), 0.5);
  EXPECT_EQ(dut2.servo_influence(5, 1), 0.5);
}

GTEST_TEST(MotorAccumulator, GainScalesTheWeight) {
  // vote 1 at gain 0.4 loses to vote 0.5 at gain 1 (the paper's w = g * v)
  std::vector<BehaviorOutput> out(2);
  SetVote(&out[0], 0, 0.3, 0.5, kCoop);
  SetVote(&out[1], 0, -0.6, 1.0, kComp);
  MotorAccumulator dut(2);
  dut.Accumulate(out, std::vector<double>{1.0, 0.4});
  EXPECT_EQ(dut.top(0), 0);
  EXPECT_EQ(dut.commands().target_rad[0], 0.3);
  dut.Accumulate(out, std::vector<double>{1.0, 0.6});
  EXPECT_EQ(dut.top(0), 1);
  EXPECT_EQ(dut.commands().target_rad[0], -0.6);
}

GTEST_TEST(MotorAccumulator, TiesGoToTheFirstListed) {
  std::vector<BehaviorOutput> out(3);
  SetVote(&out[0], 0, 0.1, 0.6, kComp);
  SetVote(&out[1], 0, 0.2, 0.6, kComp);
  // cooperative listed first ties with a competitive one: the median of the cooperative
  SetVote(&out[0], 1, 0.1, 0.6, kCoop);
  SetVote(&out[1], 1, 0.2, 0.6, kComp);
  SetVote(&out[2], 1, 0.3, 0.2, kCoop);
  // competitive listed first ties with a cooperative one: winner takes all
  SetVote(&out[1], 2, 0.5, 0.3, kComp);
  SetVote(&out[2], 2, 0.6, 0.3, kCoop);
  // equal values in the median keep the listing order
  SetVote(&out[0], 3, 0.4, 0.5, kCoop);
  SetVote(&out[1], 3, 0.4, 0.5, kCoop);
  MotorAccumulator dut(3);
  dut.Accumulate(out, std::vector<double>(3, 1.0));
  EXPECT_EQ(dut.top(0), 0);
  EXPECT_EQ(dut.commands().target_rad[0], 0.1);
  EXPECT_EQ(dut.top(1), 0);
  EXPECT_EQ(dut.commands().target_rad[1], 0.1);  // sorted 0.1 (0.6), 0.3 (0.2): half 0.4
  EXPECT_DOUBLE_EQ(dut.servo_influence(1, 0), 0.75);
  EXPECT_EQ(dut.servo_influence(1, 1), 0.0);
  EXPECT_DOUBLE_EQ(dut.servo_influence(1, 2), 0.25);
  EXPECT_EQ(dut.top(2), 1);
  EXPECT_EQ(dut.commands().target_rad[2], 0.5);
  EXPECT_EQ(dut.commands().target_rad[3], 0.4);
}

GTEST_TEST(MotorAccumulator, NoWeightHoldsTheLastValue) {
  std::vector<BehaviorOutput> out(2);
  SetVote(&out[0], 4, 0.25, 1.0, kCoop, 0.7);
  SetVote(&out[1], 4, -0.5, 1.0, kComp, 0.9);
  MotorAccumulator dut(2);
  ServoCommands hold;
  hold.target_rad[6] = 0.125;
  dut.ResetHold(hold);
  dut.Accumulate(out, std::vector<double>{1.0, 0.0});
  EXPECT_EQ(dut.commands().target_rad[4], 0.25);
  EXPECT_EQ(dut.commands().target_rad[6], 0.125);  // nobody votes: the reset value
  EXPECT_EQ(dut.top(6), -1);
  // votes but zero gains: hold 0.25 and its velocity, all influences 0
  dut.Accumulate(out, std::vector<double>{0.0, 0.0});
  EXPECT_EQ(dut.commands().target_rad[4], 0.25);
  EXPECT_EQ(dut.commands().velocity_rad_s[4], 0.7);
  EXPECT_EQ(dut.top(4), -1);
  EXPECT_EQ(dut.servo_influence(4, 0), 0.0);
  EXPECT_EQ(dut.servo_influence(4, 1), 0.0);
  EXPECT_EQ(dut.influence()[0], 0.0);
  EXPECT_EQ(dut.influence()[1], 0.0);
  EXPECT_EQ(dut.max_weight()[0], 0.0);
  EXPECT_EQ(dut.max_vote()[0], 1.0);
}

GTEST_TEST(MotorAccumulator, InfluenceIsTheMedianOverVotedServos) {
  std::vector<BehaviorOutput> out(5);
  // B0 cooperative on servos 0..3
  for (std::size_t s = 0; s < 4; ++s) SetVote(&out[0], s, 0.0, 0.6, kCoop);
  SetVote(&out[1], 1, 0.1, 0.8, kComp);  // wins servo 1: i[1,0] = 0
  SetVote(&out[2], 2, 0.2, 0.6, kCoop);  // shares servo 2: i = 0.5
  SetVote(&out[3], 3, 0.3, 1.0, kCoop);  // i[3,0] = 0.6 / 1.6
  SetVote(&out[4], 7, 0.3, 1.0, kCoop);  // gain 0: votes, no weight
  MotorAccumulator dut(5);
  dut.Accumulate(out, std::vector<double>{1.0, 1.0, 1.0, 1.0, 0.0});
  EXPECT_EQ(dut.servo_influence(0, 0), 1.0);
  EXPECT_EQ(dut.servo_influence(1, 0), 0.0);
  EXPECT_EQ(dut.servo_influence(2, 0), 0.5);
  EXPECT_DOUBLE_EQ(dut.servo_influence(3, 0), 0.375);
  // even count: {0, 0.375, 0.5, 1} -> mean of the middle two
  EXPECT_DOUBLE_EQ(dut.influence()[0], (0.375 + 0.5) / 2.0);
  EXPECT_EQ(dut.influence()[1], 1.0);
  EXPECT_EQ(dut.influence()[2], 0.5);
  EXPECT_DOUBLE_EQ(dut.influence()[3], 0.625);
  EXPECT_EQ(dut.influence()[4], 0.0);
  // odd count {1, 0, 0.5} -> 0.5
  std::vector<BehaviorOutput> odd(out.begin(), out.begin() + 3);
  MotorAccumulator dut3(3);
  dut3.Accumulate(odd, std::vector<double>{1.0, 1.0, 1.0});
  EXPECT_EQ(dut3.servo_influence(3, 0), 1.0);  // alone on servo 3 now
  // {1, 0, 0.5, 1} -> (0.5 + 1) / 2
  EXPECT_DOUBLE_EQ(dut3.influence()[0], 0.75);
  for (std::size_t s = 0; s < 4; ++s) odd[0].servo[s].vote = s < 3 ? 0.6 : 0.0;
  dut3.Accumulate(odd, std::vector<double>{1.0, 1.0, 1.0});
  EXPECT_EQ(dut3.influence()[0], 0.5);  // {1, 0, 0.5}
}

GTEST_TEST(MotorAccumulator, LedPatternOfTheHeaviestExpression) {
  std::vector<BehaviorOutput> out(3);
  out[0].led_vote = 0.2;
  out[0].led_level.fill(10);
  out[1].led_vote = 1.0;
  out[1].led_level.fill(200);
  out[2].led_vote = 1.0;
  out[2].led_level.fill(99);
  MotorAccumulator dut(3);
  dut.Accumulate(out, std::vector<double>{1.0, 0.0, 0.5});
  EXPECT_EQ(dut.commands().led_level[0], 99);  // 0.5 beats 0.2
  dut.Accumulate(out, std::vector<double>{1.0, 0.5, 0.5});
  EXPECT_EQ(dut.commands().led_level[7], 200);  // tie: listed first
  dut.Accumulate(out, std::vector<double>{0.0, 0.0, 0.0});
  EXPECT_EQ(dut.commands().led_level[7], 200);  // nobody: hold
}

// random networks, fixed seed: structural properties of S
GTEST_TEST(MotorAccumulator, PropertiesOverRandomInputs) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> angle(-1.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const std::size_t n = 1 + rng() % 10;
    std::vector<BehaviorOutput> out(n);
    std::vector<double> gains(n);
    for (std::size_t b = 0; b < n; ++b) {
      gains[b] = unit(rng) < 0.2 ? 0.0 : unit(rng);
      for (std::size_t s = 0; s < kServoCount; ++s) {
        const double v = unit(rng) < 0.3 ? 0.0 : unit(rng);
        // coarse values so that equal values and equal weights happen
        const double c = std::round(angle(rng) * 4.0) / 4.0;
        SetVote(&out[b], s, c, v, unit(rng) < 0.4 ? kComp : kCoop, unit(rng));
      }
    }
    MotorAccumulator dut(n);
    ServoCommands hold;
    hold.target_rad.fill(7.0);  // impossible as a nominal value
    dut.ResetHold(hold);
    dut.Accumulate(out, gains);
    for (std::size_t s = 0; s < kServoCount; ++s) {
      const double r = dut.commands().target_rad[s];
      double sum_i = 0.0;
      double total = 0.0;
      bool is_input = false;
      for (std::size_t b = 0; b < n; ++b) {
        const double w = gains[b] * out[b].servo[s].vote;
        sum_i += dut.servo_influence(s, b);
        total += w;
        is_input = is_input || (w > 0.0 && out[b].servo[s].nominal_rad == r);
      }
      if (total > 0.0) {
        ASSERT_TRUE(is_input) << "trial " << trial << " servo " << s;
        ASSERT_NEAR(sum_i, 1.0, 1e-12) << "trial " << trial << " servo " << s;
        const auto top = static_cast<std::size_t>(dut.top(s));
        if (out[top].servo[s].mode == kComp) {
          ASSERT_EQ(r, out[top].servo[s].nominal_rad);
        } else {
          // weighted-median property over the cooperative votes
          double below = 0.0, at_or_below = 0.0, coop = 0.0;
          for (std::size_t b = 0; b < n; ++b) {
            const ServoVote& sv = out[b].servo[s];
            const double w = gains[b] * sv.vote;
            if (sv.mode != kCoop || !(w > 0.0)) continue;
            coop += w;
            if (sv.nominal_rad < r) below += w;
            if (sv.nominal_rad <= r) at_or_below += w;
          }
          ASSERT_LT(below, 0.5 * coop + 1e-12);
          ASSERT_GE(at_or_below, 0.5 * coop - 1e-12);
        }
      } else {
        ASSERT_EQ(r, 7.0);
        ASSERT_EQ(sum_i, 0.0);
      }
    }
    for (std::size_t b = 0; b < n; ++b) {
      ASSERT_GE(dut.influence()[b], 0.0);
      ASSERT_LE(dut.influence()[b], 1.0);
    }
  }
}

}  // namespace
}  // namespace mexi

namespace mexi {
namespace {

// random networks where a fifth of the values are NaN, infinite or far out of range: the
// commands are those of the same network with every unusable contribution removed and
// every finite value brought into range, so finite and within the limits
GTEST_TEST(MotorAccumulator, UnusableValuesAreDroppedAndTheRestClamped) {
  std::mt19937 rng(777);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double weird[] = {nan, inf, -inf, 1e300, -1e300, 5.0, -2.0};
  const auto maybe_weird = [&](double v) { return unit(rng) < 0.2 ? weird[rng() % 7] : v; };
  using A = MotorAccumulator;
  for (int trial = 0; trial < 500; ++trial) {
    const std::size_t n = 1 + rng() % 8;
    std::vector<BehaviorOutput> out(n), clean(n);
    std::vector<double> gains(n), clean_gains(n);
    std::uint64_t expected_rejections = 0;
    for (std::size_t b = 0; b < n; ++b) {
      gains[b] = maybe_weird(unit(rng));
      clean_gains[b] = std::isfinite(gains[b]) ? std::clamp(gains[b], 0.0, 1.0) : 0.0;
      expected_rejections += std::isfinite(gains[b]) ? 0 : 1;
      for (std::size_t s = 0; s < kServoCount; ++s) {
        const ServoVote v{maybe_weird(unit(rng) * 2 - 1), maybe_weird(unit(rng) < 0.3 ? 0.0 : unit(rng)),
                          unit(rng) < 0.4 ? kComp : kCoop, maybe_weird(unit(rng))};
        out[b].servo[s] = v;
        ServoVote& c = clean[b].servo[s];
        c = v;
        if (!std::isfinite(v.vote)) {
          c.vote = 0.0;
          ++expected_rejections;
        } else {
          c.vote = std::clamp(v.vote, 0.0, 1.0);
          if (c.vote > 0.0 && (!std::isfinite(v.nominal_rad) || !std::isfinite(v.velocity_rad_s))) {
            c.vote = 0.0;
            ++expected_rejections;
          }
        }
        if (c.vote > 0.0) {
          c.nominal_rad = std::clamp(v.nominal_rad, -A::kMaxNominalRad, A::kMaxNominalRad);
          c.velocity_rad_s = std::clamp(v.velocity_rad_s, 0.0, A::kMaxVelocityRadS);
        }
      }
    }
    MotorAccumulator dut(n), reference(n);
    dut.Accumulate(out, gains);
    reference.Accumulate(clean, clean_gains);
    ASSERT_EQ(dut.rejected_values(), expected_rejections) << "trial " << trial;
    ASSERT_EQ(reference.rejected_values(), 0u);
    for (std::size_t s = 0; s < kServoCount; ++s) {
      const double r = dut.commands().target_rad[s];
      const double v = dut.commands().velocity_rad_s[s];
      ASSERT_TRUE(std::isfinite(r) && std::isfinite(v)) << "trial " << trial << " servo " << s;
      ASSERT_LE(std::abs(r), A::kMaxNominalRad);
      ASSERT_GE(v, 0.0);
      ASSERT_LE(v, A::kMaxVelocityRadS);
      ASSERT_EQ(r, reference.commands().target_rad[s]) << "trial " << trial << " servo " << s;
      ASSERT_EQ(v, reference.commands().velocity_rad_s[s]);
      ASSERT_EQ(dut.top(s), reference.top(s));
    }
    for (std::size_t b = 0; b < n; ++b) {
      ASSERT_EQ(dut.influence()[b], reference.influence()[b]);
      ASSERT_EQ(dut.max_weight()[b], reference.max_weight()[b]);
    }
  }
}

GTEST_TEST(MotorAccumulator, RecordsTheFirstRejectionOfEachBehaviour) {
  std::vector<BehaviorOutput> out(2);
  SetVote(&out[0], 2, std::numeric_limits<double>::quiet_NaN(), 0.5, kCoop);
  SetVote(&out[0], 5, 0.1, std::numeric_limits<double>::infinity(), kCoop);
  SetVote(&out[1], 2, 0.3, 0.5, kCoop);
  out[1].led_vote = -std::numeric_limits<double>::infinity();
  MotorAccumulator dut(2);
  ServoCommands hold;
  hold.target_rad[0] = std::numeric_limits<double>::quiet_NaN();
  dut.ResetHold(hold);
  EXPECT_EQ(dut.commands().target_rad[0], 0.0) << "a non-finite hold is home";
  dut.Accumulate(out, std::vector<double>{1.0, 1.0});
  EXPECT_EQ(dut.rejected_last(0), 2u);
  EXPECT_EQ(dut.first_rejection_last(0).field, MotorAccumulator::Field::kNominal);
  EXPECT_EQ(dut.first_rejection_last(0).servo, 2u);
  EXPECT_EQ(dut.rejected_last(1), 1u);
  EXPECT_EQ(dut.first_rejection_last(1).field, MotorAccumulator::Field::kLedVote);
  EXPECT_EQ(dut.commands().target_rad[2], 0.3);
  dut.Accumulate(out, std::vector<double>{1.0, std::numeric_limits<double>::quiet_NaN()});
  EXPECT_EQ(dut.first_rejection_last(1).field, MotorAccumulator::Field::kGain);
  EXPECT_EQ(dut.rejected_values(), 7u);
  EXPECT_EQ(dut.rejected_values(1), 3u);
  EXPECT_EQ(dut.commands().target_rad[2], 0.3) << "nobody valid: held";
  EXPECT_EQ(dut.top(2), -1);
}

}  // namespace
}  // namespace mexi
