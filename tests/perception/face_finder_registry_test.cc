#include "perception/faces/face_finder_registry.h"

#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "common/input_error.h"
#include "perception/faces/blazeface_detector.h"
#include "perception/color_segmenter.h"
#include "perception/faces/face_finder.h"
#include "perception/perception_config.h"
#include "perception/test_util.h"

namespace mexi {
namespace {

// the names face.detector takes, in the order the config's message gives them
constexpr const char* kDetectorNames[] = {"ratio_template", "skin_haar", "skin_hog", "blazeface"};

TEST(FaceFinderRegistryTest, KnowsEachDetectorByName) {
  ASSERT_EQ(FaceFinderRegistry().size(), std::size(kDetectorNames));
  for (const char* name : kDetectorNames) {
    const FaceFinderRegistration* f = FindFaceFinder(name);
    ASSERT_NE(f, nullptr) << name;
    EXPECT_EQ(f->name, name);
    EXPECT_EQ(FindFaceFinder(f->kind), f) << name;
    EXPECT_EQ(Name(f->kind), name);
    EXPECT_EQ(FaceDetectorKindNamed(name), f->kind);
  }
  EXPECT_EQ(FaceFinderNames(), std::vector<std::string>(std::begin(kDetectorNames), std::end(kDetectorNames)));
}

TEST(FaceFinderRegistryTest, AnUnknownNameIsRefusedNamingTheDetectors) {
  EXPECT_EQ(FindFaceFinder("haar"), nullptr);
  EXPECT_FALSE(FaceDetectorKindNamed("yunet").has_value());
  for (const std::string key : {"detector", "camera_detector"}) {
    try {
      ParsePerceptionConfig("face:\n  " + key + ": yunet\n", "p.yaml");
      ADD_FAILURE() << key << ": no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "p.yaml");
      EXPECT_EQ(e.line(), 2);
      EXPECT_EQ(e.message(), key + " must be 'ratio_template', 'skin_haar', 'skin_hog' or 'blazeface'");
    }
  }
}

// each factory makes its detector from the shipped config; on a skin-coloured disc (no face)
// every finder looks and finds none, the skin searches with one candidate for the disc's region
TEST(FaceFinderRegistryTest, EachFactoryMakesAFinderThatLooks) {
  PerceptionConfig config = LoadPerceptionConfig(test::SourcePath("config/perception.yaml"));
  config.face.blazeface_model = test::SourcePath(kBlazeFaceModelRelPath);
  cv::Mat img(240, 320, CV_8UC3, test::kBackground);
  cv::circle(img, cv::Point(160, 120), 30, test::kSkin, cv::FILLED);
  const ColorLut lut(config.color_classes);
  ColorSegmenter segmenter(&lut, config.segmentation);
  segmenter.Segment(img);
  const int skin_id = config.ClassId("skin");
  for (const FaceFinderRegistration& f : FaceFinderRegistry()) {
    config.face.detector = f.kind;
    if (f.kind == FaceDetectorKind::kBlazeFace && !BlazeFaceDetector(config.face.blazeface_model).loaded()) {
      continue;  // tools/setup.sh fetches the model with npm
    }
    const std::unique_ptr<FaceFinder> finder = MakeFaceFinder(config.face);
    ASSERT_NE(finder, nullptr) << f.name;
    std::vector<FaceCandidate> candidates;
    finder->Find(img, segmenter.regions(), skin_id, config.camera.FocalPx(), &candidates);
    for (const FaceCandidate& c : candidates) EXPECT_NE(c.verdict, CandidateVerdict::kFace) << f.name;
    if (f.kind != FaceDetectorKind::kBlazeFace) {
      ASSERT_EQ(candidates.size(), 1u) << f.name;
      EXPECT_EQ(segmenter.regions()[candidates[0].region_index].color, skin_id) << f.name;
    }
  }
}

}  // namespace
}  // namespace mexi
