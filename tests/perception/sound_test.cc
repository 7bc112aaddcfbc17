#include "perception/sound.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace mexi {
namespace {

SoundInput One(double x, double y, double z, double loudness, bool active = true) {
  SoundInput in;
  in.sources.push_back({{x, y, z}, loudness, active});
  return in;
}

TEST(SoundTest, LeftSourceIsLouderLeftAndGivesPositiveAzimuth) {
  const SoundConfig c;
  const MicLevels left = ComputeMicLevels(One(1, 1, 0.5, 0.8), c.mics, c);
  EXPECT_GT(left.left, left.right);
  Percept p;
  ASSERT_TRUE(MakeNoisePercept(left, c.mics, c, &p));
  EXPECT_EQ(p.type, PerceptType::kNoise);
  EXPECT_GT(p.azimuth_rad, 0.0);

  const MicLevels right = ComputeMicLevels(One(1, -1, 0.5, 0.8), c.mics, c);
  EXPECT_GT(right.right, right.left);
  ASSERT_TRUE(MakeNoisePercept(right, c.mics, c, &p));
  EXPECT_LT(p.azimuth_rad, 0.0);

  // straight ahead: equal levels, azimuth 0; straight left: +90 deg
  ASSERT_TRUE(MakeNoisePercept(ComputeMicLevels(One(2, 0, 0, 1), c.mics, c), c.mics, c, &p));
  EXPECT_NEAR(p.azimuth_rad, 0.0, 1e-12);
  ASSERT_TRUE(MakeNoisePercept(ComputeMicLevels(One(0, 1, 0, 1), c.mics, c), c.mics, c, &p));
  EXPECT_NEAR(p.azimuth_rad, std::numbers::pi / 2, 1e-6);
}

TEST(SoundTest, LevelFallsWithTheSquareOfDistance) {
  SoundConfig c;
  c.head_shadow = 0.0;
  c.mics = {{0, 0.0001, 0}, {0, -0.0001, 0}};
  const double near = ComputeMicLevels(One(1, 0, 0, 1), c.mics, c).left;
  const double far = ComputeMicLevels(One(2, 0, 0, 1), c.mics, c).left;
  EXPECT_NEAR(near / far, 4.0, 1e-3);
  EXPECT_NEAR(near, 1.0, 1e-6);
}

TEST(SoundTest, StrengthAndSilence) {
  const SoundConfig c;
  Percept p;
  // inactive or silent sources: no percept
  EXPECT_FALSE(MakeNoisePercept(ComputeMicLevels(One(1, 0, 0, 1, false), c.mics, c), c.mics, c, &p));
  EXPECT_FALSE(MakeNoisePercept(ComputeMicLevels(SoundInput{}, c.mics, c), c.mics, c, &p));
  // far and quiet: below min_strength
  EXPECT_FALSE(MakeNoisePercept(ComputeMicLevels(One(10, 0, 0, 0.5), c.mics, c), c.mics, c, &p));
  // loud and close: clipped at 1
  ASSERT_TRUE(MakeNoisePercept(ComputeMicLevels(One(0.3, 0, 0, 1), c.mics, c), c.mics, c, &p));
  EXPECT_EQ(p.strength, 1.0);
  // louder -> stronger
  Percept a, b;
  ASSERT_TRUE(MakeNoisePercept(ComputeMicLevels(One(2, 0.5, 0, 0.5), c.mics, c), c.mics, c, &a));
  ASSERT_TRUE(MakeNoisePercept(ComputeMicLevels(One(2, 0.5, 0, 1.0), c.mics, c), c.mics, c, &b));
  EXPECT_GT(b.strength, a.strength);
  EXPECT_GE(a.strength, 0.0);
  EXPECT_LE(b.strength, 1.0);
}

}  // namespace
}  // namespace mexi
