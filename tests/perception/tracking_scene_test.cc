// The tracks' flicker case (scenarios/standing_visitor.yaml): a visitor stands still 0.9 m
// away, a little to the side, with a second face in the room. Read from the run's trace, after
// the first second of standing: while the visitor is in an eye's view the face percept drops out
// at most once per 10 s (the tracks' doing: the detections alone drop out many times a second).
// While FollowFace holds the neck on the visitor (until the communication drive is satisfied and
// LookAround takes over, Figure 6's t3), after the hold's first second: the pan turns back at
// most once a second and its RMS velocity is at most 0.1 rad/s (docs/perception.md#tracks).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "test_utils/run_mexi.h"
#include "test_utils/run_outputs.h"

namespace mexi {
namespace {

using Column = std::vector<double>;

// the neck's motion over ticks [from, to) of a trace
struct PanMotion {
  int turn_backs = 0;    // the pan turns back by more than the threshold from its last extreme
  int sign_changes = 0;  // the pan velocity changes sign, each side beyond 0.02 rad/s
  double rms_rad_s = 0;  // RMS pan velocity
};

PanMotion MotionOf(const Column& t, const Column& pan, std::size_t from, std::size_t to, double turn_back_rad) {
  PanMotion m;
  int direction = 0;
  double extreme = pan[from], sum_v2 = 0, last_v = 0;
  for (std::size_t k = from + 1; k < to; ++k) {
    const double v = (pan[k] - pan[k - 1]) / (t[k] - t[k - 1]);
    sum_v2 += v * v;
    if (std::abs(v) > 0.02) {
      m.sign_changes += last_v != 0 && (v > 0) != (last_v > 0);
      last_v = v;
    }
    const double p = pan[k];
    if (direction >= 0 && p < extreme - turn_back_rad) {
      m.turn_backs += direction > 0;
      direction = -1;
      extreme = p;
    } else if (direction <= 0 && p > extreme + turn_back_rad) {
      m.turn_backs += direction < 0;
      direction = 1;
      extreme = p;
    } else if ((direction > 0 && p > extreme) || (direction < 0 && p < extreme)) {
      extreme = p;
    }
  }
  m.rms_rad_s = std::sqrt(sum_v2 / static_cast<double>(std::max<std::size_t>(1, to - from - 1)));
  return m;
}

TEST(TrackingSceneTest, AStillVisitorIsHeldWithoutFlicker) {
  const auto out = testing::FreshDir("mexi_perception", "standing_visitor");
  const auto r = testing::RunMexi("run " + std::string(MEXI_SOURCE_DIR) + "/scenarios/standing_visitor.yaml --out " +
                                  out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  testing::TraceColumns trace = testing::ReadTraceColumns((out / "trace.csv").string());
  for (const char* name :
       {"t", "percept.face.strength", "servo.neck_pan.position", "percept.face.azimuth", "truth.visitor.azimuth",
        "truth.bystander.azimuth", "truth.visitor.visible", "behavior.FollowFace.influence"}) {
    ASSERT_TRUE(trace.count(name)) << "no column " << name;
  }
  const Column &t = trace["t"], &face = trace["percept.face.strength"], &pan = trace["servo.neck_pan.position"];
  const Column &azimuth = trace["percept.face.azimuth"], &visible = trace["truth.visitor.visible"];
  const Column &visitor = trace["truth.visitor.azimuth"], &bystander = trace["truth.bystander.azimuth"];
  const Column& follow = trace["behavior.FollowFace.influence"];
  ASSERT_GT(t.size(), 700u);
  // the visitor stands from t = 5 s; counted from 6 s to the end (24 s)
  constexpr double kFrom = 6.0;
  int dropouts = 0, hand_overs = 0;
  std::size_t first = 0;
  std::vector<double> azimuth_error;  // from the nearer face's true direction (the eyes' midpoint)
  for (std::size_t k = 1; k < t.size(); ++k) {
    if (t[k] < kFrom) continue;
    if (first == 0) first = k;
    dropouts += visible[k] >= 1 && face[k - 1] > 0 && !(face[k] > 0);
    hand_overs += k > first && (follow[k] >= 1) != (follow[k - 1] >= 1);
    if (face[k] > 0)
      azimuth_error.push_back(std::min(std::abs(azimuth[k] - visitor[k]), std::abs(azimuth[k] - bystander[k])));
  }
  const double seconds = t.back() - kFrom;
  RecordProperty("face_dropouts", dropouts);
  EXPECT_LE(dropouts, static_cast<int>(seconds / 10.0)) << "at most one dropout per 10 s in view";
  // directions are the head's, not one eye's: 0.007 rad measured, 0.052 when one eye's view
  // was taken for the head's (docs/perception.md, "From the eyes' midpoint")
  ASSERT_GT(azimuth_error.size(), 300u);
  std::nth_element(azimuth_error.begin(), azimuth_error.begin() + azimuth_error.size() / 2, azimuth_error.end());
  const double median_error = azimuth_error[azimuth_error.size() / 2];

  // FollowFace's longest hold of the neck once the visitor stands, from its first second on
  std::size_t best_from = 0, best_to = 0;
  for (std::size_t k = 0; k < t.size();) {
    if (t[k] < 5.0 || follow[k] < 1) {
      ++k;
      continue;
    }
    std::size_t end = k;
    while (end < t.size() && follow[end] >= 1) ++end;
    if (end - k > best_to - best_from) {
      best_from = k;
      best_to = end;
    }
    k = end;
  }
  const double hold_start = t[best_from];
  std::size_t from = best_from;
  while (from < best_to && t[from] < hold_start + 1.0) ++from;
  ASSERT_GT(best_to, from + 50) << "FollowFace holds the neck for at least 3 s";
  const double hold_s = t[best_to - 1] - t[from];
  // a reversal: the pan turns back by more than 0.01 rad (0.6 deg) from its last extreme
  const PanMotion hold = MotionOf(t, pan, from, best_to, 0.01);
  const PanMotion fine = MotionOf(t, pan, from, best_to, 0.005);
  const PanMotion whole = MotionOf(t, pan, first, t.size(), 0.01);
  RecordProperty("neck_pan_reversals", hold.turn_backs);
  std::printf(
      "standing visitor, %.0f s: %d face dropouts in view, median azimuth error %.4f rad, %d hand-overs of the "
      "neck; velocity sign changes %d, RMS %.3f rad/s\n"
      "FollowFace holds the neck from %.2f s; over the %.1f s after its first second: %d turn-backs beyond "
      "0.01 rad (%d beyond 0.005 rad, %d velocity sign changes), RMS %.3f rad/s\n",
      seconds, dropouts, median_error, hand_overs, whole.sign_changes, whole.rms_rad_s, hold_start, hold_s,
      hold.turn_backs, fine.turn_backs, hold.sign_changes, hold.rms_rad_s);
  EXPECT_LT(median_error, 0.03);
  EXPECT_LE(hold.turn_backs, static_cast<int>(hold_s)) << "at most one reversal a second";
  EXPECT_LE(hold.rms_rad_s, 0.1);
}

}  // namespace
}  // namespace mexi
