// The soak: one simulated hour of visitors, Tux, the toy and noises through the whole
// loop. Memory must stay flat, MuJoCo must not warn, no PWM frame may leave its servo's limits,
// and the loop must still greet the last visitor as it did the first. Label "soak": not in
// every CI run (about 12 minutes here); `ctest --test-dir build -L soak --output-on-failure`.

#include <gtest/gtest.h>

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "test_utils/run_mexi.h"

namespace {

namespace fs = std::filesystem;

constexpr int kMinutes = 60;

// a minute that repeats: a visitor comes up and leaves, Tux crosses, the toy is waved, a bang
std::string HourScenario() {
  std::string visitor, tux, toy, sounds;
  for (int m = 0; m < kMinutes; ++m) {
    const double t = 60.0 * m;
    visitor += fmt::format(
        "      - {{t: {}, pos: [3.0, 1.5, 0.47]}}\n      - {{t: {}, pos: [0.9, 0.1, 0.47]}}\n"
        "      - {{t: {}, pos: [0.9, 0.1, 0.47]}}\n      - {{t: {}, pos: [3.0, 1.5, 0.47]}}\n",
        t, t + 8, t + 20, t + 26);
    tux += fmt::format("      - {{t: {}, pos: [1.6, -3.5, 0.42]}}\n      - {{t: {}, pos: [1.6, 3.5, 0.42]}}\n", t + 28,
                       t + 38);
    toy += fmt::format(
        "      - {{t: {}, pos: [3.0, -2.0, 0.45]}}\n      - {{t: {}, pos: [0.7, 0.3, 0.5]}}\n"
        "      - {{t: {}, pos: [0.7, -0.3, 0.4]}}\n      - {{t: {}, pos: [3.0, -2.0, 0.45]}}\n",
        t + 40, t + 44, t + 50, t + 55);
    sounds += fmt::format("  - {{t: {}, pos: [0.5, 2.0, 0.5], loudness: 4.0, duration: 1.0}}\n", t + 57);
  }
  return fmt::format(
      "name: soak_hour\nduration: {}\nseed: 11\n"
      "actors:\n"
      "  - name: visitor\n    type: face\n    texture: photo:astronaut\n    path:\n{}"
      "  - name: tux\n    type: tux\n    path:\n{}"
      "  - name: toy\n    type: toy\n    path:\n{}"
      "sounds:\n{}"
      "expect:\n"
      "  - {{event: \"behavior.FollowFace.influence >= 1\", name: first_greeting, within: [0, 60]}}\n"
      "  - {{event: \"behavior.FollowFace.influence >= 1\", name: last_greeting, within: [{}, {}]}}\n"
      "  - {{event: \"emotion.joy > 0.5\", name: last_joy, within: [{}, {}]}}\n"
      "  - {{range: drive.communication, min: -1, max: 1}}\n",
      60 * kMinutes, visitor, tux, toy, sounds, 60 * (kMinutes - 1), 60 * kMinutes, 60 * (kMinutes - 1), 60 * kMinutes);
}

TEST(SoakTest, OneSimulatedHourStaysFlatAndHealthy) {
  const fs::path dir = fs::temp_directory_path() / "mexi_soak";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "soak_hour.yaml") << HourScenario();

  const auto r =
      mexi::testing::RunMexi("run " + (dir / "soak_hour.yaml").string() + " --quiet --out " + (dir / "run").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(dir / "run" / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary["ended"], "completed");
  EXPECT_EQ(summary["ticks"], 25 * 60 * kMinutes);
  EXPECT_EQ(summary["mujoco_warnings"], 0);
  EXPECT_EQ(summary["limit_violations"], 0);
  EXPECT_GE(summary["pwm_frames_checked"].get<long>(), 50L * 60 * kMinutes - 2);

  // resident memory after each simulated minute: flat after the first
  const auto& rss = summary["memory_mb"]["resident_each_minute_and_end"];
  ASSERT_GE(rss.size(), static_cast<std::size_t>(kMinutes));
  const double first = rss[0].get<double>(), last = rss[rss.size() - 1].get<double>();
  double highest = 0;
  for (const auto& v : rss) highest = std::max(highest, v.get<double>());
  std::printf(
      "soak: %d ticks in %.0f s wall (%.1fx real time); resident %.1f MB after 1 min, %.1f MB at the end, "
      "highest %.1f MB, peak %.1f MB; %ld PWM frames checked, %d limit violations, %d MuJoCo warnings\n",
      summary["ticks"].get<int>(), summary["wall_s"].get<double>(), summary["realtime_factor"].get<double>(), first,
      last, highest, summary["memory_mb"]["peak"].get<double>(), summary["pwm_frames_checked"].get<long>(),
      summary["limit_violations"].get<int>(), summary["mujoco_warnings"].get<int>());
  // what grows by design is what the run keeps: the in-memory trace columns the expectations and
  // the plot read (~20 doubles a tick) and the utterances' samples; anything beyond them (and a
  // few MB of allocator slack) would be a leak
  const auto& recorded = summary["memory_mb"]["recorded_in_memory"];
  const double kept_mb = recorded["trace"].get<double>() + recorded["speech"].get<double>();
  std::printf("soak: kept in memory by design %.1f MB (trace %.1f, speech %.1f); resident grew %.1f MB\n", kept_mb,
              recorded["trace"].get<double>(), recorded["speech"].get<double>(), last - first);
  EXPECT_GT(recorded["trace"].get<double>(), 5.0) << "an hour's kept trace columns";
  EXPECT_LT(last - first, kept_mb + 8.0) << "memory grows beyond what the run records";
}

}  // namespace
