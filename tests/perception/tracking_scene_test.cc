// The flicker case of issue 13 (scenarios/standing_visitor.yaml): a visitor stands still 0.9 m
// away, a little to the side, with a second face in the room. Read from the run's trace, after
// the first second of standing: while the visitor is in an eye's view the face percept drops out
// at most once per 10 s (the tracks' doing: the detections alone drop out many times a second).
// While FollowFace holds the neck on the visitor (until the communication drive is satisfied and
// LookAround takes over, Figure 6's t3), after the hold's first second: the pan turns back at
// most once a second and its RMS velocity is at most 0.1 rad/s (docs/perception.md#tracks).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test_utils/run_mexi.h"
#include "test_utils/run_outputs.h"

namespace mexi {
namespace {

struct Columns {
  std::vector<double> t, face, pan, azimuth, visitor, bystander, visible, follow;
};

Columns ReadTrace(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::stringstream ss(line); std::getline(ss, line, ',');) names.push_back(line);
  const auto index = [&](const std::string& n) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == n) return static_cast<int>(i);
    }
    ADD_FAILURE() << "no column " << n;
    return 0;
  };
  const int ti = index("t"), fi = index("percept.face.strength"), pi = index("servo.neck_pan.position");
  const int ai = index("percept.face.azimuth"), vi = index("truth.visitor.azimuth"), bi = index("truth.bystander.azimuth");
  const int si = index("truth.visitor.visible"), ffi = index("behavior.FollowFace.influence");
  Columns c;
  while (std::getline(in, line)) {
    std::vector<double> v;
    for (std::stringstream ss(line); std::getline(ss, line, ',');) v.push_back(line.empty() ? NAN : std::stod(line));
    c.t.push_back(v[ti]);
    c.face.push_back(v[fi]);
    c.pan.push_back(v[pi]);
    c.azimuth.push_back(v[ai]);
    c.visitor.push_back(v[vi]);
    c.bystander.push_back(v[bi]);
    c.visible.push_back(v[si]);
    c.follow.push_back(v[ffi]);
  }
  return c;
}

TEST(TrackingSceneTest, AStillVisitorIsHeldWithoutFlicker) {
  const auto out = testing::FreshDir("mexi_perception", "standing_visitor");
  const auto r = testing::RunMexi("run " + std::string(MEXI_SOURCE_DIR) + "/scenarios/standing_visitor.yaml --out " +
                                  out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Columns c = ReadTrace(out / "trace.csv");
  ASSERT_GT(c.t.size(), 700u);
  // the visitor stands from t = 5 s; counted from 6 s to the end (24 s)
  constexpr double kFrom = 6.0;
  int dropouts = 0;
  std::vector<double> azimuth_error;  // from the nearer face's true direction (the eyes' midpoint)
  for (std::size_t k = 1; k < c.t.size(); ++k) {
    if (c.t[k] < kFrom) continue;
    dropouts += c.visible[k] >= 1 && c.face[k - 1] > 0 && !(c.face[k] > 0);
    if (c.face[k] > 0) {
      azimuth_error.push_back(std::min(std::abs(c.azimuth[k] - c.visitor[k]), std::abs(c.azimuth[k] - c.bystander[k])));
    }
  }
  const double seconds = c.t.back() - kFrom;
  RecordProperty("face_dropouts", dropouts);
  EXPECT_LE(dropouts, static_cast<int>(seconds / 10.0)) << "at most one dropout per 10 s in view";
  // directions are the head's, not one eye's: 0.007 rad measured, 0.052 when one eye's view
  // was taken for the head's (docs/perception.md, "From the eyes' midpoint")
  ASSERT_GT(azimuth_error.size(), 300u);
  std::nth_element(azimuth_error.begin(), azimuth_error.begin() + azimuth_error.size() / 2, azimuth_error.end());
  const double median_error = azimuth_error[azimuth_error.size() / 2];

  // FollowFace's longest hold of the neck once the visitor stands, from its first second on
  std::size_t best_from = 0, best_to = 0;
  for (std::size_t k = 0; k < c.t.size();) {
    if (c.t[k] < 5.0 || c.follow[k] < 1) {
      ++k;
      continue;
    }
    std::size_t end = k;
    while (end < c.t.size() && c.follow[end] >= 1) ++end;
    if (end - k > best_to - best_from) {
      best_from = k;
      best_to = end;
    }
    k = end;
  }
  const double hold_start = best_from < c.t.size() ? c.t[best_from] : 0;
  std::size_t from = best_from;
  while (from < best_to && c.t[from] < hold_start + 1.0) ++from;
  ASSERT_GT(best_to, from + 50) << "FollowFace holds the neck for at least 3 s";
  const double hold_s = c.t[best_to - 1] - c.t[from];
  // a reversal: the pan turns back by more than 0.01 rad (0.6 deg) from its last extreme
  constexpr double kTurnBackRad = 0.01;
  int reversals = 0, direction = 0;
  double extreme = c.pan[from], sum_v2 = 0;
  for (std::size_t k = from + 1; k < best_to; ++k) {
    const double v = (c.pan[k] - c.pan[k - 1]) / (c.t[k] - c.t[k - 1]);
    sum_v2 += v * v;
    const double p = c.pan[k];
    if (direction >= 0 && p < extreme - kTurnBackRad) {
      reversals += direction > 0;
      direction = -1;
      extreme = p;
    } else if (direction <= 0 && p > extreme + kTurnBackRad) {
      reversals += direction < 0;
      direction = 1;
      extreme = p;
    } else if ((direction > 0 && p > extreme) || (direction < 0 && p < extreme)) {
      extreme = p;
    }
  }
  const double rms = std::sqrt(sum_v2 / static_cast<double>(best_to - from - 1));
  RecordProperty("neck_pan_reversals", reversals);
  std::printf(
      "standing visitor, %.0f s: %d face dropouts in view, median azimuth error %.4f rad; FollowFace holds the "
      "neck from %.2f s, over the %.1f s after its first second: %d reversals, RMS %.3f rad/s\n",
      seconds, dropouts, median_error, hold_start, hold_s, reversals, rms);
  EXPECT_LT(median_error, 0.03);
  EXPECT_LE(reversals, static_cast<int>(hold_s)) << "at most one reversal a second";
  EXPECT_LE(rms, 0.1);
}

}  // namespace
}  // namespace mexi
