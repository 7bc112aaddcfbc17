// Frames that go wrong (docs/perception.md, "API"): an empty, black, too small or wrongly typed eye image gives
// no percepts, throws nothing, is counted and logged once (then at 10, 100, ...); the other
// eye goes on as before.

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <string>

#include "common/captured_log.h"
#include "perception/perception.h"
#include "perception/test_util.h"

namespace mexi {
namespace {

// a 320 x 240 eye view with the toy and Tux
cv::Mat GoodView() {
  cv::Mat img(240, 320, CV_8UC3, test::kBackground);
  cv::circle(img, cv::Point(70, 150), 10, test::kToyA, cv::FILLED);
  cv::circle(img, cv::Point(70, 170), 10, test::kToyB, cv::FILLED);
  const cv::Point c(250, 160);
  cv::ellipse(img, c, cv::Size(21, 35), 0, 0, 360, test::kBlack, cv::FILLED);
  cv::ellipse(img, c + cv::Point(0, 7), cv::Size(14, 21), 0, 0, 360, test::kWhite, cv::FILLED);
  cv::ellipse(img, c + cv::Point(0, -21), cv::Size(6, 3), 0, 0, 360, test::kYellow, cv::FILLED);
  return img;
}

Perception Shipped() { return Perception(LoadPerceptionConfig(test::SourcePath("config/perception.yaml"))); }

struct BadFrame {
  const char* name;
  cv::Mat image;
  FrameFault fault;
};

std::vector<BadFrame> BadFrames() {
  const int sizes[] = {2, 240, 320};
  return {
      {"empty", cv::Mat(), FrameFault::kEmpty},
      {"black", cv::Mat::zeros(240, 320, CV_8UC3), FrameFault::kBlack},
      {"nearly_black", cv::Mat(240, 320, CV_8UC3, cv::Scalar(6, 8, 3)), FrameFault::kBlack},
      {"grey", cv::Mat(240, 320, CV_8UC1, cv::Scalar(128)), FrameFault::kWrongType},
      {"bgra", cv::Mat(240, 320, CV_8UC4, cv::Scalar(90, 110, 100, 255)), FrameFault::kWrongType},
      {"float", cv::Mat(240, 320, CV_32FC3, cv::Scalar(0.5, 0.5, 0.5)), FrameFault::kWrongType},
      {"16_bit", cv::Mat(240, 320, CV_16UC3, cv::Scalar(9000, 9000, 9000)), FrameFault::kWrongType},
      {"three_d", cv::Mat(3, sizes, CV_8UC3, cv::Scalar(90, 110, 100)), FrameFault::kWrongType},
      {"one_pixel", cv::Mat(1, 1, CV_8UC3, cv::Scalar(120, 160, 220)), FrameFault::kTooSmall},
      {"one_row", cv::Mat(1, 320, CV_8UC3, cv::Scalar(90, 110, 100)), FrameFault::kTooSmall},
      {"thin", GoodView().colRange(0, 15), FrameFault::kTooSmall},
  };
}

class BadFrameTest : public ::testing::TestWithParam<std::size_t> {};

TEST_P(BadFrameTest, GivesNoPerceptsAndTheOtherEyeGoesOn) {
  const BadFrame bad = BadFrames()[GetParam()];
  Perception perception = Shipped();
  testing::CapturedLog log;
  PerceptFrame frame;
  SoundInput quiet;
  EXPECT_NO_THROW(perception.Process(bad.image, GoodView(), quiet, SensorPoses{}, &frame));
  EXPECT_EQ(perception.left().fault, bad.fault);
  EXPECT_TRUE(perception.left().percepts.empty());
  EXPECT_TRUE(perception.left().regions.empty());
  EXPECT_EQ(perception.right().fault, FrameFault::kNone);
  EXPECT_EQ(test::CountPercepts(frame, PerceptType::kToy), 1) << "the right eye's";
  EXPECT_EQ(test::CountPercepts(frame, PerceptType::kTux), 1);
  EXPECT_EQ(perception.rejected_frames(), 1u);
  EXPECT_EQ(perception.rejected_frames(bad.fault), 1u);
  EXPECT_EQ(log.lines(), 1) << log.text();
  EXPECT_NE(log.text().find("perception: left eye: " + std::string(Name(bad.fault))), std::string::npos) << log.text();
  // both eyes bad: nothing seen, nothing thrown
  EXPECT_NO_THROW(perception.Process(bad.image, bad.image, quiet, SensorPoses{}, &frame));
  EXPECT_TRUE(frame.percepts.empty());
  EXPECT_EQ(perception.rejected_frames(bad.fault), 3u);
  // a good frame again: seen again
  perception.Process(GoodView(), GoodView(), quiet, SensorPoses{}, &frame);
  EXPECT_EQ(perception.left().fault, FrameFault::kNone);
  EXPECT_EQ(test::CountPercepts(frame, PerceptType::kToy), 1);
  EXPECT_EQ(perception.rejected_frames(), 3u);
}

INSTANTIATE_TEST_SUITE_P(Frames, BadFrameTest, ::testing::Range<std::size_t>(0, BadFrames().size()),
                         [](const auto& test) { return std::string(BadFrames()[test.param].name); });

TEST(BadFrameTest, ADeadCameraIsLoggedAFewTimesNotEveryFrame) {
  Perception perception = Shipped();
  testing::CapturedLog log;
  PerceptFrame frame;
  const cv::Mat black = cv::Mat::zeros(240, 320, CV_8UC3);
  for (int k = 0; k < 150; ++k) perception.Process(black, black, SoundInput{}, SensorPoses{}, &frame);
  EXPECT_EQ(perception.rejected_frames(FrameFault::kBlack), 300u);
  EXPECT_EQ(log.lines(), 3) << "at 1, 10 and 100:\n" << log.text();
  EXPECT_NE(log.text().find("perception: 100 eye images refused so far as an all-black image"), std::string::npos)
      << log.text();
}

TEST(BadFrameTest, DarkButNotBlackAndRoisAreLookedAt) {
  Perception perception = Shipped();
  PerceptFrame frame;
  // one pixel above the black level is enough to be looked at (and finds nothing)
  cv::Mat dark = cv::Mat::zeros(240, 320, CV_8UC3);
  dark.at<cv::Vec3b>(239, 319) = cv::Vec3b(0, 0, Perception::kBlackLevel + 1);
  perception.Process(dark, dark, SoundInput{}, SensorPoses{}, &frame);
  EXPECT_EQ(perception.left().fault, FrameFault::kNone);
  EXPECT_TRUE(frame.percepts.empty());
  // a view that is a region of a larger image (as the renderer's two eyes are) is fine
  cv::Mat wide(240, 640, CV_8UC3, test::kBackground);
  GoodView().copyTo(wide(cv::Rect(320, 0, 320, 240)));
  perception.Process(wide(cv::Rect(0, 0, 320, 240)), wide(cv::Rect(320, 0, 320, 240)), SoundInput{}, SensorPoses{},
                     &frame);
  EXPECT_EQ(perception.right().fault, FrameFault::kNone);
  EXPECT_EQ(test::CountPercepts(frame, PerceptType::kToy), 1);
  EXPECT_EQ(perception.rejected_frames(), 0u);
}

}  // namespace
}  // namespace mexi
