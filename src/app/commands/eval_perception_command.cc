// mexi eval-perception SCENARIO [--json] [--check]: runs the scenario's closed loop and measures
// the perception of every frame against the simulator's truth, beside OpenCV's Haar cascade on
// the same frames (docs/perception.md#evaluation).

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/closed_loop.h"
#include "app/commands/command.h"
#include "app/perception_eval.h"
#include "app/run_config.h"
#include "common/input_error.h"
#include "perception/haar_face_detector.h"
#include "scenario/scenario.h"

namespace mexi::cli {

namespace {
using Clock = std::chrono::steady_clock;

struct EvalArgs {
  std::string scenario, config, out_dir;
  bool json = false, check = false;
};

int Evaluate(const EvalArgs& a) {
  const Scenario scenario = LoadScenario(a.scenario);
  const RunConfig config = a.config.empty() ? DefaultRunConfig() : LoadRunConfig(a.config);
  const std::string out = a.out_dir.empty() ? (std::filesystem::path("out") / scenario.name / "eval").string() : a.out_dir;
  std::filesystem::create_directories(out);
  ServoBusOptions bus;
  ClosedLoop loop(scenario, config, bus, ProjectRoot() + "/models/mexi.xml", ProjectRoot() + "/data", out);
  HaarFaceDetector haar;
  if (!haar.loaded()) throw InputError(kDefaultHaarCascadePath, 0, "cannot load the Haar cascade (Debian's opencv-data)");

  const FaceScoreConfig score;
  DetectionCounts ours, ours_left, peer;
  double haar_s = 0;
  const int ticks = static_cast<int>(std::lround(scenario.duration_s * config.tick_rate_hz));
  for (int k = 0; k < ticks; ++k) {
    loop.Tick(k);
    const cv::Size size = loop.left_eye().size();
    const auto left = FaceDetections(loop.perception().left().percepts);
    ScoreFaces(loop.scene().actors, loop.truth(), 0, size, left, score, &ours);
    ScoreFaces(loop.scene().actors, loop.truth(), 0, size, left, score, &ours_left);
    ScoreFaces(loop.scene().actors, loop.truth(), 1, size, FaceDetections(loop.perception().right().percepts), score, &ours);
    // the peer on the same left-eye frames
    const auto h0 = Clock::now();
    const std::vector<cv::Rect> faces = haar.Detect(loop.left_eye(), score.haar_min_size_px);
    haar_s += std::chrono::duration<double>(Clock::now() - h0).count();
    std::vector<ImageDetection> haar_dets;
    for (const auto& f : faces) haar_dets.push_back({f, -1});
    ScoreFaces(loop.scene().actors, loop.truth(), 0, size, haar_dets, score, &peer);
  }
  const double ms_per_frame = 1000.0 * loop.times().perception_s / std::max(1, ticks);
  const double haar_ms = 1000.0 * haar_s / std::max(1, ticks);

  nlohmann::json j;
  j["scenario"] = scenario.name;
  j["frames"] = ticks;
  j["face"] = {{"recall", ours.recall()},
               {"precision", ours.precision()},
               {"distance_rel_error", ours.median_distance_rel_error()},
               {"expected", ours.expected},
               {"hits", ours.hits},
               {"detections", ours.detections},
               {"recall_left", ours_left.recall()},
               {"recall_left_haar_sized", ours_left.recall_visible_to_haar()}};
  j["haar"] = {{"recall", peer.recall()},
               {"recall_haar_sized", peer.recall_visible_to_haar()},
               {"precision", peer.precision()},
               {"expected", peer.expected},
               {"expected_haar_sized", peer.expected_visible_to_haar},
               {"detections", peer.detections}};
  j["ms_per_frame"] = ms_per_frame;
  j["haar_ms_per_frame"] = haar_ms;
  j["speedup_vs_haar"] = ms_per_frame > 0 ? haar_ms / ms_per_frame : 0.0;
  j["counted"] = fmt::format("faces {}-{} m away, unoccluded, wholly in the eye image", score.min_distance_m,
                             score.max_distance_m);
  // the targets of issue 3
  const bool met = ours.expected > 0 && ours.recall() >= 0.95 && ours.precision() >= 0.98 &&
                   ours.median_distance_rel_error() <= 0.15 && ours_left.recall() >= peer.recall() &&
                   ours.precision() >= peer.precision() && haar_ms >= 5.0 * ms_per_frame;
  j["targets_met"] = met;

  if (a.json) {
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("%s: %d frames (%s)\n", scenario.name.c_str(), ticks, j["counted"].get<std::string>().c_str());
    std::printf("  ours (both eyes): recall %.3f  precision %.3f  distance error %.1f %%  %.2f ms/frame\n", ours.recall(),
                ours.precision(), 100 * ours.median_distance_rel_error(), ms_per_frame);
    std::printf("  ours (left eye):  recall %.3f  (faces >= %d px: %.3f)\n", ours_left.recall(), score.haar_min_size_px,
                ours_left.recall_visible_to_haar());
    std::printf("  Haar (left eye):  recall %.3f  (faces >= %d px: %.3f)  precision %.3f  %.2f ms/frame\n",
                peer.recall(), score.haar_min_size_px, peer.recall_visible_to_haar(), peer.precision(), haar_ms);
    std::printf("  targets %s\n", met ? "met" : "NOT met");
  }
  return a.check && !met ? kExitFailed : kExitOk;
}
}  // namespace

Command AddEvalPerceptionCommand(CLI::App& mexi) {
  auto args = std::make_shared<EvalArgs>();
  auto* c = mexi.add_subcommand("eval-perception", "measure perception against ground truth and OpenCV's Haar detector");
  c->add_option("scenario", args->scenario, "scenario file")->required();
  c->add_option("--config", args->config, "run settings (YAML)");
  c->add_option("--out", args->out_dir, "folder for the scene files (default out/<scenario>/eval)");
  c->add_flag("--json", args->json, "print one JSON object");
  c->add_flag("--check", args->check, "exit 1 when the targets of docs/perception.md are not met");
  return {c, [args] { return Evaluate(*args); }};
}

}  // namespace mexi::cli
