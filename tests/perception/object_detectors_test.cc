#include "perception/object_detectors.h"

#include <algorithm>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "perception/test_util.h"

namespace mexi {
namespace {

class ObjectsTest : public testing::Test {
 protected:
  ObjectsTest() : config_(DefaultPerceptionConfig()), lut_(config_.color_classes), seg_(&lut_, config_.segmentation) {}

  std::vector<ObjectDetection> Toys(const cv::Mat& img) {
    seg_.Segment(img);
    return DetectToys(seg_.regions(), config_.ClassId("toy_a"), config_.ClassId("toy_b"), config_.toy,
                      config_.camera.FocalPx());
  }
  std::vector<ObjectDetection> Tux(const cv::Mat& img) {
    seg_.Segment(img);
    return DetectTux(seg_.regions(), config_.ClassId("tux_black"), config_.ClassId("tux_white"),
                     config_.ClassId("tux_yellow"), config_.tux, config_.camera.FocalPx());
  }
  static cv::Mat Blank() { return cv::Mat(240, 320, CV_8UC3, test::kBackground); }

  // Tux as the twin builds it: black ellipsoid body, white belly, yellow beak and feet
  static void DrawTux(cv::Mat& img, cv::Point c, int h) {
    cv::ellipse(img, c, cv::Size(h * 3 / 10, h / 2), 0, 0, 360, test::kBlack, cv::FILLED);
    cv::ellipse(img, c + cv::Point(0, h / 10), cv::Size(h / 5, h * 3 / 10), 0, 0, 360, test::kWhite, cv::FILLED);
    cv::ellipse(img, c + cv::Point(0, -h * 3 / 10), cv::Size(h / 12, h / 25 + 1), 0, 0, 360, test::kYellow, cv::FILLED);
    for (int side : {-1, 1}) {
      cv::ellipse(img, c + cv::Point(side * h / 7, h / 2), cv::Size(h / 10, h / 25 + 1), 0, 0, 360, test::kYellow,
                  cv::FILLED);
    }
  }

  PerceptionConfig config_;
  ColorLut lut_;
  ColorSegmenter seg_;
};

TEST_F(ObjectsTest, TouchingBallsAreTheToy) {
  cv::Mat img = Blank();
  // 0.07 m balls 1 m away: radius f * 0.035 = 7.3 px; drawn at radius 12 -> 0.61 m
  cv::circle(img, cv::Point(150, 100), 12, test::kToyA, cv::FILLED);
  cv::circle(img, cv::Point(150, 124), 12, test::kToyB, cv::FILLED);
  const auto toys = Toys(img);
  ASSERT_EQ(toys.size(), 1u);
  EXPECT_NEAR(toys[0].cx_px, 150, 1.0);
  EXPECT_NEAR(toys[0].cy_px, 112, 1.0);
  const double expected_m = config_.camera.FocalPx() * 0.035 / 12;
  EXPECT_NEAR(toys[0].distance_m, expected_m, 0.03 * expected_m);
  EXPECT_NEAR(toys[0].strength, config_.toy.strength.Strength(toys[0].distance_m), 1e-12);
  EXPECT_GT(toys[0].strength, 0.8);
  EXPECT_EQ(toys[0].box, cv::Rect(138, 88, 25, 49));
}

TEST_F(ObjectsTest, SeparateBallsAreNoToy) {
  cv::Mat img = Blank();
  cv::circle(img, cv::Point(80, 100), 12, test::kToyA, cv::FILLED);
  cv::circle(img, cv::Point(200, 100), 12, test::kToyB, cv::FILLED);
  EXPECT_TRUE(Toys(img).empty());
  // a single ball, and two touching balls of the same colour, are no toy either
  cv::Mat one = Blank();
  cv::circle(one, cv::Point(80, 100), 12, test::kToyA, cv::FILLED);
  EXPECT_TRUE(Toys(one).empty());
  cv::Mat same = Blank();
  cv::circle(same, cv::Point(80, 100), 12, test::kToyA, cv::FILLED);
  cv::circle(same, cv::Point(80, 124), 12, test::kToyA, cv::FILLED);
  EXPECT_TRUE(Toys(same).empty());
  // very different sizes are no toy
  cv::Mat sizes = Blank();
  cv::circle(sizes, cv::Point(80, 100), 20, test::kToyA, cv::FILLED);
  cv::circle(sizes, cv::Point(80, 126), 6, test::kToyB, cv::FILLED);
  EXPECT_TRUE(Toys(sizes).empty());
}

TEST_F(ObjectsTest, TuxIsFoundAndABlackBallIsNot) {
  cv::Mat img = Blank();
  DrawTux(img, cv::Point(160, 120), 100);
  const auto tux = Tux(img);
  ASSERT_EQ(tux.size(), 1u);
  EXPECT_NEAR(tux[0].cx_px, 160, 2.0);
  EXPECT_NEAR(tux[0].cy_px, 120, 2.0);
  const double expected_m = config_.camera.FocalPx() * config_.tux.height_m / 101.0;
  EXPECT_NEAR(tux[0].distance_m, expected_m, 0.05 * expected_m);
  EXPECT_GE(tux[0].region_count, 4);  // body, belly, beak, feet

  cv::Mat ball = Blank();
  cv::circle(ball, cv::Point(160, 120), 40, test::kBlack, cv::FILLED);
  EXPECT_TRUE(Tux(ball).empty());
  // a black ball beside a white ball and a yellow ball is no Tux
  cv::circle(ball, cv::Point(260, 120), 20, test::kWhite, cv::FILLED);
  cv::circle(ball, cv::Point(40, 40), 8, test::kYellow, cv::FILLED);
  EXPECT_TRUE(Tux(ball).empty());
  // without a yellow part: no Tux
  cv::Mat no_beak = Blank();
  cv::ellipse(no_beak, cv::Point(160, 120), cv::Size(30, 50), 0, 0, 360, test::kBlack, cv::FILLED);
  cv::ellipse(no_beak, cv::Point(160, 130), cv::Size(20, 30), 0, 0, 360, test::kWhite, cv::FILLED);
  EXPECT_TRUE(Tux(no_beak).empty());
}

// the beak and feet are parts of a size with the body, not specks that a large photograph
// resolves (a black helmet's yellow glints in the astronaut's photograph at twice its size)
TEST_F(ObjectsTest, YellowSpecksBesideABlackBodyAreNoBeak) {
  cv::Mat specks = Blank();
  const cv::Point c(160, 120);
  cv::ellipse(specks, c, cv::Size(40, 70), 0, 0, 360, test::kBlack, cv::FILLED);
  cv::ellipse(specks, c + cv::Point(0, 14), cv::Size(26, 42), 0, 0, 360, test::kWhite, cv::FILLED);
  // two 4x4 specks where the beak would be: each over the segmentation's and the Tux's least
  // areas, 32 px in all, under 1 % of the body's 5 400
  for (int dx : {-6, 6}) cv::rectangle(specks, cv::Rect(c.x + dx - 2, c.y - 47, 4, 4), test::kYellow, cv::FILLED);
  ASSERT_GE(16, std::max(config_.tux.min_yellow_area_px, config_.segmentation.min_area_px));
  EXPECT_TRUE(Tux(specks).empty());
  config_.tux.min_yellow_fraction = 0;  // the pixel count alone
  EXPECT_EQ(Tux(specks).size(), 1u);
  // the twin's Tux twice as large is still one: the share does not change with the size
  config_.tux.min_yellow_fraction = DefaultPerceptionConfig().tux.min_yellow_fraction;
  cv::Mat big = Blank();
  DrawTux(big, c, 200);
  EXPECT_EQ(Tux(big).size(), 1u);
}

// the belly is an oval: a white shape that fills little of its box (the grey panels between the
// black bands of graffiti) is none
TEST_F(ObjectsTest, AWhiteShapeThatIsNoOvalIsNoBelly) {
  cv::Mat img = Blank();
  const cv::Point c(160, 120);
  cv::ellipse(img, c, cv::Size(40, 70), 0, 0, 360, test::kBlack, cv::FILLED);
  // an L of two 6 px bars, 40 x 50: a quarter of its box
  cv::rectangle(img, cv::Rect(c.x - 20, c.y - 15, 6, 50), test::kWhite, cv::FILLED);
  cv::rectangle(img, cv::Rect(c.x - 20, c.y + 29, 40, 6), test::kWhite, cv::FILLED);
  cv::ellipse(img, c + cv::Point(0, -40), cv::Size(8, 5), 0, 0, 360, test::kYellow, cv::FILLED);
  EXPECT_TRUE(Tux(img).empty());
  config_.tux.min_belly_fill = 0;  // any white shape of the size and place
  EXPECT_EQ(Tux(img).size(), 1u);
}

// Tux stands: a body much longer than wide whose long axis leans far from the vertical is a
// slanted band (graffiti's black bands with grey panels and yellow edges were Tux before)
TEST_F(ObjectsTest, ASlenderTuxLeaningFarFromUprightIsNone) {
  // slenderer than the twin's Tux, so that its body has a direction: 2.5 times as tall as wide
  cv::Mat upright = Blank();
  const cv::Point c(160, 120);
  cv::ellipse(upright, c, cv::Size(20, 50), 0, 0, 360, test::kBlack, cv::FILLED);
  cv::ellipse(upright, c + cv::Point(0, 10), cv::Size(12, 30), 0, 0, 360, test::kWhite, cv::FILLED);
  cv::ellipse(upright, c + cv::Point(0, -30), cv::Size(8, 5), 0, 0, 360, test::kYellow, cv::FILLED);
  const auto leaning = [&](double deg) {
    cv::Mat img;
    cv::warpAffine(upright, img, cv::getRotationMatrix2D(cv::Point2f(c), deg, 1.0), upright.size(), cv::INTER_NEAREST,
                   cv::BORDER_CONSTANT, test::kBackground);
    return img;
  };
  EXPECT_EQ(Tux(upright).size(), 1u);
  EXPECT_EQ(Tux(leaning(20)).size(), 1u) << "within max_tilt_deg (30)";
  EXPECT_TRUE(Tux(leaning(45)).empty());
  EXPECT_TRUE(Tux(leaning(-45)).empty());
  config_.tux.max_tilt_deg = 0;  // no check: its parts alone make it a Tux
  EXPECT_EQ(Tux(leaning(45)).size(), 1u);
  EXPECT_EQ(Tux(leaning(-45)).size(), 1u);
}

}  // namespace
}  // namespace mexi
