#include "perception/faces/ratio_template.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "perception/faces/ratio_template_finder.h"
#include "perception/test_util.h"

namespace mexi {
namespace {

// lfw_subset.npy: numpy v1, 80-byte header, little-endian float64 (200, 25, 25) in [0, 1]
std::vector<cv::Mat> LoadLfw() {
  std::vector<cv::Mat> crops;
  std::ifstream in(test::kLfwPath, std::ios::binary);
  if (!in) return crops;
  in.seekg(80);
  std::vector<double> v(200 * 25 * 25);
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(v.size() * 8));
  if (!in) return crops;
  for (int i = 0; i < 200; ++i) {
    cv::Mat f(25, 25, CV_64F, v.data() + i * 625);
    cv::Mat g;
    f.convertTo(g, CV_8U, 255.0);
    cv::Mat big;
    cv::resize(g, big, cv::Size(100, 100), 0, 0, cv::INTER_LINEAR);
    crops.push_back(big);
  }
  return crops;
}

TEST(RatioTemplateTest, LayoutHasSixteenRegionsInsideTheGrid) {
  const auto& regions = TemplateRegions();
  ASSERT_EQ(regions.size(), 16u);
  for (const auto& r : regions) {
    EXPECT_GE(r.x, 0);
    EXPECT_GE(r.y, 0);
    EXPECT_LE(r.x + r.w, kTemplateCols) << r.name;
    EXPECT_LE(r.y + r.h, kTemplateRows) << r.name;
  }
  EXPECT_EQ(TemplateRegionId("mouth"), 13);
  EXPECT_EQ(TemplateRegionId("nope"), -1);
  EXPECT_EQ(DefaultTemplateRelations().size(), 23u);
}

TEST(RatioTemplateTest, SyntheticFaceScoresHighAndFlatScoresZero) {
  // a cartoon face on the 14 x 16 grid at 5 px per cell: dark eyes and mouth on bright skin
  const double s = 5.0;
  cv::Mat face(16 * 5, 14 * 5, CV_8UC1, cv::Scalar(180));
  for (const char* dark : {"L_eye", "R_eye", "mouth"}) {
    const auto& r = TemplateRegions()[TemplateRegionId(dark)];
    cv::rectangle(face, cv::Rect2d(r.x * s, r.y * s, r.w * s, r.h * s), cv::Scalar(60), cv::FILLED);
  }
  RatioTemplateConfig config;
  RatioTemplate t(config);
  t.SetImage(face);
  const TemplateMatch m = t.Evaluate(0, 0, s);
  EXPECT_TRUE(m.accepted);
  EXPECT_GT(m.score, 0.9);
  // the search finds it at the right place and scale
  const TemplateMatch best = t.Search(cv::Rect(0, 0, face.cols, face.rows), 30);
  EXPECT_TRUE(best.accepted);
  EXPECT_NEAR(best.cell_px, s, 0.6);

  cv::Mat flat(80, 70, CV_8UC1, cv::Scalar(128));
  t.SetImage(flat);
  EXPECT_EQ(t.Evaluate(0, 0, s).score, 0.0);
  // negated face: every relation fails
  cv::Mat neg = 255 - face;
  t.SetImage(neg);
  EXPECT_LT(t.Evaluate(0, 0, s).score, 0.2);
}

TEST(RatioTemplateTest, LfwFacesAcceptedNonFacesRejected) {
  const auto crops = LoadLfw();
  if (crops.empty()) GTEST_SKIP() << test::kLfwPath << " missing (python3-skimage)";
  FaceConfig config;
  RatioTemplateFinder finder(config);
  int faces = 0, non_faces = 0;
  for (int i = 0; i < 200; ++i) {
    const TemplateMatch m =
        finder.SearchGrey(crops[i], cv::Rect(0, 0, 100, 100), config.ratio_template.min_window_fraction * 100);
    if (m.accepted) ++(i < 100 ? faces : non_faces);
  }
  std::printf("LFW: %d/100 faces accepted, %d/100 non-faces accepted\n", faces, non_faces);
  RecordProperty("faces_accepted", faces);
  RecordProperty("non_faces_accepted", non_faces);
  EXPECT_GE(faces, 85);
  EXPECT_LE(non_faces, 10);
}

}  // namespace
}  // namespace mexi
