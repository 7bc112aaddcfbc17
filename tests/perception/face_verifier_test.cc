#include "perception/faces/face_verifier.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/input_error.h"
#include "perception/perception.h"
#include "perception/test_util.h"

namespace mexi {
namespace {

const std::string kModel = test::SourcePath(kFaceVerifierModelRelPath);

PerceptionConfig WithVerifier(bool on) {
  PerceptionConfig c = LoadPerceptionConfig(test::SourcePath("config/perception.yaml"));
  c.face.verifier.model = on ? kModel : "";
  return c;
}

// the faces perception reports on one picture
std::vector<Percept> Faces(const PerceptionConfig& config, const cv::Mat& bgr, EyeResult* r) {
  Perception perception(config, CameraIntrinsics{bgr.cols, bgr.rows, 60.0});
  perception.ProcessEye(bgr, Eye::kLeft, r);
  std::vector<Percept> faces;
  for (const Percept& p : r->percepts) {
    if (p.type == PerceptType::kFace) faces.push_back(p);
  }
  return faces;
}

cv::Rect2d WindowOf(const EyeResult& r) {
  for (const FaceCandidate& c : r.face_candidates) {
    if (c.verdict == CandidateVerdict::kFace) {
      return {c.match.x_px, c.match.y_px, c.match.width_px(), c.match.height_px()};
    }
  }
  return {};
}

std::string WriteModel(const std::string& text) {
  const std::string path = ::testing::TempDir() + "/verifier_model.yaml";
  std::ofstream(path) << text;
  return path;
}

TEST(FaceVerifierTest, TheShippedModelFitsTheHogItDescribes) {
  const FaceVerifierModel m = LoadFaceVerifierModel(kModel);
  EXPECT_EQ(m.size_px, 32);
  EXPECT_EQ(m.weights.size(), 324u);  // 3 x 3 blocks of 2 x 2 cells of 9 bins
  EXPECT_NO_THROW(FaceVerifier(m, kModel));
}

TEST(FaceVerifierTest, ABadModelIsAnInputErrorNamingTheFileAndLine) {
  const std::string head =
      "side_fraction: 1.2\ncentre_y: 0.55\nsize_px: 32\nblock_px: 16\nstride_px: 8\ncell_px: 8\nbins: 9\n";
  try {
    LoadFaceVerifierModel(WriteModel(head + "bias: 0\nweights: [1, x]\n"));
    FAIL() << "a weight that is no number loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 9);
    EXPECT_NE(e.message().find("weights"), std::string::npos) << e.message();
  }
  try {
    LoadFaceVerifierModel(WriteModel(head + "weights: [1]\n"));
    FAIL() << "a model without a bias loaded";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("bias"), std::string::npos) << e.message();
  }
  const std::string path = WriteModel(head + "bias: 0\nweights: [1, 2, 3]\n");
  try {
    FaceVerifier(LoadFaceVerifierModel(path), path);
    FAIL() << "3 weights for 324 features";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(e.message().find("3 weights for 324 HOG features"), std::string::npos) << e.message();
  }
  EXPECT_THROW(LoadFaceVerifierModel(test::SourcePath("no/such/model.yaml")), InputError);
}

TEST(FaceVerifierTest, AModelsKeysAreAllRequiredButItsProvenance) {
  const std::string head =
      "side_fraction: 1.2\ncentre_y: 0.55\nsize_px: 32\nblock_px: 16\nstride_px: 8\ncell_px: 8\nbins: 9\n";
  const FaceVerifierModel m = LoadFaceVerifierModel(WriteModel(head + "bias: -2.5\nweights: [1, 2]\ntrained_on: x\n"));
  EXPECT_EQ(m.bias, -2.5);
  EXPECT_EQ(m.weights.size(), 2u);
  EXPECT_EQ(m.cell_px, 8);
  try {
    LoadFaceVerifierModel(WriteModel(head + "bias: 0\nweights: [1]\nwhen: now\n"));
    FAIL() << "an unknown key loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 10);
    EXPECT_EQ(e.message(),
              "face verifier: unknown field 'when' (expected one of: side_fraction, centre_y, size_px, block_px, "
              "stride_px, cell_px, bins, bias, weights, trained_on)");
  }
  try {
    LoadFaceVerifierModel(WriteModel("centre_y: 0.55\n"));
    FAIL() << "a model without side_fraction loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "face verifier: missing field 'side_fraction'");
  }
}

// dlib's chips 22-54 were not trained on (tools/train_face_verifier.py): on each, the template's
// window scores as a face, and a window moved down onto mouth and chin does not, and is moved back
TEST(FaceVerifierTest, HeldOutFacesScoreAsFacesAndAWindowOnTheChinMovesBackOntoTheFace) {
  FaceVerifier verifier(LoadFaceVerifierModel(kModel), kModel);
  const FaceVerifierConfig settings;
  int chips = 0, faces = 0, verified = 0, chin_refused = 0, moved_back = 0;
  for (int i = 22; i <= 54; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "data/faces/dlib_%02d.png", i);
    const cv::Mat chip = cv::imread(test::SourcePath(name), cv::IMREAD_COLOR);
    ASSERT_FALSE(chip.empty()) << name;
    ++chips;
    EyeResult r;
    if (Faces(WithVerifier(false), chip, &r).empty()) continue;
    ++faces;
    const cv::Rect2d window = WindowOf(r);
    verified += verifier.Score(chip, window) >= settings.min_score;
    const cv::Rect2d on_chin(window.x, window.y + 0.5 * window.width, window.width, window.height);
    chin_refused += verifier.Score(chip, on_chin) < settings.min_score;
    cv::Rect2d best;
    const double score = verifier.BestNearby(chip, on_chin, &best);
    const double off_px = std::hypot(best.x - window.x, best.y - window.y);
    moved_back += score >= settings.relocate_min_score && off_px <= 0.25 * window.width;
  }
  std::printf("%d held-out chips, %d faces the template finds: %d verified; on the chin %d refused, %d moved back\n",
              chips, faces, verified, chin_refused, moved_back);
  EXPECT_GE(verified, faces - 3);
  EXPECT_GE(chin_refused, faces - 3);
  EXPECT_GE(moved_back, faces - 6);
}

// the LFW subset's non-faces 150-199, printed as the scenes print a grey picture: the verifier
// takes away what the template took there, and keeps the held-out LFW faces 50-99
TEST(FaceVerifierTest, OnHeldOutLfwPicturesItRemovesNonFacesAndKeepsFaces) {
  const auto tinted = [](int i, const char* kind) {
    char name[64];
    std::snprintf(name, sizeof name, "data/lfw/%s_%03d.png", kind, i);
    const cv::Mat grey = cv::imread(test::SourcePath(name), cv::IMREAD_GRAYSCALE);
    cv::Mat f, bgr;
    grey.convertTo(f, CV_32F, 1.0 / 255.0);
    const cv::Mat channels[] = {f * (140.0 * 1.2), f * (172.0 * 1.2), f * (224.0 * 1.2)};
    cv::merge(channels, 3, bgr);
    bgr.convertTo(bgr, CV_8UC3);
    cv::resize(bgr, bgr, cv::Size(200, 200), 0, 0, cv::INTER_CUBIC);
    return bgr;
  };
  int non_faces[2] = {0, 0}, faces[2] = {0, 0};
  for (const bool on : {false, true}) {
    for (int i = 150; i < 200; ++i) {
      EyeResult r;
      non_faces[on] += !Faces(WithVerifier(on), tinted(i, "nonface"), &r).empty();
    }
    for (int i = 50; i < 100; ++i) {
      EyeResult r;
      faces[on] += !Faces(WithVerifier(on), tinted(i, "face"), &r).empty();
    }
  }
  std::printf("non-faces with a face: %d without the verifier, %d with; faces found %d and %d of 50\n", non_faces[0],
              non_faces[1], faces[0], faces[1]);
  EXPECT_GT(non_faces[0], 0) << "the template takes none: the case shows nothing";
  EXPECT_EQ(non_faces[1], 0);
  EXPECT_GE(faces[1], faces[0] - 3);
}

}  // namespace
}  // namespace mexi
