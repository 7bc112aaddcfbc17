// The flicker case of issue 13 (scenarios/standing_visitor.yaml): a visitor stands still 0.9 m
// away, a little to the side, with a second face in the room. Read from the run's trace, after
// the first second of standing: the face percept drops out at most once per 10 s (the tracks'
// doing: the detections alone drop out many times a second). The neck's reversals and RMS
// velocity are printed, not asserted: in this scene they come from the behaviours (LookAround
// outweighs FollowFace once the communication drive is satisfied, and sweeps), not from
// perception (docs/perception.md#tracks).

#include <gtest/gtest.h>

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
  std::vector<double> t, face, pan;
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
  Columns c;
  while (std::getline(in, line)) {
    std::vector<double> v;
    for (std::stringstream ss(line); std::getline(ss, line, ',');) v.push_back(line.empty() ? NAN : std::stod(line));
    c.t.push_back(v[ti]);
    c.face.push_back(v[fi]);
    c.pan.push_back(v[pi]);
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
  double sum_v2 = 0, last_v = 0;
  for (std::size_t k = 1; k < c.t.size(); ++k) {
    if (c.t[k] < kFrom) continue;
    dropouts += c.face[k - 1] > 0 && !(c.face[k] > 0);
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
}

}  // namespace
}  // namespace mexi
