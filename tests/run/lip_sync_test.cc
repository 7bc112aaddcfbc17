// Sound and mouth in step (docs/speech-and-viewer.md, "Action Control: sound and mouth in
// step"): the Speak behaviour starts an utterance and votes the mouth in the same tick, so the
// commanded lower lip moves in the tick the sound starts, the servo's pulse follows in the next
// PWM frame, and the lip's drop follows the loudness of the audio written to speech.wav.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "rig/run_config.h"
#include "run/runner.h"
#include "scenario/scenario.h"
#include "speech/lip_sync.h"
#include "speech/speech_config.h"

namespace mexi {
namespace {

namespace fs = std::filesystem;

// a face steps in front at 0.44 s: FollowFace wins, Speak greets it (the mouth is still before)
constexpr char kGreeting[] = R"(
duration: 3
actors:
  - name: visitor
    type: face
    texture: "drawn:bob"
    path: [{t: 0, pos: [0.8, 2.5, 0.47]}, {t: 0.4, pos: [0.8, 2.5, 0.47]}, {t: 0.44, pos: [0.8, 0.0, 0.47]}]
)";

GTEST_TEST(LipSync, TheMouthMovesInTheTickTheSoundStartsAndFollowsItsLoudness) {
  const fs::path dir = fs::temp_directory_path() / "mexi_lip_sync";
  fs::remove_all(dir);
  RunOptions options;
  options.out_dir = dir.string();
  options.progress = false;
  const RunResult r = RunScenario(ParseScenario(kGreeting, "greeting.yaml"), DefaultRunConfig(), options);
  ASSERT_EQ(r.ticks, 75);
  std::ifstream summary_file(dir / "summary.json");
  const auto summary = nlohmann::json::parse(summary_file);
  ASSERT_GE(summary["said"].size(), 1u);
  EXPECT_EQ(summary["said"][0]["trigger"], "greet_face");

  const auto trace = testing::ReadTraceColumns((dir / "trace.csv").string());
  const EnvelopeParams mouth = LoadSpeechConfig(MEXI_SOURCE_DIR "/config/speech.yaml").envelope;
  const testing::LipSync ls = testing::AnalyzeLipSync(trace, (dir / "speech.wav").string(), mouth);
  ASSERT_GE(ls.sound_tick, 2) << "the greeting follows FollowFace's win, seen a tick later";
  EXPECT_NEAR(trace.at("t")[ls.sound_tick], summary["said"][0]["t"].get<double>(), 1e-9);
  const auto& target = trace.at("servo.mouth_lower_left.target");
  const auto& pulse = trace.at("servo.mouth_lower_left.pulse_us");
  // quiet before, moving in the sound's first tick: the first mouth frame is in that tick's Write
  EXPECT_DOUBLE_EQ(target[ls.sound_tick - 1], target[ls.sound_tick - 2]);
  EXPECT_EQ(ls.first_move_tick, ls.sound_tick);
  EXPECT_GT(ls.first_drop_rad, 0.005) << "the lower corner drops with the first tick's audio";
  EXPECT_GT(trace.at("speech.opening")[ls.sound_tick], 0.0);
  // the pulse (read at the start of a tick) shows that Write from the next tick on
  EXPECT_DOUBLE_EQ(pulse[ls.sound_tick], pulse[ls.sound_tick - 1]);
  EXPECT_NE(pulse[ls.sound_tick + 1], pulse[ls.sound_tick]);
  // the drop follows the audio's loudness tick by tick, best without a shift (0.92 at lag 0,
  // 0.63 at +1, 0.11 at -1 when written)
  const double c0 = ls.correlation(0);
  std::printf("lip sync (sim): sound and mouth at tick %d, %zu ticks, correlation %.3f (lag -1: %.3f, +1: %.3f)\n",
              ls.sound_tick, ls.loudness.size(), c0, ls.correlation(-1), ls.correlation(1));
  EXPECT_GT(ls.loudness.size(), 10u);
  EXPECT_GT(c0, 0.8);
  EXPECT_GT(c0, ls.correlation(1)) << "the mouth lags the sound";
  EXPECT_GT(c0, ls.correlation(-1)) << "the mouth leads the sound";
}

}  // namespace
}  // namespace mexi
