#include "perception/color_segmenter.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <tuple>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "perception/test_util.h"

namespace mexi {
namespace {

using test::kBackground;

class SegmenterTest : public testing::Test {
 protected:
  SegmenterTest() : config_(DefaultPerceptionConfig()), lut_(config_.color_classes) {}

  std::vector<Region> Segment(const cv::Mat& img, int connectivity = 8, int min_area = 1) {
    SegmentationConfig s;
    s.connectivity = connectivity;
    s.min_area_px = min_area;
    ColorSegmenter seg(&lut_, s);
    seg.Segment(img);
    return seg.regions();
  }

  cv::Mat Blank(int w = 80, int h = 60) { return cv::Mat(h, w, CV_8UC3, kBackground); }

  PerceptionConfig config_;
  ColorLut lut_;
};

TEST_F(SegmenterTest, LutClassifiesTheTestColours) {
  auto id = [&](const cv::Scalar& c) {
    return lut_.Classify(static_cast<std::uint8_t>(c[0]), static_cast<std::uint8_t>(c[1]),
                         static_cast<std::uint8_t>(c[2]));
  };
  EXPECT_EQ(id(test::kToyA), config_.ClassId("toy_a"));
  EXPECT_EQ(id(test::kToyB), config_.ClassId("toy_b"));
  EXPECT_EQ(id(test::kSkin), config_.ClassId("skin"));
  EXPECT_EQ(id(test::kBlack), config_.ClassId("tux_black"));
  EXPECT_EQ(id(test::kWhite), config_.ClassId("tux_white"));
  EXPECT_EQ(id(test::kYellow), config_.ClassId("tux_yellow"));
  EXPECT_EQ(id(kBackground), 0);
  // saturated orange passes no class: neither skin nor yellow
  EXPECT_EQ(id(cv::Scalar(0, 128, 255)), 0);
}

// the median colour of a dark-skinned face (dlib's chip of John Salley printed in the scene,
// 0.5 m away): normalised r 0.54, beyond the light-skin box's 0.465, is skin below Y 120; the
// same chroma brighter (a warm lamp, a wooden wall in light) is not
TEST_F(SegmenterTest, DarkSkinIsSkinButItsChromaBrighterIsNot) {
  const int skin = config_.ClassId("skin");
  EXPECT_EQ(lut_.Classify(46, 71, 139), skin);
  EXPECT_EQ(lut_.Classify(51, 75, 148), skin);  // the photograph's own median
  EXPECT_NE(lut_.Classify(74, 114, 222), skin);
  // the light-skin box alone refuses the dark face
  PerceptionConfig light = config_;
  for (auto& cls : light.color_classes) {
    if (cls.name == "skin") cls.any_of.resize(1);
  }
  EXPECT_NE(ColorLut(light.color_classes).Classify(46, 71, 139), skin);
}

TEST_F(SegmenterTest, DrawnEllipsesGiveAreaCentroidAndAxes) {
  struct Case {
    cv::Point2d centre;
    double a, b, angle_deg;
  };
  for (const Case& k : {Case{{160, 120}, 80, 30, 30}, Case{{100, 90}, 40, 25, -60}, Case{{200, 130}, 50, 50, 0},
                        Case{{150, 110}, 60, 20, 90}, Case{{150.3, 119.6}, 12, 7, 15}}) {
    // rasterised here (pixel centres inside the true ellipse): cv::ellipse draws about
    // half a pixel wider
    cv::Mat img = Blank(320, 240);
    const double th = k.angle_deg * std::numbers::pi / 180.0;
    for (int y = 0; y < img.rows; ++y) {
      for (int x = 0; x < img.cols; ++x) {
        const double dx = x - k.centre.x, dy = y - k.centre.y;
        const double u = dx * std::cos(th) + dy * std::sin(th);
        const double v = -dx * std::sin(th) + dy * std::cos(th);
        if (u * u / (k.a * k.a) + v * v / (k.b * k.b) <= 1.0) {
          img.at<cv::Vec3b>(y, x) = cv::Vec3b(50, 190, 25);
        }
      }
    }
    const auto regions = Segment(img);
    ASSERT_EQ(regions.size(), 1u);
    const Region& g = regions[0];

    // exact against the drawn pixels
    cv::Mat mask;
    cv::inRange(img, test::kToyA, test::kToyA, mask);
    const cv::Moments m = cv::moments(mask, true);
    EXPECT_EQ(g.area_px, cv::countNonZero(mask));
    EXPECT_NEAR(g.cx_px, m.m10 / m.m00, 1e-9);
    EXPECT_NEAR(g.cy_px, m.m01 / m.m00, 1e-9);
    EXPECT_NEAR(g.mu20, m.mu20 / m.m00, 1e-6);
    EXPECT_NEAR(g.mu11, m.mu11 / m.m00, 1e-6);

    // within 2 % of the geometric ellipse
    EXPECT_NEAR(g.area_px, std::numbers::pi * k.a * k.b, 0.02 * std::numbers::pi * k.a * k.b);
    EXPECT_NEAR(g.cx_px, k.centre.x, 0.02 * k.a);
    EXPECT_NEAR(g.cy_px, k.centre.y, 0.02 * k.a);
    EXPECT_NEAR(g.semi_major_px, k.a, 0.02 * k.a);
    EXPECT_NEAR(g.semi_minor_px, k.b, 0.02 * k.b);
    if (k.a != k.b) {
      // angles are modulo 180 degrees
      double d = g.angle_rad * 180.0 / std::numbers::pi - k.angle_deg;
      d = std::remainder(d, 180.0);
      EXPECT_NEAR(d, 0.0, 1.0);
    }
  }
}

TEST_F(SegmenterTest, UShapesMergeIntoOneRegion) {
  // U: the arms start as two regions and are joined at the bottom
  cv::Mat img = Blank();
  cv::rectangle(img, cv::Rect(10, 10, 5, 30), test::kToyA, cv::FILLED);
  cv::rectangle(img, cv::Rect(30, 10, 5, 30), test::kToyA, cv::FILLED);
  cv::rectangle(img, cv::Rect(10, 40, 25, 4), test::kToyA, cv::FILLED);
  // W: three arms, the right one joined first to the middle, then both to the left
  cv::rectangle(img, cv::Rect(45, 5, 3, 40), test::kToyB, cv::FILLED);
  cv::rectangle(img, cv::Rect(55, 5, 3, 30), test::kToyB, cv::FILLED);
  cv::rectangle(img, cv::Rect(65, 5, 3, 30), test::kToyB, cv::FILLED);
  cv::rectangle(img, cv::Rect(55, 35, 13, 2), test::kToyB, cv::FILLED);
  cv::rectangle(img, cv::Rect(45, 45, 23, 2), test::kToyB, cv::FILLED);
  cv::rectangle(img, cv::Rect(65, 37, 3, 8), test::kToyB, cv::FILLED);
  for (int conn : {4, 8}) {
    const auto regions = Segment(img, conn);
    ASSERT_EQ(regions.size(), 2u) << conn;
    for (const Region& g : regions) {
      cv::Mat mask;
      const cv::Scalar c = g.color == config_.ClassId("toy_a") ? test::kToyA : test::kToyB;
      cv::inRange(img, c, c, mask);
      EXPECT_EQ(g.area_px, cv::countNonZero(mask));
    }
    const Region& u = regions[0].color == config_.ClassId("toy_a") ? regions[0] : regions[1];
    EXPECT_EQ(u.box(), cv::Rect(10, 10, 25, 34));
  }
}

TEST_F(SegmenterTest, DiagonalTouchDependsOnConnectivity) {
  cv::Mat img = Blank(20, 20);
  img.at<cv::Vec3b>(5, 5) = cv::Vec3b(50, 190, 25);
  img.at<cv::Vec3b>(6, 6) = cv::Vec3b(50, 190, 25);
  img.at<cv::Vec3b>(7, 5) = cv::Vec3b(50, 190, 25);
  EXPECT_EQ(Segment(img, 8).size(), 1u);
  EXPECT_EQ(Segment(img, 4).size(), 3u);
}

TEST_F(SegmenterTest, SinglePixelsAndImageBorders) {
  cv::Mat img = Blank(16, 12);
  const cv::Vec3b a(50, 190, 25), b(205, 25, 205);
  img.at<cv::Vec3b>(0, 0) = a;    // top-left corner
  img.at<cv::Vec3b>(11, 15) = a;  // bottom-right corner
  img.at<cv::Vec3b>(5, 15) = b;   // right border
  img.at<cv::Vec3b>(5, 0) = b;    // left border, same row: not joined across the wrap
  img.at<cv::Vec3b>(6, 0) = a;    // below, other class: not joined
  const auto regions = Segment(img, 8);
  ASSERT_EQ(regions.size(), 5u);
  for (const Region& g : regions) {
    EXPECT_EQ(g.area_px, 1);
    EXPECT_EQ(g.semi_major_px, 0.0);
    EXPECT_EQ(g.cx_px, g.x_min);
    EXPECT_EQ(g.cy_px, g.y_min);
  }
  // min_area drops them
  EXPECT_TRUE(Segment(img, 8, 2).empty());

  // one class everywhere: one region, the whole image
  cv::Mat full(12, 16, CV_8UC3, test::kToyA);
  const auto all = Segment(full, 4);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].area_px, 16 * 12);
  EXPECT_EQ(all[0].box(), cv::Rect(0, 0, 16, 12));
  EXPECT_DOUBLE_EQ(all[0].cx_px, 7.5);
  EXPECT_DOUBLE_EQ(all[0].cy_px, 5.5);
}

TEST_F(SegmenterTest, AgreesWithConnectedComponentsOnRandomBlobs) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    cv::Mat img = Blank(64, 48);
    std::uniform_int_distribution<int> px(0, 63), py(0, 47), pr(1, 6), pc(0, 1);
    for (int k = 0; k < 25; ++k) {
      cv::circle(img, cv::Point(px(rng), py(rng)), pr(rng), pc(rng) ? test::kToyA : test::kToyB, cv::FILLED,
                 cv::LINE_8);
    }
    for (int conn : {4, 8}) {
      const auto regions = Segment(img, conn);
      using Key = std::tuple<int, int, int, int, int, int>;
      std::vector<Key> mine, ref;
      for (const Region& g : regions) {
        mine.emplace_back(g.color, g.area_px, g.x_min, g.y_min, g.width_px(), g.height_px());
      }
      for (const auto& [name, color] : {std::pair{"toy_a", test::kToyA}, std::pair{"toy_b", test::kToyB}}) {
        cv::Mat mask, labels, stats, centroids;
        cv::inRange(img, color, color, mask);
        const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, conn);
        for (int i = 1; i < n; ++i) {
          ref.emplace_back(config_.ClassId(name), stats.at<int>(i, cv::CC_STAT_AREA),
                           stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                           stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
        }
      }
      std::sort(mine.begin(), mine.end());
      std::sort(ref.begin(), ref.end());
      EXPECT_EQ(mine, ref) << "trial " << trial << " connectivity " << conn;
    }
  }
}

TEST_F(SegmenterTest, BuffersAreReusedAcrossFrames) {
  SegmentationConfig s;
  ColorSegmenter seg(&lut_, s);
  cv::Mat img = Blank(320, 240);
  cv::circle(img, cv::Point(100, 100), 30, test::kToyA, cv::FILLED);
  seg.Segment(img);
  const auto first = seg.regions();
  const void* runs_data = seg.runs().data();
  seg.Segment(img);
  EXPECT_EQ(seg.runs().data(), runs_data);
  ASSERT_EQ(seg.regions().size(), first.size());
  EXPECT_EQ(seg.regions()[0].area_px, first[0].area_px);
}

}  // namespace
}  // namespace mexi
