#include "perception/faces/hog_face_detector.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "perception/test_util.h"

namespace mexi {
namespace {

// tests/data/photos.yaml's box on the astronaut's face (forehead to chin, cheek to cheek)
const cv::Rect kAstronautFace(178, 70, 90, 115);

class HogFaceDetectorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    image_ = cv::imread(test::kAstronautPath, cv::IMREAD_COLOR);
    if (image_.empty()) GTEST_SKIP() << test::kAstronautPath << " missing (python3-skimage)";
    hog_.SetImage(image_);
  }
  std::vector<cv::Rect> Faces(const cv::Rect& roi, int min_face_px, double min_score = 0.0,
                              double max_search_px = 0.0) {
    hog_.DetectIn(roi, min_face_px, min_score, max_search_px, &faces_, &scores_);
    EXPECT_EQ(faces_.size(), scores_.size());
    return faces_;
  }
  cv::Rect Whole() const { return cv::Rect(0, 0, image_.cols, image_.rows); }

  cv::Mat image_;
  HogFaceDetector hog_;
  std::vector<cv::Rect> faces_;
  std::vector<double> scores_;
};

TEST_F(HogFaceDetectorTest, FindsTheAstronautsFaceAcrossItsWidth) {
  const std::vector<cv::Rect> faces = Faces(Whole(), 40);
  ASSERT_EQ(faces.size(), 1u);
  const cv::Point centre(faces[0].x + faces[0].width / 2, faces[0].y + faces[0].height / 2);
  EXPECT_TRUE(kAstronautFace.contains(centre));
  EXPECT_NEAR(faces[0].width, kAstronautFace.width, 0.15 * kAstronautFace.width) << "the box spans the face's width";
  EXPECT_GT(faces[0].y, kAstronautFace.y) << "it begins below the forehead";
  EXPECT_GT(scores_[0], 0.5);
}

TEST_F(HogFaceDetectorTest, ReportsImagePixelsWhateverTheSearchBox) {
  const std::vector<cv::Rect> whole = Faces(Whole(), 40);
  ASSERT_EQ(whole.size(), 1u);
  const std::vector<cv::Rect> inside = Faces(cv::Rect(120, 20, 220, 220), 40);
  ASSERT_EQ(inside.size(), 1u);
  EXPECT_LE(std::abs(inside[0].x - whole[0].x), 3);
  EXPECT_LE(std::abs(inside[0].y - whole[0].y), 3);
  EXPECT_LE(std::abs(inside[0].width - whole[0].width), 4);
}

TEST_F(HogFaceDetectorTest, LooksOnlyInsideTheBoxAndAtTheSizesAsked) {
  EXPECT_TRUE(Faces(cv::Rect(0, 0, 160, image_.rows), 40).empty()) << "left of her face";
  EXPECT_TRUE(Faces(Whole(), 160).empty()) << "her face is 90 px wide";
  EXPECT_TRUE(Faces(Whole(), 40, 5.0).empty()) << "no face scores that high";
  EXPECT_TRUE(Faces(cv::Rect(200, 100, 30, 30), 40).empty()) << "a box smaller than the smallest face";
}

TEST_F(HogFaceDetectorTest, ALargeBoxIsSearchedForBiggerFacesOnly) {
  // the 512 x 512 photograph searched from 40 px is scaled to 1 Mpx; at most 300 000 px it is
  // searched from 75 px, and her 90 px face is found; at most 50 000 px, from 180 px, and not
  ASSERT_EQ(Faces(Whole(), 40).size(), 1u);
  const std::vector<cv::Rect> capped = Faces(Whole(), 40, 0.0, 300'000);
  ASSERT_EQ(capped.size(), 1u);
  const cv::Rect whole = Faces(Whole(), 40)[0];
  EXPECT_LE(std::abs(capped[0].x + capped[0].width / 2 - (whole.x + whole.width / 2)), 0.1 * whole.width);
  EXPECT_TRUE(Faces(Whole(), 40, 0.0, 50'000).empty());
}

}  // namespace
}  // namespace mexi
