// Tracks (docs/perception.md#tracks): a percept lives through a few missed detections with a
// decaying strength, keeps its id, follows its object with a short lag, stays on it while the
// head turns, and a one-tick blip does not linger. (That updates allocate nothing is
// checked in perception_alloc_test.cc, the one file of this binary that counts allocations.)

#include <gtest/gtest.h>

#include <cmath>

#include "perception/percept_tracker.h"

namespace mexi {
namespace {

Percept Detection(PerceptType type, double azimuth_rad, double strength = 0.8, double distance_m = 1.0) {
  Percept p;
  p.type = type;
  p.azimuth_rad = azimuth_rad;
  p.strength = strength;
  p.distance_m = distance_m;
  p.box_w = p.box_h = 40;
  return p;
}

const Percept* Find(const std::vector<Percept>& ps, PerceptType type) {
  for (const auto& p : ps) {
    if (p.type == type) return &p;
  }
  return nullptr;
}

TEST(PerceptTrackerTest, ATrackLivesThroughMissedTicksWithDecayingStrength) {
  const TrackingConfig config;
  PerceptTracker tracker(config);
  std::vector<Percept> out;
  for (int k = 0; k < 3; ++k) tracker.Update({Detection(PerceptType::kFace, 0.1)}, &out);
  ASSERT_EQ(out.size(), 1u);
  const int id = out[0].track_id;
  EXPECT_GE(id, 0);
  double last = out[0].strength;
  for (int miss = 1; miss <= config.max_missed_ticks; ++miss) {
    tracker.Update({}, &out);
    ASSERT_EQ(out.size(), 1u) << "missed tick " << miss;
    EXPECT_EQ(out[0].track_id, id);
    EXPECT_EQ(out[0].missed_ticks, miss);
    EXPECT_NEAR(out[0].strength, last * config.miss_decay, 1e-12);
    last = out[0].strength;
  }
  tracker.Update({}, &out);
  EXPECT_TRUE(out.empty()) << "gone after max_missed_ticks + 1 misses";
  // seen again: a new track
  tracker.Update({Detection(PerceptType::kFace, 0.1)}, &out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NE(out[0].track_id, id);
}

TEST(PerceptTrackerTest, ADetectionSeenOnceDoesNotLinger) {
  PerceptTracker tracker{TrackingConfig{}};
  std::vector<Percept> out;
  tracker.Update({Detection(PerceptType::kTux, -0.3)}, &out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_DOUBLE_EQ(out[0].strength, 0.8) << "a new track starts at the detection's strength";
  tracker.Update({}, &out);
  EXPECT_TRUE(out.empty());
}

TEST(PerceptTrackerTest, ObjectsKeepTheirIdsAndNoisePassesThrough) {
  PerceptTracker tracker{TrackingConfig{}};
  std::vector<Percept> out;
  Percept noise;
  noise.type = PerceptType::kNoise;
  noise.strength = 0.4;
  int a = -1, b = -1;
  for (int k = 0; k < 20; ++k) {
    // two faces 20 degrees apart walking towards each other slowly, the toy still
    const double s = 0.003 * k;
    tracker.Update({Detection(PerceptType::kFace, 0.2 - s), Detection(PerceptType::kFace, -0.15 + s),
                    Detection(PerceptType::kToy, 0.0), noise},
                   &out);
    ASSERT_EQ(out.size(), 4u);
    int faces = 0;
    for (const auto& p : out) {
      if (p.type != PerceptType::kFace) continue;
      ++faces;
      int& id = p.azimuth_rad > 0.02 ? a : b;
      if (k == 0) id = p.track_id;
      EXPECT_EQ(p.track_id, id) << "tick " << k;
    }
    EXPECT_EQ(faces, 2);
    const Percept* n = Find(out, PerceptType::kNoise);
    ASSERT_NE(n, nullptr);
    EXPECT_EQ(n->track_id, -1);
  }
  EXPECT_NE(a, b);
}

// the lag the docs give: by default a step of the direction is followed to within 10 % in
// this many ticks
TEST(PerceptTrackerTest, AStepIsFollowedWithinAFewTicks) {
  PerceptTracker tracker{TrackingConfig{}};
  std::vector<Percept> out;
  for (int k = 0; k < 25; ++k) tracker.Update({Detection(PerceptType::kFace, 0.0)}, &out);
  const double step = 3.0 * 3.14159265 / 180;  // inside the gate
  tracker.Update({Detection(PerceptType::kFace, step)}, &out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_LT(out[0].azimuth_rad, 0.9 * step) << "smoothed: not the detection's own direction at once";
  int ticks = 1;
  for (; ticks < 25 && std::abs(out[0].azimuth_rad - step) > 0.1 * step; ++ticks) {
    tracker.Update({Detection(PerceptType::kFace, step)}, &out);
    ASSERT_EQ(out.size(), 1u);
  }
  EXPECT_LE(ticks, 3) << "ticks to within 10 % of a step";
  // a constant rate is followed without a standing lag
  double az = step;
  for (int k = 0; k < 25; ++k) {
    az += 0.004;  // 0.1 rad/s at 25 Hz
    tracker.Update({Detection(PerceptType::kFace, az)}, &out);
  }
  EXPECT_NEAR(out[0].azimuth_rad, az, 0.002);
}

TEST(PerceptTrackerTest, UnsmoothedADetectedTrackHasTheDetectionsDirection) {
  TrackingConfig raw;
  raw.smooth_direction = false;
  PerceptTracker tracker{raw};
  std::vector<Percept> out;
  for (int k = 0; k < 5; ++k) tracker.Update({Detection(PerceptType::kFace, 0.0)}, &out);
  tracker.Update({Detection(PerceptType::kFace, 0.05, 0.4)}, &out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_DOUBLE_EQ(out[0].azimuth_rad, 0.05);
  EXPECT_NEAR(out[0].strength, 0.6, 1e-12) << "the strength is smoothed all the same: 0.8 + 0.5 (0.4 - 0.8)";
}

TEST(PerceptTrackerTest, ACoastingTrackStaysOnItsObjectWhileTheHeadTurns) {
  PerceptTracker tracker{TrackingConfig{}};
  std::vector<Percept> out;
  for (int k = 0; k < 10; ++k) tracker.Update({Detection(PerceptType::kFace, 0.2)}, &out);
  // unseen for three ticks while the head turns 0.15 rad towards it
  for (int k = 1; k <= 3; ++k) {
    tracker.Update({}, NeckPose{0.05 * k, 0.0}, &out);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_NEAR(out[0].azimuth_rad, 0.2 - 0.05 * k, 2e-3);
  }
  // and the detection, now head-relative 0.05 rad, joins it
  const int id = out[0].track_id;
  tracker.Update({Detection(PerceptType::kFace, 0.05)}, NeckPose{0.15, 0.0}, &out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].track_id, id);
}

TEST(PerceptTrackerTest, FarDetectionsStartTheirOwnTrack) {
  PerceptTracker tracker{TrackingConfig{}};
  std::vector<Percept> out;
  for (int k = 0; k < 5; ++k) tracker.Update({Detection(PerceptType::kFace, 0.0, 0.8, 1.0)}, &out);
  // same direction, three times as far: another face
  tracker.Update({Detection(PerceptType::kFace, 0.0, 0.5, 3.0)}, &out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NE(out[0].track_id, out[1].track_id);
}

}  // namespace
}  // namespace mexi
