// How a run ends, and that nothing recorded is lost (docs/specification.md §8): SIGINT and SIGTERM mid-run
// leave a complete trace up to the last tick, a playable video and a summary that says why the
// run ended; a MuJoCo warning fails the run; every PWM frame is checked against the limits.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/videoio.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <thread>

#include "test_utils/output_folders.h"
#include "test_utils/run_mexi.h"
#include "test_utils/run_outputs.h"

namespace {

namespace fs = std::filesystem;
using mexi::testing::MexiProcess;
using mexi::testing::RunMexi;

const std::string kSource = MEXI_SOURCE_DIR;

fs::path FreshDir(const std::string& name) { return mexi::testing::FreshDir("mexi_run_endings", name); }
using mexi::testing::ReadJson;

// rows of a CSV file, and whether every row has as many fields as the header
struct CsvShape {
  std::size_t rows = 0;  // without the header
  bool rectangular = true;
  double last_t = -1;
};
CsvShape ReadCsvShape(const fs::path& p) {
  CsvShape shape;
  std::ifstream in(p);
  std::string line;
  std::size_t fields = 0;
  for (bool header = true; std::getline(in, line); header = false) {
    const std::size_t n = 1 + std::count(line.begin(), line.end(), ',');
    if (header) {
      fields = n;
      continue;
    }
    shape.rectangular = shape.rectangular && n == fields;
    shape.last_t = std::stod(line.substr(0, line.find(',')));
    ++shape.rows;
  }
  return shape;
}

// waits until the run into `out` has streamed at least `rows` ticks of its trace (in its staging
// folder beside `out`)
bool WaitForRows(MexiProcess& mexi, const fs::path& out, std::size_t rows) {
  for (int i = 0; i < 1200 && mexi.Running(); ++i) {
    const fs::path part = mexi::testing::StagedFile(out, "trace.csv.part");
    if (!part.empty() && fs::exists(part) && ReadCsvShape(part).rows >= rows) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

class InterruptTest : public ::testing::TestWithParam<int> {};

TEST_P(InterruptTest, SignalMidRunKeepsTraceVideoAndSummary) {
  const int signo = GetParam();
  const std::string name = signo == SIGINT ? "sigint" : "sigterm";
  const fs::path out = FreshDir(name);
  MexiProcess mexi("run " + kSource + "/scenarios/example_session.yaml --record --quiet --out " + out.string(),
                   (out / "log.txt").string());
  ASSERT_TRUE(mexi.started());
  ASSERT_TRUE(WaitForRows(mexi, out, 25)) << "the run did not get going";
  mexi.Signal(signo);
  const int code = mexi.Wait();
  std::ifstream log_file(out / "log.txt");
  const std::string log((std::istreambuf_iterator<char>(log_file)), {});
  EXPECT_EQ(code, 128 + signo) << log;

  // the summary says why and when it ended
  ASSERT_TRUE(fs::exists(out / "summary.json")) << log;
  const nlohmann::json summary = ReadJson(out / "summary.json");
  EXPECT_EQ(summary["ended"], "interrupted by " + std::string(signo == SIGINT ? "SIGINT" : "SIGTERM"));
  EXPECT_FALSE(summary["passed"].get<bool>());
  const int ticks = summary["ticks"];
  EXPECT_GE(ticks, 25);
  EXPECT_LT(ticks, summary["planned_ticks"].get<int>());

  // the trace: complete rows up to the last tick, under its final name
  EXPECT_FALSE(fs::exists(out / "trace.csv.part"));
  const CsvShape trace = ReadCsvShape(out / "trace.csv");
  EXPECT_EQ(trace.rows, static_cast<std::size_t>(ticks));
  EXPECT_TRUE(trace.rectangular);
  EXPECT_NEAR(trace.last_t, (ticks - 1) * 0.04, 1e-6);

  // the video plays, one frame a tick
  ASSERT_TRUE(fs::exists(out / "video.mp4"));
  cv::VideoCapture video((out / "video.mp4").string());
  ASSERT_TRUE(video.isOpened());
  int frames = 0;
  for (cv::Mat f; video.read(f);) ++frames;
  EXPECT_EQ(frames, ticks);
  EXPECT_EQ(summary["video_frames"].get<int>(), ticks);
  EXPECT_TRUE(fs::exists(out / "state.png"));
}

INSTANTIATE_TEST_SUITE_P(Signals, InterruptTest, ::testing::Values(SIGINT, SIGTERM),
                         [](const ::testing::TestParamInfo<int>& p) {
                           return std::string(p.param == SIGINT ? "SIGINT" : "SIGTERM");
                         });

TEST(RunEndingsTest, CompletedRunChecksEveryPwmFrameAndThePhysics) {
  const fs::path out = FreshDir("completed");
  const auto r = RunMexi("run " + kSource + "/scenarios/servo_tour.yaml --quiet --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json summary = ReadJson(out / "summary.json");
  EXPECT_EQ(summary["ended"], "completed");
  EXPECT_EQ(summary["ticks"], summary["planned_ticks"]);
  // 50 PWM frames a simulated second
  EXPECT_NEAR(summary["pwm_frames_checked"].get<double>(), 50.0 * summary["duration_s"].get<double>(), 2.0);
  EXPECT_EQ(summary["limit_violations"], 0);
  EXPECT_EQ(summary["mujoco_warnings"], 0);
  EXPECT_EQ(summary["rejected"]["behavior_values"], 0);
  EXPECT_EQ(summary["rejected"]["eye_frames"], 0);
  EXPECT_NE(r.output.find("ok    physics no MuJoCo warnings"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ok    limits servo limits"), std::string::npos) << r.output;
}

TEST(RunEndingsTest, MujocoWarningFailsTheRun) {
  // the head with servos far too stiff for the explicit integrator: the physics blows up
  const fs::path out = FreshDir("unstable");
  std::ifstream in(kSource + "/models/mexi.xml");
  std::string xml((std::istreambuf_iterator<char>(in)), {});
  xml = std::regex_replace(xml, std::regex("integrator=\"implicit\""), "integrator=\"Euler\"");
  xml = std::regex_replace(
      xml, std::regex("gainprm=\"5\" biastype=\"affine\" biasprm=\"0 -5 -0.03\"\\s*forcerange=\"[^\"]*\""),
      "gainprm=\"1e12\" biastype=\"affine\" biasprm=\"0 -1e12 0\"");
  ASSERT_NE(xml.find("1e12"), std::string::npos) << "the model's micro servo class changed: update this test";
  const fs::path model = out / "unstable_head.xml";
  std::ofstream(model) << xml;

  const auto r = RunMexi("run " + kSource + "/scenarios/servo_tour.yaml --quiet --model " + model.string() + " --out " +
                         (out / "run").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("FAIL  physics no MuJoCo warnings"), std::string::npos) << r.output;
  const nlohmann::json summary = ReadJson(out / "run" / "summary.json");
  EXPECT_GT(summary["mujoco_warnings"].get<int>(), 0);
  EXPECT_FALSE(summary["passed"].get<bool>());
  EXPECT_EQ(summary["ended"], "completed") << "a warning fails the run but does not cut it short";
}

}  // namespace
