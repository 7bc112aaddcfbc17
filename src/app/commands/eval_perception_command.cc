// mexi eval-perception SCENARIO [--json] [--check]: runs the scenario's closed loop and measures
// the perception of every frame against the simulator's truth, beside OpenCV's Haar cascade on
// the same frames (docs/perception.md#evaluation).

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <map>
#include <nlohmann/json.hpp>

#include "app/closed_loop.h"
#include "app/commands/command.h"
#include "app/perception_eval.h"
#include "app/photo_eval.h"
#include "app/run_config.h"
#include "common/input_error.h"
#include "perception/blazeface_detector.h"
#include "perception/haar_face_detector.h"
#include "scenario/scenario.h"

namespace mexi::cli {

namespace {
using Clock = std::chrono::steady_clock;

struct EvalArgs {
  std::string scenario, config, out_dir;
  bool json = false, check = false;
  bool faces = false;          // the face protocol instead of a scenario
  int face_stride = 1;         // every n-th face (a reduced protocol)
  std::vector<int> face_list;  // these faces only (instead of the stride)
  FaceSet face_set = FaceSet::kLfw;
  bool no_haar = false;
  bool save_misses = false;
  std::string photos;    // annotated photographs instead (tests/data/photos.yaml's format)
  std::string detector;  // with photos: the face detector (default: the camera_detector)
};

struct HalfSummary {
  double mean = 0, worst = 1, precision = 1, haar_mean = 0, blaze_mean = 0, distance_error = 0;
  int worst_face = -1, below_haar = 0, faces = 0;
  std::vector<double> distance_error_by_distance;  // median, per protocol distance
};

HalfSummary Summarise(const std::vector<const FaceProtocolRow*>& rows) {
  HalfSummary h;
  DetectionCounts all;
  std::vector<DetectionCounts> by_distance;
  for (const FaceProtocolRow* r : rows) {
    by_distance.resize(std::max(by_distance.size(), r->ours_by_distance.size()));
    for (std::size_t d = 0; d < r->ours_by_distance.size(); ++d) {
      const auto& errors = r->ours_by_distance[d].distance_rel_errors;
      by_distance[d].distance_rel_errors.insert(by_distance[d].distance_rel_errors.end(), errors.begin(), errors.end());
    }
    h.mean += r->ours.recall();
    h.haar_mean += r->haar.recall();
    h.blaze_mean += r->blazeface.recall();
    if (r->ours.recall() < h.worst) {
      h.worst = r->ours.recall();
      h.worst_face = r->face;
    }
    h.below_haar += r->ours.recall() < r->haar.recall() ? 1 : 0;
    all.detections += r->ours.detections;
    all.correct += r->ours.correct;
    all.distance_rel_errors.insert(all.distance_rel_errors.end(), r->ours.distance_rel_errors.begin(),
                                   r->ours.distance_rel_errors.end());
  }
  h.faces = static_cast<int>(rows.size());
  if (h.faces > 0) {
    h.mean /= h.faces;
    h.haar_mean /= h.faces;
    h.blaze_mean /= h.faces;
  }
  h.precision = all.precision();
  h.distance_error = all.median_distance_rel_error();
  for (const DetectionCounts& d : by_distance) h.distance_error_by_distance.push_back(d.median_distance_rel_error());
  return h;
}

nlohmann::json HalfJson(const HalfSummary& h) {
  return {{"faces", h.faces},
          {"mean_recall", h.mean},
          {"worst_recall", h.worst},
          {"worst_face", h.worst_face},
          {"precision", h.precision},
          {"haar_mean_recall", h.haar_mean},
          {"blazeface_mean_recall", h.blaze_mean},
          {"faces_below_haar", h.below_haar},
          {"median_distance_rel_error", h.distance_error},
          {"median_distance_rel_error_by_distance", h.distance_error_by_distance}};
}

// the face protocol's targets (issue 13): per face >= 0.90, mean >= 0.98, precision >= 0.99,
// no face below Haar; the distance (issue 14) within 15 % median
bool TargetsMet(const HalfSummary& h) {
  return h.faces > 0 && h.worst >= 0.90 && h.mean >= 0.98 && h.precision >= 0.99 && h.below_haar == 0 &&
         h.distance_error <= 0.15;
}

void PrintHalf(const char* label, const HalfSummary& h) {
  std::printf(
      "  %-10s %3d faces  mean %.3f  worst %.3f (face %d)  precision %.4f  Haar mean %.3f  "
      "BlazeFace mean %.3f  below Haar %d  distance error %.1f %%\n",
      label, h.faces, h.mean, h.worst, h.worst_face, h.precision, h.haar_mean, h.blaze_mean, h.below_haar,
      100 * h.distance_error);
  std::string by_d;
  for (double e : h.distance_error_by_distance) by_d += fmt::format(" {:.1f}", 100 * e);
  std::printf("  %-10s distance error by distance (%%):%s\n", "", by_d.c_str());
}

// the protocol's faces ranked worst first: the first `n`
std::vector<const FaceProtocolRow*> WorstFaces(const FaceProtocolResult& r, std::size_t n) {
  std::vector<const FaceProtocolRow*> worst;
  for (const auto& row : r.rows) worst.push_back(&row);
  std::sort(worst.begin(), worst.end(), [](const FaceProtocolRow* x, const FaceProtocolRow* y) {
    return x->ours.recall() != y->ours.recall() ? x->ours.recall() < y->ours.recall() : x->face < y->face;
  });
  worst.resize(std::min(n, worst.size()));
  return worst;
}

nlohmann::json FaceRowJson(const FaceProtocolRow& row, const FaceProtocolOptions& o) {
  nlohmann::json f = {{"face", row.face},
                      {"tuned", row.tuned},
                      {"recall", row.ours.recall()},
                      {"haar_recall", row.haar.recall()},
                      {"blazeface_recall", row.blazeface.recall()},
                      {"expected", row.ours.expected},
                      {"detections", row.ours.detections},
                      {"correct", row.ours.correct}};
  const char* names[2][2] = {{"centred_standing", "centred_walking"}, {"border_standing", "border_walking"}};
  for (int p = 0; p < 2; ++p) {
    for (int m = 0; m < 2; ++m) f[names[p][m]] = row.ours_by[p][m].recall();
  }
  for (std::size_t d = 0; d < row.ours_by_distance.size(); ++d) {
    f["by_distance"].push_back({{"distance_m", o.distances_m[d]}, {"recall", row.ours_by_distance[d].recall()}});
  }
  return f;
}

// the three halves: tuned, held out, all
struct FaceHalves {
  HalfSummary tuned, held, all;
  // every half that has faces (dlib's set has no tuned half)
  bool met() const {
    return all.faces > 0 && (tuned.faces == 0 || TargetsMet(tuned)) && (held.faces == 0 || TargetsMet(held));
  }
};

FaceHalves SummariseHalves(const FaceProtocolResult& r) {
  std::vector<const FaceProtocolRow*> tuned, held, all;
  for (const auto& row : r.rows) {
    all.push_back(&row);
    (row.tuned ? tuned : held).push_back(&row);
  }
  return {Summarise(tuned), Summarise(held), Summarise(all)};
}

nlohmann::json FaceProtocolJson(const FaceProtocolResult& r, const FaceProtocolOptions& o, const FaceHalves& h) {
  nlohmann::json j;
  j["frames"] = r.frames;
  j["wall_s"] = r.wall_s;
  j["ours_ms_per_tick"] = r.ours_ms;
  j["haar_ms_per_image"] = r.haar_ms;
  j["blazeface_ms_per_image"] = r.blazeface ? nlohmann::json(r.blazeface_ms) : nlohmann::json(nullptr);
  if (!r.blazeface) j["blazeface_note"] = std::string("skipped: no model at ") + kBlazeFaceModelRelPath;
  j["tuned"] = HalfJson(h.tuned);
  j["held_out"] = HalfJson(h.held);
  j["all"] = HalfJson(h.all);
  for (const auto* w : WorstFaces(r, 5)) j["worst_five"].push_back({{"face", w->face}, {"recall", w->ours.recall()}});
  for (const auto& row : r.rows) j["faces"].push_back(FaceRowJson(row, o));
  j["targets_met"] = h.met();
  return j;
}

void PrintFaceProtocol(const FaceProtocolResult& r, const FaceHalves& h) {
  std::printf(
      "face protocol: %zu faces, %d ticks (2 eye images each), %.1f s wall; ours %.2f ms/tick, "
      "Haar %.2f ms/image, BlazeFace %.2f ms/image%s\n",
      r.rows.size(), r.frames, r.wall_s, r.ours_ms, r.haar_ms, r.blazeface_ms,
      r.blazeface ? "" : " (skipped: no model; tools/setup.sh fetches it)");
  for (const auto& row : r.rows) {
    std::string by_d;
    for (const auto& d : row.ours_by_distance) by_d += fmt::format(" {:.2f}", d.recall());
    std::printf(
        "    face %3d %s recall %.3f  Haar %.3f  BlazeFace %.3f  (c/s %.2f c/w %.2f b/s %.2f b/w %.2f; by "
        "distance%s)  precision %.3f\n",
        row.face, row.tuned ? "T" : "H", row.ours.recall(), row.haar.recall(), row.blazeface.recall(),
        row.ours_by[0][0].recall(), row.ours_by[0][1].recall(), row.ours_by[1][0].recall(), row.ours_by[1][1].recall(),
        by_d.c_str(), row.ours.precision());
  }
  PrintHalf("tuned", h.tuned);
  PrintHalf("held-out", h.held);
  PrintHalf("all", h.all);
  std::printf("  worst five:");
  for (const auto* w : WorstFaces(r, 5)) std::printf(" %d (%.3f)", w->face, w->ours.recall());
  std::printf("\n  targets %s\n", h.met() ? "met" : "NOT met");
}

int EvaluateFaces(const EvalArgs& a) {
  const RunConfig config = a.config.empty() ? DefaultRunConfig() : LoadRunConfig(a.config);
  const std::string out = a.out_dir.empty() ? "out/face_protocol" : a.out_dir;
  FaceProtocolOptions o;
  o.face_set = a.face_set;
  o.faces = a.face_list;
  const int count = FaceCount(a.face_set);
  for (int f : o.faces) {
    if (f >= count) throw InputError("--face", 0, fmt::format("face {} is not in the set (0-{})", f, count - 1));
  }
  if (o.faces.empty()) {
    for (int f = 0; f < count; f += std::max(1, a.face_stride)) o.faces.push_back(f);
  }
  // dlib's chips come from another package than the LFW crops: say which
  const std::string last_chip = fmt::format("{}/data/faces/dlib_{:02d}.png", ProjectRoot(), kDlibFaceCount - 1);
  if (a.face_set == FaceSet::kDlib && !std::filesystem::exists(last_chip)) {
    throw InputError(last_chip, 0, "dlib's face chips are not extracted: install libdlib19.1 and run tools/setup.sh");
  }
  o.save_misses = a.save_misses;
  o.haar = !a.no_haar;
  o.blazeface_model = ProjectRoot() + "/" + kBlazeFaceModelRelPath;
  const FaceProtocolResult r =
      RunFaceProtocol(o, config, ProjectRoot() + "/models/mexi.xml", ProjectRoot() + "/data", out);
  const FaceHalves h = SummariseHalves(r);
  if (a.json) {
    std::printf("%s\n", FaceProtocolJson(r, o, h).dump(2).c_str());
  } else {
    PrintFaceProtocol(r, h);
  }
  return a.check && !h.met() ? kExitFailed : kExitOk;
}

// one scenario's face scores: ours on both eyes and the left one, Haar on the left eye
struct ScenarioScores {
  DetectionCounts ours, ours_left, peer;
  int ticks = 0;
  double ms_per_frame = 0, haar_ms = 0;
};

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

// the targets of issue 3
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

void PrintScenario(const std::string& name, const ScenarioScores& s, const std::string& counted) {
  const int haar_px = FaceScoreConfig{}.haar_min_size_px;
  std::printf("%s: %d frames (%s)\n", name.c_str(), s.ticks, counted.c_str());
  std::printf("  ours (both eyes): recall %.3f  precision %.3f  distance error %.1f %%  %.2f ms/frame\n",
              s.ours.recall(), s.ours.precision(), 100 * s.ours.median_distance_rel_error(), s.ms_per_frame);
  std::printf("  ours (left eye):  recall %.3f  (faces >= %d px: %.3f)\n", s.ours_left.recall(), haar_px,
              s.ours_left.recall_visible_to_haar());
  std::printf("  Haar (left eye):  recall %.3f  (faces >= %d px: %.3f)  precision %.3f  %.2f ms/frame\n",
              s.peer.recall(), haar_px, s.peer.recall_visible_to_haar(), s.peer.precision(), s.haar_ms);
  std::printf("  targets %s\n", ScenarioTargetsMet(s) ? "met" : "NOT met");
}

// the photographs through the real images' detector (or the one named), as `mexi perceive` runs it
int EvaluateAnnotatedPhotos(const EvalArgs& a) {
  const RunConfig run = a.config.empty() ? DefaultRunConfig() : LoadRunConfig(a.config);
  PerceptionConfig config = ForCameraImages(LoadPerceptionConfig(run.perception_config));
  if (!a.detector.empty()) config.face.detector = *FaceDetectorKindNamed(a.detector);
  const std::vector<AnnotatedPhoto> photos = LoadAnnotatedPhotos(a.photos);
  const PhotoEvalResult r = EvaluatePhotos(photos, config);
  if (a.json) {
    std::printf("%s\n", PhotoEvalJson(r, config).dump(2).c_str());
  } else {
    PrintPhotoEval(r, config);
  }
  return a.check && !r.TargetsMet() ? kExitFailed : kExitOk;
}

int Evaluate(const EvalArgs& a) {
  if (!a.photos.empty()) return EvaluateAnnotatedPhotos(a);
  if (a.faces) return EvaluateFaces(a);
  if (a.scenario.empty()) throw InputError("eval-perception", 0, "give a scenario file, --faces or --photos FILE");
  const Scenario scenario = LoadScenario(a.scenario);
  const RunConfig config = a.config.empty() ? DefaultRunConfig() : LoadRunConfig(a.config);
  const std::string out =
      a.out_dir.empty() ? (std::filesystem::path("out") / scenario.name / "eval").string() : a.out_dir;
  std::filesystem::create_directories(out);
  const ScenarioScores s = ScoreScenario(scenario, config, out);
  const FaceScoreConfig score;
  const std::string counted = fmt::format("faces {}-{} m away, unoccluded, wholly in the eye image",
                                          score.min_distance_m, score.max_distance_m);
  if (a.json) {
    std::printf("%s\n", ScenarioJson(scenario.name, s, counted).dump(2).c_str());
  } else {
    PrintScenario(scenario.name, s, counted);
  }
  return a.check && !ScenarioTargetsMet(s) ? kExitFailed : kExitOk;
}
}  // namespace

Command AddEvalPerceptionCommand(CLI::App& mexi) {
  auto args = std::make_shared<EvalArgs>();
  auto* c =
      mexi.add_subcommand("eval-perception", "measure perception against ground truth and OpenCV's Haar detector");
  c->add_option("scenario", args->scenario, "scenario file (not with --faces)");
  c->add_flag("--faces", args->faces,
              "the face protocol: every LFW face at 0.5-2.0 m, centred and at the border, "
              "standing and walking (docs/perception.md#the-face-protocol)");
  c->add_option("--face-stride", args->face_stride, "with --faces: every n-th face only (a reduced protocol)")
      ->check(CLI::Range(1, kLfwFaceCount));
  c->add_option("--face", args->face_list, "with --faces: this face only (repeatable)")
      ->check(CLI::Range(0, kLfwFaceCount - 1));
  c->add_option("--face-set", args->face_set,
                "with --faces: lfw (python3-skimage's 100 LFW crops, 0-49 tuned on) or dlib (libdlib19.1's 55 "
                "colour face chips, none tuned on)")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, FaceSet>{{"lfw", FaceSet::kLfw}, {"dlib", FaceSet::kDlib}}, CLI::ignore_case));
  c->add_flag("--no-haar", args->no_haar, "with --faces: leave the Haar peer out");
  c->add_flag("--save-misses", args->save_misses,
              "with --faces: write every eye image where a face was missed, with the debug overlay, "
              "into the face's folder under --out");
  c->add_option("--photos", args->photos,
                "annotated photographs instead (a file in tests/data/photos.yaml's format): faces >= 40 px found, "
                "false faces and objects, with the real images' detector as mexi perceive runs it");
  c->add_option("--detector", args->detector, "with --photos: skin_hog, skin_haar, ratio_template or blazeface")
      ->check(CLI::IsMember({"skin_hog", "skin_haar", "ratio_template", "blazeface"}));
  c->add_option("--config", args->config, "run settings (YAML)");
  c->add_option("--out", args->out_dir, "folder for the scene files (default out/<scenario>/eval)");
  c->add_flag("--json", args->json, "print one JSON object");
  c->add_flag("--check", args->check, "exit 1 when the targets of docs/perception.md are not met");
  return {c, [args] { return Evaluate(*args); }};
}

}  // namespace mexi::cli
