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

#include "rig/closed_loop.h"
#include "cli/commands/command.h"
#include "evaluation/face_protocol_summary.h"
#include "evaluation/perception_eval.h"
#include "evaluation/scene_scores.h"
#include "evaluation/photo_eval.h"
#include "rig/run_config.h"
#include "common/input_error.h"
#include "perception/faces/blazeface_detector.h"
#include "perception/faces/face_finder_registry.h"
#include "scenario/scenario.h"

namespace mexi::cli {

namespace {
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
    PrintFaceProtocol(stdout, r, h);
  }
  return a.check && !h.met() ? kExitFailed : kExitOk;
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
    PrintScenario(stdout, scenario.name, s, counted);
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
      ->check(CLI::IsMember(FaceFinderNames()));
  c->add_option("--config", args->config, "run settings (YAML)");
  c->add_option("--out", args->out_dir, "folder for the scene files (default out/<scenario>/eval)");
  c->add_flag("--json", args->json, "print one JSON object");
  c->add_flag("--check", args->check, "exit 1 when the targets of docs/perception.md are not met");
  return {c, [args] { return Evaluate(*args); }};
}

}  // namespace mexi::cli
