// The flicker case of issue 13 (scenarios/standing_visitor.yaml): a visitor stands still 0.9 m
// away, a little to the side, with a second face in the room. Read from the run's trace, after
// the first second of standing: the face percept drops out at most once per 10 s (the tracks'
// doing: the detections alone drop out many times a second). The neck's reversals and RMS
// velocity are printed, not asserted: in this scene they come from the behaviours (LookAround
// outweighs FollowFace once the communication drive is satisfied, and sweeps), not from
// perception (docs/perception.md#tracks).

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
  std::vector<double> t, face, pan, azimuth, visitor, bystander;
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
  int dropouts = 0, reversals = 0, n = 0;
  std::vector<double> azimuth_error;  // from the nearer face's true direction (the eyes' midpoint)
  double sum_v2 = 0, last_v = 0;
  for (std::size_t k = 1; k < c.t.size(); ++k) {
    if (c.t[k] < kFrom) continue;
    dropouts += c.face[k - 1] > 0 && !(c.face[k] > 0);
    if (c.face[k] > 0) {
      azimuth_error.push_back(std::min(std::abs(c.azimuth[k] - c.visitor[k]), std::abs(c.azimuth[k] - c.bystander[k])));
    }
    const double v = (c.pan[k] - c.pan[k - 1]) / (c.t[k] - c.t[k - 1]);
    sum_v2 += v * v;
    ++n;
    // a reversal: the velocity changes sign, each side beyond a dead band of 0.02 rad/s
    if (std::abs(v) > 0.02) {
      reversals += last_v != 0 && (v > 0) != (last_v > 0);
      last_v = v;
    }
  }
  const double seconds = c.t.back() - kFrom;
  const double rms = std::sqrt(sum_v2 / std::max(1, n));
  RecordProperty("face_dropouts", dropouts);
  RecordProperty("neck_pan_reversals", reversals);
  std::printf("standing visitor, %.0f s: %d face dropouts, %d neck pan reversals, RMS %.3f rad/s\n", seconds, dropouts,
              reversals, rms);
  EXPECT_LE(dropouts, static_cast<int>(seconds / 10.0)) << "at most one dropout per 10 s";
  // directions are the head's, not one eye's: 0.016 rad measured, 0.052 when one eye's view
  // was taken for the head's (docs/perception.md#tracks)
  ASSERT_GT(azimuth_error.size(), 300u);
  std::nth_element(azimuth_error.begin(), azimuth_error.begin() + azimuth_error.size() / 2, azimuth_error.end());
  const double median_error = azimuth_error[azimuth_error.size() / 2];
  std::printf("median face azimuth error %.4f rad\n", median_error);
  EXPECT_LT(median_error, 0.03);
}

}  // namespace
}  // namespace mexi
