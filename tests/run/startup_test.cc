// The start-up's stages in summary.json (`startup_s`, docs/performance.md "Start-up"): every
// stage there, none negative, together no more than the total. No timing threshold: speed is
// the benchmarks' (mexi bench, docs/performance.md).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rig/run_config.h"
#include "run/runner.h"
#include "scenario/scenario.h"
#include "test_utils/run_mexi.h"
#include "test_utils/run_outputs.h"

namespace mexi {
namespace {

namespace fs = std::filesystem;

// a drawn face and a ball: no photograph needed; model tower, so Speak may speak
constexpr char kStartupScenario[] = R"(
name: startup_probe
duration: 0.4
actors:
  - {name: visitor, type: face, texture: "drawn:ada", path: [{t: 0, pos: [1.2, 0.1, 0.47]}]}
  - {name: ball, type: ball, path: [{t: 0, pos: [1.5, -0.5, 0.4]}]}
)";

// the stages of the assembly and the loop's start, in every run
const std::vector<std::string> kRunStages = {
    "output_folder", "servo_calibration", "textures", "scene",       "model_load", "gl_context", "renderer",
    "perception",    "model_tower",       "speech",   "servo_plant", "eyes",       "observers",  "first_tick"};

void ExpectStages(const nlohmann::json& startup, const std::vector<std::string>& names) {
  ASSERT_TRUE(startup.is_object()) << startup;
  const double total = startup.at("total").get<double>();
  EXPECT_GT(total, 0.0);
  double sum = 0.0;
  for (const auto& name : names) {
    ASSERT_TRUE(startup.at("stages").contains(name)) << name << " missing in " << startup;
  }
  for (const auto& [name, seconds] : startup.at("stages").items()) {
    EXPECT_GE(seconds.get<double>(), 0.0) << name;
    sum += seconds.get<double>();
  }
  EXPECT_LE(sum, total + 1e-9) << startup;
}

TEST(StartupTest, SummaryOfTheCommandLineRunHasTheProcessStages) {
  const fs::path dir = testing::FreshDir("mexi_startup", "cli");
  const fs::path scenario = dir / "startup_probe.yaml";
  std::ofstream(scenario) << kStartupScenario;
  const auto r = testing::RunMexi("run " + scenario.string() + " --out " + (dir / "out").string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto summary = testing::ReadJson(dir / "out" / "summary.json");
  std::vector<std::string> names = {"process", "command_line"};
  names.insert(names.end(), kRunStages.begin(), kRunStages.end());
  ExpectStages(summary.at("startup_s"), names);
}

TEST(StartupTest, SummaryOfAnInProcessRunStartsAtRunScenario) {
  const fs::path dir = testing::FreshDir("mexi_startup", "in_process");
  RunOptions options;
  options.out_dir = dir.string();
  options.progress = false;
  const RunResult r = RunScenario(ParseScenario(kStartupScenario, "startup_probe.yaml"), DefaultRunConfig(), options);
  ASSERT_EQ(r.ticks, 10);
  const auto summary = testing::ReadJson(dir / "summary.json");
  ExpectStages(summary.at("startup_s"), kRunStages);
  // no main() of ours marked the process's start: its stages are not made up
  EXPECT_FALSE(summary.at("startup_s").at("stages").contains("process"));
}

}  // namespace
}  // namespace mexi
