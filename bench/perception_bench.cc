// Perception micro-benchmarks: segmentation of a 320 x 240 frame, the face search in one
// candidate, Perception::Process on two eyes (rendered-like frames; and a photograph as a
// camera's, with the template or the real images' skin_haar), OpenCV's Haar cascade on one eye
// (the peer), and the face verifier's score of one window and its search nearby.
//   build-perc/bench/mexi_micro_bench --benchmark_filter=Perception

#include <benchmark/benchmark.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "perception/faces/face_verifier.h"
#include "perception/faces/haar_face_detector.h"
#include "perception/perception.h"
#include "perception/faces/ratio_template_finder.h"

namespace mexi {
namespace {

constexpr const char* kAstronaut = "/usr/lib/python3/dist-packages/skimage/data/astronaut.png";

// an eye view like the twin's: textured background, the astronaut's face picture ~0.8 m away,
// the toy and Tux
cv::Mat EyeFrame(int shift_px) {
  cv::Mat img(240, 320, CV_8UC3);
  cv::RNG rng(1);
  rng.fill(img, cv::RNG::UNIFORM, cv::Scalar(70, 90, 80), cv::Scalar(110, 130, 120));
  cv::GaussianBlur(img, img, cv::Size(5, 5), 0);
  cv::circle(img, cv::Point(60 + shift_px, 150), 10, cv::Scalar(50, 190, 25), cv::FILLED);
  cv::circle(img, cv::Point(60 + shift_px, 170), 10, cv::Scalar(205, 25, 205), cv::FILLED);
  cv::ellipse(img, cv::Point(250 + shift_px, 160), cv::Size(21, 35), 0, 0, 360, cv::Scalar(20, 20, 20), cv::FILLED);
  cv::ellipse(img, cv::Point(250 + shift_px, 167), cv::Size(14, 21), 0, 0, 360, cv::Scalar(245, 245, 245), cv::FILLED);
  cv::ellipse(img, cv::Point(250 + shift_px, 139), cv::Size(6, 3), 0, 0, 360, cv::Scalar(0, 220, 240), cv::FILLED);
  const cv::Mat photo = cv::imread(kAstronaut, cv::IMREAD_COLOR);
  if (!photo.empty()) {
    cv::Mat face;
    cv::resize(photo(cv::Rect(180, 62, 90, 104)), face, cv::Size(39, 45), 0, 0, cv::INTER_AREA);
    face.copyTo(img(cv::Rect(140 + shift_px, 40, 39, 45)));
  }
  return img;
}

// the astronaut photograph scaled to 320 x 240, as a camera's frame (empty where it is missing)
cv::Mat PhotoFrame() {
  const cv::Mat photo = cv::imread(kAstronaut, cv::IMREAD_COLOR);
  cv::Mat img;
  if (!photo.empty()) cv::resize(photo, img, cv::Size(320, 240), 0, 0, cv::INTER_AREA);
  return img;
}

// a camera's frame: the photograph's middle 4:3 at 320 x 240 (its face 56 px wide, unsquashed)
cv::Mat CameraFrame() {
  const cv::Mat photo = cv::imread(kAstronaut, cv::IMREAD_COLOR);
  cv::Mat img;
  if (!photo.empty()) cv::resize(photo(cv::Rect(0, 64, 512, 384)), img, cv::Size(320, 240), 0, 0, cv::INTER_AREA);
  return img;
}

void BM_PerceptionSegment320x240(benchmark::State& state) {
  const PerceptionConfig config = DefaultPerceptionConfig();
  const ColorLut lut(config.color_classes);
  ColorSegmenter seg(&lut, config.segmentation);
  const cv::Mat img = EyeFrame(0);
  for (auto _ : state) {
    seg.Segment(img);
    benchmark::DoNotOptimize(seg.regions().data());
  }
  state.counters["regions"] = static_cast<double>(seg.regions().size());
  state.counters["runs"] = static_cast<double>(seg.runs().size());
}
BENCHMARK(BM_PerceptionSegment320x240)->Unit(benchmark::kMicrosecond);

// the astronaut photo scaled to 320 x 240: many more runs and regions than a rendered frame
void BM_PerceptionSegmentPhoto320x240(benchmark::State& state) {
  const cv::Mat img = PhotoFrame();
  if (img.empty()) {
    state.SkipWithError("astronaut.png missing");
    return;
  }
  const PerceptionConfig config = DefaultPerceptionConfig();
  const ColorLut lut(config.color_classes);
  ColorSegmenter seg(&lut, config.segmentation);
  for (auto _ : state) {
    seg.Segment(img);
    benchmark::DoNotOptimize(seg.regions().data());
  }
  state.counters["regions"] = static_cast<double>(seg.regions().size());
  state.counters["runs"] = static_cast<double>(seg.runs().size());
}
BENCHMARK(BM_PerceptionSegmentPhoto320x240)->Unit(benchmark::kMicrosecond);

// cut-out, grey integral image and the multi-scale template scan of one skin candidate
void BM_PerceptionFaceSearchOneCandidate(benchmark::State& state) {
  const PerceptionConfig config = DefaultPerceptionConfig();
  const ColorLut lut(config.color_classes);
  ColorSegmenter seg(&lut, config.segmentation);
  const cv::Mat img = EyeFrame(0);
  seg.Segment(img);
  std::vector<Region> skin;
  for (const auto& r : seg.regions()) {
    if (r.color == config.ClassId("skin")) {
      skin.push_back(r);
      break;
    }
  }
  RatioTemplateFinder faces(config.face);
  std::vector<FaceCandidate> candidates;
  for (auto _ : state) {
    faces.Find(img, skin, config.ClassId("skin"), config.camera.FocalPx(), &candidates);
    benchmark::DoNotOptimize(candidates.data());
  }
  state.counters["accepted"] = !candidates.empty() && candidates[0].verdict == CandidateVerdict::kFace ? 1 : 0;
}
BENCHMARK(BM_PerceptionFaceSearchOneCandidate)->Unit(benchmark::kMicrosecond);

// Arg 0: one eye after the other; 1: the left eye on a helper thread (run.yaml's parallel_eyes)
void BM_PerceptionProcessTwoEyes(benchmark::State& state) {
  const PerceptionConfig config = DefaultPerceptionConfig();
  Perception perception(config, config.camera, PerceptionExecution{state.range(0) != 0});
  const cv::Mat left = EyeFrame(0), right = EyeFrame(-4);
  SoundInput sound;
  sound.sources.push_back({{1.0, 1.0, 0.5}, 0.8, true});
  PerceptFrame frame;
  for (auto _ : state) {
    perception.Process(left, right, sound, SensorPoses{}, &frame);
    benchmark::DoNotOptimize(frame.percepts.data());
  }
  state.counters["percepts"] = static_cast<double>(frame.percepts.size());
}
BENCHMARK(BM_PerceptionProcessTwoEyes)
    ->ArgName("parallel_eyes")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

// a camera's frames: CameraFrame in both eyes (hardware mode's one camera: one look);
// Arg: the face detector, 0 the ratio template (face.detector), 1 skin_haar, 2 skin_hog
void BM_PerceptionCameraTwoEyes(benchmark::State& state) {
  const cv::Mat img = CameraFrame();
  if (img.empty()) {
    state.SkipWithError("astronaut.png missing");
    return;
  }
  PerceptionConfig config = DefaultPerceptionConfig();
  constexpr FaceDetectorKind kKinds[] = {FaceDetectorKind::kRatioTemplate, FaceDetectorKind::kSkinHaar,
                                         FaceDetectorKind::kSkinHog};
  config.face.detector = kKinds[state.range(0)];
  Perception perception(config, config.camera, PerceptionExecution{false});
  PerceptFrame frame;
  for (auto _ : state) {
    perception.Process(img, img, SoundInput{}, SensorPoses{}, &frame);
    benchmark::DoNotOptimize(frame.percepts.data());
  }
  state.counters["percepts"] = static_cast<double>(frame.percepts.size());
}
BENCHMARK(BM_PerceptionCameraTwoEyes)->ArgName("detector")->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

void BM_PerceptionHaarOneEye(benchmark::State& state) {
  HaarFaceDetector haar;
  if (!haar.loaded()) {
    state.SkipWithError("Haar cascade missing");
    return;
  }
  const cv::Mat img = EyeFrame(0);
  std::vector<cv::Rect> faces;
  for (auto _ : state) {
    faces = haar.Detect(img);
    benchmark::DoNotOptimize(faces.data());
  }
  state.counters["faces"] = static_cast<double>(faces.size());
}
BENCHMARK(BM_PerceptionHaarOneEye)->Unit(benchmark::kMicrosecond);

// Arg 0: one window's score; 1: the search nearby (315 windows), on the eye frame's face
void BM_PerceptionFaceVerifier(benchmark::State& state) {
  const std::string path = std::string(MEXI_SOURCE_DIR) + "/" + kFaceVerifierModelRelPath;
  FaceVerifier verifier(LoadFaceVerifierModel(path), path);
  const cv::Mat img = EyeFrame(0);
  const cv::Rect2d window(148, 50, 22, 25);
  cv::Rect2d best;
  double score = 0;
  for (auto _ : state) {
    score = state.range(0) == 0 ? verifier.Score(img, window) : verifier.BestNearby(img, window, &best);
    benchmark::DoNotOptimize(score);
  }
  state.counters["score"] = score;
}
BENCHMARK(BM_PerceptionFaceVerifier)->ArgName("nearby")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace mexi
