// `mexi run --viewer` under a private Xvfb: the run shows every tick in the window at the
// chosen speed and completes; keys sent to the window (xdotool) pause it, step it one tick and
// quit it, and the outputs are written for the ticks it ran. Without a display it is refused.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "test_utils/run_mexi.h"
#include "test_utils/output_folders.h"
#include "test_utils/run_outputs.h"
#include "xvfb.h"

namespace {

namespace fs = std::filesystem;
using mexi::testing::MexiProcess;
using mexi::testing::RunMexi;

const std::string kSource = MEXI_SOURCE_DIR;

fs::path FreshDir(const std::string& name) { return mexi::testing::FreshDir("mexi_viewer_cli", name); }
using mexi::testing::ReadJson;

// the trace rows streamed so far (the trace is flushed row by row)
std::size_t TraceRows(const fs::path& part) {
  std::ifstream in(part);
  std::size_t lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  return lines == 0 ? 0 : lines - 1;
}

bool HaveXdotool() { return std::system("command -v xdotool > /dev/null 2>&1") == 0; }

void Key(const std::string& window, const std::string& key) {
  ASSERT_EQ(std::system(("xdotool key --window " + window + " " + key).c_str()), 0);
}

class ViewerCliTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { xvfb_ = new mexi::testing::ScopedXvfb(); }
  static void TearDownTestSuite() {
    delete xvfb_;
    xvfb_ = nullptr;
  }
  void SetUp() override {
    if (!xvfb_->ok()) GTEST_SKIP() << "Xvfb is not installed or did not start (tools/setup.sh installs it)";
  }
  static mexi::testing::ScopedXvfb* xvfb_;
};
mexi::testing::ScopedXvfb* ViewerCliTest::xvfb_ = nullptr;

TEST_F(ViewerCliTest, RunsAtTheChosenSpeedAndShowsEveryTick) {
  const fs::path out = FreshDir("speed");
  const fs::path scenario = out / "two_seconds.yaml";
  std::ofstream(scenario) << "duration: 2\n";
  const auto r =
      RunMexi("run " + scenario.string() + " --viewer --speed 2 --no-speech --out " + (out / "run").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json summary = ReadJson(out / "run" / "summary.json");
  EXPECT_EQ(summary["ended"], "completed");
  EXPECT_EQ(summary["ticks"], 50);
  EXPECT_EQ(summary["viewer_frames"], summary["ticks"]);
  // paced: 2 simulated seconds at 2x take at least 1 s of wall time (headless: ~0.3 s)
  EXPECT_GE(summary["wall_s"].get<double>(), 0.95 * 2.0 / 2.0);
}

TEST_F(ViewerCliTest, KeysPauseStepAndQuit) {
  if (!HaveXdotool()) GTEST_SKIP() << "xdotool is not installed (tools/setup.sh installs it)";
  const fs::path out = FreshDir("keys");
  // the trace grows in the run's staging folder until the run ends (outputs/output_folder.h)
  const auto rows = [&out] { return TraceRows(mexi::testing::StagedFile(out, "trace.csv.part")); };
  MexiProcess mexi("run " + kSource + "/scenarios/example_session.yaml --viewer --no-speech --out " + out.string(),
                   (out / "log.txt").string());
  ASSERT_TRUE(mexi.started());
  // the window, once it is mapped
  std::string window;
  for (int i = 0; i < 200 && window.empty() && mexi.Running(); ++i) {
    FILE* p = popen("xdotool search --name 'MEXI twin' 2>/dev/null | head -1", "r");
    char buf[64] = "";
    if (p != nullptr && fgets(buf, sizeof buf, p) != nullptr)
      window = std::string(buf).substr(0, std::string(buf).find('\n'));
    if (p != nullptr) pclose(p);
    if (window.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_FALSE(window.empty()) << "no viewer window appeared";
  for (int i = 0; i < 200 && rows() < 10; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_GE(rows(), 10u) << "the run does not advance";

  // space pauses: no tick runs while paused
  Key(window, "space");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const std::size_t paused_at = rows();
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  EXPECT_EQ(rows(), paused_at) << "ticks ran while paused";
  // s steps one tick at a time
  Key(window, "s");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  Key(window, "s");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_EQ(rows(), paused_at + 2);
  // space resumes
  Key(window, "space");
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  EXPECT_GT(rows(), paused_at + 2 + 5);

  // q quits; what ran is written
  Key(window, "q");
  for (int i = 0; i < 200 && mexi.Running(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const int code = mexi.Wait();
  EXPECT_EQ(code, 1) << "a run cut short by the user did not pass";
  const nlohmann::json summary = ReadJson(out / "summary.json");
  EXPECT_EQ(summary["ended"], "viewer closed");
  EXPECT_LT(summary["ticks"].get<int>(), summary["planned_ticks"].get<int>());
  EXPECT_TRUE(fs::exists(out / "trace.csv"));
}

TEST(ViewerCliNoDisplayTest, RefusedWithoutADisplay) {
  unsetenv("DISPLAY");  // the child inherits no display, whatever ran before
  const auto r =
      RunMexi("run " + kSource + "/scenarios/servo_tour.yaml --viewer --out " + FreshDir("nodisplay").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no X display"), std::string::npos) << r.output;
}

}  // namespace
