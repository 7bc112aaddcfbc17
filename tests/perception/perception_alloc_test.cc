// The perception tower allocates nothing per tick once its buffers have grown: the face moves,
// its candidate changes size, both eyes run on two threads, and no heap allocation of ours
// happens (the counter sees every thread's operator new; a cv::Mat's buffer comes with one
// too). The one allocation left is inside OpenCV: cv::resize allocates its interpolation
// tables on each call, once per candidate scaled up before the template search.

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/allocation_counter.h"
#include "perception/percept_tracker.h"
#include "perception/perception.h"
#include "perception/test_util.h"

namespace mexi {
namespace {

// the toy, Tux and a photographed face, `shift_px` to the side and the face `size_px` wide
cv::Mat View(int shift_px, int size_px, const cv::Mat& face_photo) {
  cv::Mat img(240, 320, CV_8UC3, cv::Scalar(90, 110, 100));
  cv::circle(img, cv::Point(70 + shift_px, 150), 10, test::kToyA, cv::FILLED);
  cv::circle(img, cv::Point(250 + shift_px, 160), 25, test::kBlack, cv::FILLED);
  cv::circle(img, cv::Point(250 + shift_px, 165), 15, test::kWhite, cv::FILLED);
  cv::ellipse(img, cv::Point(250 + shift_px, 140), cv::Size(6, 3), 0, 0, 360, test::kYellow, cv::FILLED);
  if (!face_photo.empty()) {
    cv::Mat face;
    const int h = size_px * 46 / 40;
    cv::resize(face_photo(cv::Rect(180, 62, 90, 104)), face, cv::Size(size_px, h), 0, 0, cv::INTER_AREA);
    face.copyTo(img(cv::Rect(140 + shift_px, 20, size_px, h)));
  }
  return img;
}

class PerceptionAllocations : public ::testing::TestWithParam<bool> {};

TEST_P(PerceptionAllocations, OnlyOpenCvsResizeAllocatesInAWarmTick) {
  const cv::Mat photo = cv::imread(test::kAstronautPath, cv::IMREAD_COLOR);
  if (photo.empty()) GTEST_SKIP() << "python3-skimage's astronaut.png is not installed";
  const PerceptionConfig config = LoadPerceptionConfig(test::SourcePath("config/perception.yaml"));
  Perception perception(config, config.camera, PerceptionExecution{GetParam()});
  SoundInput sound;
  sound.sources.push_back({{1.0, 1.0, 0.5}, 0.8, true});
  PerceptFrame frame;
  frame.percepts.reserve(16);
  // the frames first (their making allocates), then a warm-up pass that lets every buffer grow
  std::vector<std::pair<cv::Mat, cv::Mat>> views;
  for (int k = 0; k < 8; ++k) {
    const int size = 34 + 2 * k;  // the face comes closer
    views.emplace_back(View(3 * k - 10, size, photo), View(3 * k - 14, size, photo));
  }
  for (const auto& [left, right] : views) perception.Process(left, right, sound, SensorPoses{}, &frame);
  int faces = 0;
  long allocations = 0;
  // candidates whose cut-out was scaled up (narrower than upsample_to_px and searched)
  long scaled_up = 0;
  const auto count_scaled_up = [&](const EyeResult& eye) {
    for (const FaceCandidate& c : eye.face_candidates) {
      const bool searched = c.verdict == CandidateVerdict::kFace || c.verdict == CandidateVerdict::kRejected ||
                            c.verdict == CandidateVerdict::kDuplicate || c.verdict == CandidateVerdict::kOverMaxFaces;
      if (searched && c.region_box.width < config.face.candidate.upsample_to_px) ++scaled_up;
    }
  };
  {
    testing::CountAllocations counting;
    for (const auto& [left, right] : views) {
      perception.Process(left, right, sound, SensorPoses{}, &frame);
      faces += test::CountPercepts(frame, PerceptType::kFace);
      count_scaled_up(perception.left());
      count_scaled_up(perception.right());
    }
    allocations = counting.Stop();
  }
  EXPECT_EQ(allocations, scaled_up) << "heap allocations in 8 ticks: one per scaled-up candidate (cv::resize's)";
  EXPECT_GE(faces, 4) << "the test means something only when the face is searched and found";
  EXPECT_GE(scaled_up, 8) << "and the faces are far enough to be scaled up";
}

Percept Detection(PerceptType type, double azimuth_rad) {
  Percept p;
  p.type = type;
  p.azimuth_rad = azimuth_rad;
  p.strength = 0.8;
  p.distance_m = 1.0;
  return p;
}

TEST(PerceptTrackerAllocations, UpdatesAllocateNothing) {
  PerceptTracker tracker{TrackingConfig{}};
  std::vector<Percept> out, in = {Detection(PerceptType::kFace, 0.1), Detection(PerceptType::kToy, -0.1)};
  const std::vector<Percept> none;
  out.reserve(32);
  for (int k = 0; k < 5; ++k) tracker.Update(in, &out);
  testing::CountAllocations counting;
  for (int k = 0; k < 20; ++k) {
    in[0].azimuth_rad += 0.002;
    tracker.Update(k % 3 == 0 ? none : in, &out);
  }
  const long allocations = counting.Stop();
  // every heap allocation counted is the tracker's (the inputs exist before counting)
  EXPECT_EQ(allocations, 0);
}

INSTANTIATE_TEST_SUITE_P(Eyes, PerceptionAllocations, ::testing::Values(false, true),
                         [](const auto& test) { return test.param ? "parallel" : "serial"; });

}  // namespace
}  // namespace mexi
