#include "evaluation/scene_scores.h"

#include <chrono>
#include <cmath>

#include "common/input_error.h"
#include "perception/faces/haar_face_detector.h"
#include "rig/closed_loop.h"

namespace mexi {

namespace {
using Clock = std::chrono::steady_clock;
}  // namespace

ScenarioScores ScoreScenario(const Scenario& scenario, const RunConfig& config, const std::string& out) {
  ClosedLoop loop(scenario, config, ServoBusOptions{}, ProjectRoot() + "/models/mexi.xml", ProjectRoot() + "/data",
                  out);
  HaarFaceDetector haar;
  if (!haar.loaded()) {
    throw InputError(kDefaultHaarCascadePath, 0, "cannot load the Haar cascade (Debian's opencv-data)");
  }
  const FaceScoreConfig score;
  ScenarioScores s;
  double haar_s = 0;
  s.ticks = static_cast<int>(std::lround(scenario.duration_s * config.tick_rate_hz));
  for (int k = 0; k < s.ticks; ++k) {
    loop.Tick(k);
    const cv::Size size = loop.left_eye().size();
    const auto& actors = loop.scene().actors;
    const auto left = FaceDetections(loop.perception().left().percepts);
    ScoreFaces(actors, loop.truth(), 0, size, left, score, &s.ours);
    ScoreFaces(actors, loop.truth(), 0, size, left, score, &s.ours_left);
    ScoreFaces(actors, loop.truth(), 1, size, FaceDetections(loop.perception().right().percepts), score, &s.ours);
    // the peer on the same left-eye frames
    const auto h0 = Clock::now();
    const std::vector<cv::Rect> faces = haar.Detect(loop.left_eye(), score.haar_min_size_px);
    haar_s += std::chrono::duration<double>(Clock::now() - h0).count();
    std::vector<ImageDetection> haar_dets;
    for (const auto& f : faces) haar_dets.push_back({f, -1});
    ScoreFaces(actors, loop.truth(), 0, size, haar_dets, score, &s.peer);
  }
  s.ms_per_frame = 1000.0 * loop.times().perception_s / std::max(1, s.ticks);
  s.haar_ms = 1000.0 * haar_s / std::max(1, s.ticks);
  return s;
}

bool ScenarioTargetsMet(const ScenarioScores& s) {
  const DetectionCounts& ours = s.ours;
  return ours.expected > 0 && ours.recall() >= 0.95 && ours.precision() >= 0.98 &&
         ours.median_distance_rel_error() <= 0.15 && s.ours_left.recall() >= s.peer.recall() &&
         ours.precision() >= s.peer.precision() && s.haar_ms >= 5.0 * s.ms_per_frame;
}

nlohmann::json ScenarioJson(const std::string& name, const ScenarioScores& s, const std::string& counted) {
  nlohmann::json j;
  j["scenario"] = name;
  j["frames"] = s.ticks;
  j["face"] = {{"recall", s.ours.recall()},
               {"precision", s.ours.precision()},
               {"distance_rel_error", s.ours.median_distance_rel_error()},
               {"expected", s.ours.expected},
               {"hits", s.ours.hits},
               {"detections", s.ours.detections},
               {"recall_left", s.ours_left.recall()},
               {"recall_left_haar_sized", s.ours_left.recall_visible_to_haar()}};
  j["haar"] = {{"recall", s.peer.recall()},
               {"recall_haar_sized", s.peer.recall_visible_to_haar()},
               {"precision", s.peer.precision()},
               {"expected", s.peer.expected},
               {"expected_haar_sized", s.peer.expected_visible_to_haar},
               {"detections", s.peer.detections}};
  j["ms_per_frame"] = s.ms_per_frame;
  j["haar_ms_per_frame"] = s.haar_ms;
  j["speedup_vs_haar"] = s.ms_per_frame > 0 ? s.haar_ms / s.ms_per_frame : 0.0;
  j["counted"] = counted;
  j["targets_met"] = ScenarioTargetsMet(s);
  return j;
}

void PrintScenario(std::FILE* out, const std::string& name, const ScenarioScores& s, const std::string& counted) {
  const int haar_px = FaceScoreConfig{}.haar_min_size_px;
  std::fprintf(out, "%s: %d frames (%s)\n", name.c_str(), s.ticks, counted.c_str());
  std::fprintf(out, "  ours (both eyes): recall %.3f  precision %.3f  distance error %.1f %%  %.2f ms/frame\n",
               s.ours.recall(), s.ours.precision(), 100 * s.ours.median_distance_rel_error(), s.ms_per_frame);
  std::fprintf(out, "  ours (left eye):  recall %.3f  (faces >= %d px: %.3f)\n", s.ours_left.recall(), haar_px,
               s.ours_left.recall_visible_to_haar());
  std::fprintf(out, "  Haar (left eye):  recall %.3f  (faces >= %d px: %.3f)  precision %.3f  %.2f ms/frame\n",
               s.peer.recall(), haar_px, s.peer.recall_visible_to_haar(), s.peer.precision(), s.haar_ms);
  std::fprintf(out, "  targets %s\n", ScenarioTargetsMet(s) ? "met" : "NOT met");
}

}  // namespace mexi
