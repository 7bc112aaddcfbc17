#include "perception/faces/face_judge.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "perception/faces/haar_face_detector.h"
#include "perception/faces/hog_face_detector.h"
#include "perception/perception.h"
#include "perception/faces/ratio_template_finder.h"
#include "perception/test_util.h"

namespace mexi {
namespace {

double Iou(const cv::Rect2d& a, const cv::Rect2d& b) {
  const double i = (a & b).area();
  return i / (a.area() + b.area() - i);
}

TEST(FaceDetectorTest, AstronautFaceFoundNearTheHaarBox) {
  const cv::Mat img = cv::imread(test::kAstronautPath, cv::IMREAD_COLOR);
  if (img.empty()) GTEST_SKIP() << test::kAstronautPath << " missing (python3-skimage)";
  Perception perception(LoadPerceptionConfig(test::SourcePath("config/perception.yaml")));
  EyeResult r;
  perception.ProcessEye(img, Eye::kLeft, &r);
  const cv::Rect2d haar(177, 67, 93, 93);
  int faces = 0;
  for (const auto& c : r.face_candidates) {
    if (c.verdict == CandidateVerdict::kTooSmall) continue;
    std::printf("candidate box %d,%d %dx%d verdict %d score %.2f window %.0f,%.0f %.0fx%.0f\n", c.region_box.x,
                c.region_box.y, c.region_box.width, c.region_box.height, static_cast<int>(c.verdict), c.match.score,
                c.match.x_px, c.match.y_px, c.match.width_px(), c.match.height_px());
  }
  for (const Percept& p : r.percepts) {
    if (p.type != PerceptType::kFace) continue;
    ++faces;
    const cv::Rect2d box(p.box_x, p.box_y, p.box_w, p.box_h);
    // the window centre lies in the Haar box and the boxes overlap well
    EXPECT_TRUE(haar.contains(cv::Point2d(p.image_x_px, p.image_y_px)));
    EXPECT_GT(Iou(box, haar), 0.4);
  }
  EXPECT_EQ(faces, 1);
  cv::Mat overlay = img.clone();
  DrawOverlay(overlay, r);
  cv::imwrite(std::string(MEXI_BINARY_DIR) + "/astronaut_overlay.png", overlay);
}

TEST(FaceDetectorTest, HaarPeerFindsTheAstronaut) {
  const cv::Mat img = cv::imread(test::kAstronautPath, cv::IMREAD_COLOR);
  HaarFaceDetector haar;
  if (img.empty() || !haar.loaded()) GTEST_SKIP() << "astronaut.png or the Haar cascade missing";
  const auto faces = haar.Detect(img);
  ASSERT_EQ(faces.size(), 1u);
  EXPECT_NEAR(faces[0].x, 177, 3);
  EXPECT_NEAR(faces[0].y, 67, 3);
  EXPECT_NEAR(faces[0].width, 93, 4);
}

TEST(FaceDetectorTest, BlackLevelIsTheGivenPercentile) {
  // 100 pixels: 10 at 20, 40 at 90, 50 at 200; the 2nd and 10th percentiles are 20, the 11th is 90
  cv::Mat grey(10, 10, CV_8UC1, cv::Scalar(200));
  grey.rowRange(0, 1).setTo(20);
  grey.rowRange(1, 5).setTo(90);
  cv::Mat two = grey.clone(), eleven = grey.clone(), off = grey.clone();
  RatioTemplateFinder::SubtractBlackLevel(2, &two);
  EXPECT_EQ(two.at<std::uint8_t>(0, 0), 0);
  EXPECT_EQ(two.at<std::uint8_t>(1, 0), 70);
  EXPECT_EQ(two.at<std::uint8_t>(9, 9), 180);
  RatioTemplateFinder::SubtractBlackLevel(11, &eleven);
  EXPECT_EQ(eleven.at<std::uint8_t>(0, 0), 0) << "below the level stays black";
  EXPECT_EQ(eleven.at<std::uint8_t>(1, 0), 0);
  EXPECT_EQ(eleven.at<std::uint8_t>(9, 9), 110);
  RatioTemplateFinder::SubtractBlackLevel(0, &off);
  EXPECT_EQ(cv::countNonZero(off != grey), 0) << "0 is off";
}

TEST(FaceDetectorTest, DistanceFromWindowWidthByPinhole) {
  FaceConfig config;
  FaceJudge d(config);
  CameraIntrinsics cam;  // 320 x 240, 60 deg
  const double f = cam.FocalPx();
  EXPECT_NEAR(f, 120.0 / std::tan(M_PI / 6), 1e-9);
  // a 0.15 m face 1 m away is f * 0.15 px wide
  const double w = 0.15 * config.window_fraction;  // the window spans part of the face
  EXPECT_NEAR(d.DistanceM(f * w, f), 1.0, 1e-12);
  EXPECT_NEAR(d.DistanceM(f * w / 2, f), 2.0, 1e-12);
  // strength: 1 up to 0.5 m, 0 from 3 m, linear between
  EXPECT_EQ(config.strength.Strength(0.3), 1.0);
  EXPECT_EQ(config.strength.Strength(3.5), 0.0);
  EXPECT_NEAR(config.strength.Strength(1.75), 0.5, 1e-12);
}

TEST(FaceDetectorTest, OffAxisRangeUndoesTheForeshortening) {
  const cv::Size size(320, 240);
  const double f = 207.8, cx = 159.5, cy = 119.5;
  // on the axis depth and range agree
  EXPECT_NEAR(FaceJudge::OffAxisRange(1.0, cx, cy, size, f), 1.0, 1e-12);
  // 20 deg to the side: a face turned to the eye looks cos^2 narrower
  const double t = std::tan(20 * M_PI / 180);
  const double c2 = 1 / (1 + t * t);
  EXPECT_NEAR(FaceJudge::OffAxisRange(c2, cx + f * t, cy, size, f), 1.0, 1e-12);
  EXPECT_NEAR(FaceJudge::OffAxisRange(std::sqrt(c2), cx, cy - f * t, size, f), 1.0, 1e-12);
}

TEST(FaceDetectorTest, DistanceFromTheSkinWidth) {
  FaceConfig config;
  FaceJudge d(config);
  const double f = 200;
  EXPECT_NEAR(d.DistanceFromSkinM(f * 0.15 * config.skin_fraction, f), 1.0, 1e-12);
  EXPECT_NEAR(d.DistanceFromSkinM(f * 0.15 * config.skin_fraction / 2, f), 2.0, 1e-12);
}

// skin_within_window: the skin width's distance where the window allows it, else the nearest
// distance the window allows (a face whose skin joins a neighbour's, one cut by a hairline)
TEST(FaceDetectorTest, TheSkinDistanceIsKeptWithinWhatTheWindowAllows) {
  FaceConfig config;
  config.distance_from = DistanceSource::kSkinWithinWindow;
  FaceJudge d(config);
  const double f = 200, window_px = f * 0.15 * 0.55;  // a window spanning 0.55 of a face 1 m away
  const double near_m = config.window_fraction_min / 0.55, far_m = config.window_fraction_max / 0.55;
  const double skin_1m_px = f * 0.15 * config.skin_fraction;
  EXPECT_NEAR(d.DepthM(skin_1m_px, window_px, f), 1.0, 1e-12);
  EXPECT_NEAR(d.DepthM(skin_1m_px * 1.1, window_px, f), 1 / 1.1, 1e-12);
  EXPECT_NEAR(d.DepthM(skin_1m_px * 2.5, window_px, f), near_m, 1e-12);  // two faces' skin
  EXPECT_NEAR(d.DepthM(skin_1m_px * 0.5, window_px, f), far_m, 1e-12);   // half a face's
  config.distance_from = DistanceSource::kWindow;
  EXPECT_NEAR(FaceJudge(config).DepthM(skin_1m_px * 2.5, window_px, f), config.window_fraction / 0.55, 1e-12);
  config.distance_from = DistanceSource::kSkin;
  EXPECT_NEAR(FaceJudge(config).DepthM(skin_1m_px * 2.5, window_px, f), 1 / 2.5, 1e-12);
}

TEST(FaceDetectorTest, FaceCutByTheImageEdgeIsNoCandidate) {
  const cv::Mat img = cv::imread(test::kAstronautPath, cv::IMREAD_COLOR);
  if (img.empty()) GTEST_SKIP() << "astronaut.png missing";
  Perception perception(DefaultPerceptionConfig());
  cv::Mat face;
  cv::resize(img(cv::Rect(180, 62, 90, 104)), face, cv::Size(40, 46), 0, 0, cv::INTER_AREA);
  cv::Mat eye(240, 320, CV_8UC3, cv::Scalar(90, 110, 100));
  // the left 12 columns of the face lie outside the image
  face(cv::Rect(12, 0, 28, 46)).copyTo(eye(cv::Rect(0, 90, 28, 46)));
  EyeResult r;
  perception.ProcessEye(eye, Eye::kLeft, &r);
  int at_border = 0;
  for (const auto& c : r.face_candidates) at_border += c.verdict == CandidateVerdict::kAtBorder;
  EXPECT_GE(at_border, 1);
  for (const auto& p : r.percepts) EXPECT_NE(p.type, PerceptType::kFace);
  // wholly inside, the same face is found
  eye.setTo(cv::Scalar(90, 110, 100));
  face.copyTo(eye(cv::Rect(20, 90, 40, 46)));
  perception.ProcessEye(eye, Eye::kLeft, &r);
  int faces = 0;
  for (const auto& p : r.percepts) faces += p.type == PerceptType::kFace;
  EXPECT_EQ(faces, 1);
}

// skin_haar, the real images' detector: the cascade inside the skin region, its box reported as
// the template's window would lie on the face (window_fraction of the box's width, centred)
TEST(FaceDetectorTest, SkinHaarFindsTheAstronautWithATemplatesWindow) {
  const cv::Mat img = cv::imread(test::kAstronautPath, cv::IMREAD_COLOR);
  if (img.empty()) GTEST_SKIP() << test::kAstronautPath << " missing (python3-skimage)";
  PerceptionConfig config = LoadPerceptionConfig(test::SourcePath("config/perception.yaml"));
  config.face.detector = FaceDetectorKind::kSkinHaar;
  Perception perception(config);
  EyeResult r;
  perception.ProcessEye(img, Eye::kLeft, &r);
  const cv::Rect2d haar(177, 67, 93, 93);  // the peer's box on the whole photograph
  int faces = 0;
  for (const FaceCandidate& c : r.face_candidates) {
    if (c.verdict != CandidateVerdict::kFace) continue;
    ++faces;
    const cv::Point2d centre(c.match.x_px + 0.5 * c.match.width_px(), c.match.y_px + 0.5 * c.match.height_px());
    EXPECT_TRUE(haar.contains(centre));
    EXPECT_TRUE(cv::Rect2d(c.region_box).contains(centre)) << "a face of its own skin region";
    EXPECT_NEAR(c.match.width_px(), config.face.window_fraction * haar.width, 5.0);
    EXPECT_GE(c.match.score, config.face.skin_haar.min_neighbours) << "the cascade's detections";
  }
  EXPECT_EQ(faces, 1);
}

// skin_hog: dlib's detector inside the skin region, its square box (the face's width, from the
// eyebrows down) reported as the template's window, its top at the box's top
TEST(FaceDetectorTest, SkinHogFindsTheAstronautWithATemplatesWindow) {
  const cv::Mat img = cv::imread(test::kAstronautPath, cv::IMREAD_COLOR);
  if (img.empty()) GTEST_SKIP() << test::kAstronautPath << " missing (python3-skimage)";
  const PerceptionConfig config = ForCameraImages(LoadPerceptionConfig(test::SourcePath("config/perception.yaml")));
  ASSERT_EQ(config.face.detector, FaceDetectorKind::kSkinHog) << "the shipped camera detector";
  HogFaceDetector hog;
  hog.SetImage(img);
  std::vector<cv::Rect> whole;
  std::vector<double> scores;
  hog.DetectIn(cv::Rect(0, 0, img.cols, img.rows), config.face.skin_hog.min_face_px, 0.0, 0.0, &whole, &scores);
  ASSERT_EQ(whole.size(), 1u) << "the detector on the whole photograph";
  Perception perception(config);
  EyeResult r;
  perception.ProcessEye(img, Eye::kLeft, &r);
  int faces = 0;
  for (const FaceCandidate& c : r.face_candidates) {
    if (c.verdict != CandidateVerdict::kFace) continue;
    ++faces;
    const cv::Point2d centre(c.match.x_px + 0.5 * c.match.width_px(), c.match.y_px + 0.5 * c.match.height_px());
    EXPECT_TRUE(cv::Rect2d(whole[0]).contains(centre));
    EXPECT_TRUE(cv::Rect2d(c.region_box).contains(centre)) << "a face of its own skin region";
    // the skin region's box is searched at another offset: dlib's box may differ by a cell
    EXPECT_NEAR(c.match.width_px(), config.face.window_fraction * whole[0].width, 0.1 * whole[0].width);
    EXPECT_NEAR(c.match.y_px, whole[0].y, 0.1 * whole[0].width);
    EXPECT_GE(c.match.score, config.face.skin_hog.min_score) << "the classifier's score";
  }
  EXPECT_EQ(faces, 1);
}

TEST(FaceDetectorTest, TheSkinSearchesLookOnlyWhereTheSkinIs) {
  // the astronaut in grey: the cascade and dlib's detector on the whole image still find her,
  // but there is no skin region to search, so skin_haar and skin_hog report nothing (the crowd,
  // the dogs, the cars of the photo set)
  const cv::Mat colour = cv::imread(test::kAstronautPath, cv::IMREAD_COLOR);
  HaarFaceDetector haar;
  if (colour.empty() || !haar.loaded()) GTEST_SKIP() << "astronaut.png or the Haar cascade missing";
  cv::Mat grey, img;
  cv::cvtColor(colour, grey, cv::COLOR_BGR2GRAY);
  cv::cvtColor(grey, img, cv::COLOR_GRAY2BGR);
  ASSERT_EQ(haar.Detect(img).size(), 1u);
  HogFaceDetector hog;
  hog.SetImage(img);
  std::vector<cv::Rect> faces;
  std::vector<double> scores;
  hog.DetectIn(cv::Rect(0, 0, img.cols, img.rows), 40, 0.0, 0.0, &faces, &scores);
  ASSERT_EQ(faces.size(), 1u);
  PerceptionConfig config = ForCameraImages(LoadPerceptionConfig(test::SourcePath("config/perception.yaml")));
  for (const FaceDetectorKind kind : {FaceDetectorKind::kSkinHaar, FaceDetectorKind::kSkinHog}) {
    config.face.detector = kind;
    Perception perception(config);
    EyeResult r;
    perception.ProcessEye(img, Eye::kLeft, &r);
    EXPECT_TRUE(r.percepts.empty()) << Name(kind);
  }
}

TEST(FaceDetectorTest, OrangeDiscIsNoFace) {
  // a skin-coloured disc passes the colour rule and the shape checks; the template refuses it
  PerceptionConfig config = DefaultPerceptionConfig();
  Perception p(config);
  cv::Mat img(240, 320, CV_8UC3, test::kBackground);
  cv::circle(img, cv::Point(160, 120), 30, test::kSkin, cv::FILLED);
  EyeResult r;
  p.ProcessEye(img, Eye::kLeft, &r);
  ASSERT_FALSE(r.face_candidates.empty());
  EXPECT_EQ(r.face_candidates[0].verdict, CandidateVerdict::kRejected);
  EXPECT_TRUE(r.percepts.empty());
}

}  // namespace
}  // namespace mexi

namespace mexi {
namespace {

// the astronaut's face as the twin shows it: a picture 0.15 m across, cropped to the face
const cv::Rect kAstronautFaceCrop(180, 62, 90, 104);  // tools/extract_faces.py

TEST(FaceDetectorTest, WindowSpansTheConfiguredFractionOfTheFace) {
  const cv::Mat img = cv::imread(test::kAstronautPath, cv::IMREAD_COLOR);
  if (img.empty()) GTEST_SKIP() << "astronaut.png missing";
  const cv::Mat face = img(kAstronautFaceCrop);
  cv::Mat grey;
  cv::cvtColor(face, grey, cv::COLOR_BGR2GRAY);
  FaceConfig config;
  RatioTemplateFinder finder(config);
  const TemplateMatch m = finder.SearchGrey(grey, cv::Rect(0, 0, grey.cols, grey.rows),
                                            config.ratio_template.min_window_fraction * grey.cols);
  ASSERT_TRUE(m.accepted);
  const double fraction = m.width_px() / face.cols;
  std::printf("astronaut crop: window %.1f px of %d px = %.3f, score %.2f\n", m.width_px(), face.cols, fraction,
              m.score);
  EXPECT_NEAR(fraction, config.window_fraction, 0.08);
}

// the face picture pasted into an eye image at the size a 0.15 m face has at distance_m
TEST(FaceDetectorTest, DistanceOfAScaledFacePicture) {
  const cv::Mat img = cv::imread(test::kAstronautPath, cv::IMREAD_COLOR);
  if (img.empty()) GTEST_SKIP() << "astronaut.png missing";
  Perception perception(DefaultPerceptionConfig());
  const double f = perception.config().camera.FocalPx();
  // at 2 m a face is 16 px and its window 10 px, under one pixel per cell, and still found
  for (double distance_m : {0.5, 0.8, 1.2, 1.6, 2.0}) {
    const int w = static_cast<int>(std::lround(f * 0.15 / distance_m));
    const int h = static_cast<int>(std::lround(w * 104.0 / 90.0));
    cv::Mat eye(240, 320, CV_8UC3, cv::Scalar(90, 110, 100));
    cv::Mat face;
    cv::resize(img(kAstronautFaceCrop), face, cv::Size(w, h), 0, 0, cv::INTER_AREA);
    const cv::Rect where(150 - w / 2, 110 - h / 2, w, h);
    face.copyTo(eye(where));
    EyeResult r;
    perception.ProcessEye(eye, Eye::kLeft, &r);
    const Percept* best = nullptr;
    for (const auto& p : r.percepts) {
      if (p.type == PerceptType::kFace && (!best || p.strength > best->strength)) best = &p;
    }
    if (best == nullptr) {
      for (const auto& c : r.face_candidates) {
        std::printf("  candidate %d,%d %dx%d verdict %d score %.2f\n", c.region_box.x, c.region_box.y,
                    c.region_box.width, c.region_box.height, static_cast<int>(c.verdict), c.match.score);
      }
    }
    ASSERT_NE(best, nullptr) << distance_m << " m, face " << w << " px";
    std::printf("face at %.2f m (%d px): distance %.2f m, strength %.2f\n", distance_m, w, best->distance_m,
                best->strength);
    EXPECT_NEAR(best->distance_m, distance_m, 0.2 * distance_m);
    EXPECT_TRUE(where.contains(cv::Point(static_cast<int>(best->image_x_px), static_cast<int>(best->image_y_px))));
    EXPECT_NEAR(best->strength, perception.config().face.strength.Strength(best->distance_m), 1e-12);
  }
}

}  // namespace
}  // namespace mexi

namespace mexi {
namespace {

FaceCandidate AcceptedAt(double x, double y, double width) {
  FaceCandidate c;
  c.verdict = CandidateVerdict::kFace;
  c.strength = 0.7;
  c.match.valid = c.match.accepted = true;
  c.match.x_px = x;
  c.match.y_px = y;
  c.match.cell_px = width / kTemplateCols;
  return c;
}

TEST(FaceDetectorTest, TwoEyesAreNotTwoFaces) {
  FaceJudge judge(DefaultPerceptionConfig().face);
  std::vector<FaceCandidate> c = {
      AcceptedAt(100, 100, 98),  // the face
      AcceptedAt(115, 125, 28),  // its left eye, inside it
      AcceptedAt(205, 120, 28),  // beside it, within half its width
      AcceptedAt(400, 100, 28),  // far away: another (small) face
      AcceptedAt(10, 100, 84),   // a neighbour about as big: another face
  };
  judge.DropPartsOfBiggerFaces(&c);
  EXPECT_EQ(c[0].verdict, CandidateVerdict::kFace);
  EXPECT_EQ(c[1].verdict, CandidateVerdict::kDuplicate);
  EXPECT_EQ(c[1].strength, 0.0);
  EXPECT_EQ(c[2].verdict, CandidateVerdict::kDuplicate);
  EXPECT_EQ(c[3].verdict, CandidateVerdict::kFace);
  EXPECT_EQ(c[4].verdict, CandidateVerdict::kFace);
}

// a collage of portraits shows every face up to max_faces, the best first; a face over
// another is one face
TEST(FaceDetectorTest, OverlappingFacesAreOneAndOnlyTheBestMaxFacesAreKept) {
  FaceConfig config = DefaultPerceptionConfig().face;
  config.max_faces = 3;
  FaceJudge judge(config);
  std::vector<FaceCandidate> c;
  for (int k = 0; k < 5; ++k) {
    c.push_back(AcceptedAt(100.0 * k, 0, 80));
    c.back().match.score = 0.9 + 0.01 * k;  // the rightmost best
  }
  c.push_back(AcceptedAt(410, 10, 80));  // over the best face, scoring lower
  c.back().match.score = 0.85;
  judge.DropOverlappingFaces(&c);
  EXPECT_EQ(c[5].verdict, CandidateVerdict::kDuplicate);
  for (int k : {2, 3, 4}) EXPECT_EQ(c[k].verdict, CandidateVerdict::kFace) << k;
  for (int k : {0, 1}) {
    EXPECT_EQ(c[k].verdict, CandidateVerdict::kOverMaxFaces) << k;
    EXPECT_EQ(c[k].strength, 0.0);
  }
  EXPECT_EQ(Name(c[0].verdict), "over_max_faces");
}

// an LFW face (78, of the held-out half) as the twin's left eye renders it 1.0 m away, the rest
// of the image flattened: the crop cuts the forehead, so the template's forehead cells lie on
// the wall above the print, outside the skin region; the taller look finds it
TEST(FaceDetectorTest, AFaceWhoseForeheadLiesAboveItsSkinIsFoundOnTheTallerLook) {
  const cv::Mat eye = cv::imread(test::SourcePath("tests/data/forehead_above_lfw078_1.0m.png"), cv::IMREAD_COLOR);
  ASSERT_FALSE(eye.empty());
  PerceptionConfig config = DefaultPerceptionConfig();
  Perception found(config, CameraIntrinsics{eye.cols, eye.rows, 60.0});
  EyeResult r;
  found.ProcessEye(eye, Eye::kLeft, &r);
  ASSERT_EQ(r.percepts.size(), 1u);
  EXPECT_EQ(r.percepts[0].type, PerceptType::kFace);
  EXPECT_NEAR(r.percepts[0].image_x_px, 173, 4);  // the print's middle
  EXPECT_NEAR(r.percepts[0].distance_m, 1.0, 0.25);
  for (const auto& c : r.face_candidates) {
    if (c.verdict == CandidateVerdict::kFace) {
      EXPECT_GE(c.match.score, config.face.ratio_template.above_accept_score);
      EXPECT_LT(c.match.y_px, c.region_box.y) << "the window reaches above the skin region";
    }
  }
  config.face.ratio_template.above_fraction = 0;
  config.face.ratio_template.small_black_level_percentile = 0;  // the levelled look, which finds it too
  Perception missed(config, CameraIntrinsics{eye.cols, eye.rows, 60.0});
  missed.ProcessEye(eye, Eye::kLeft, &r);
  EXPECT_TRUE(r.percepts.empty()) << "without it the window must stay 80 % inside the skin";
}

// the face candidates of one eye image (a rendered left eye) under `config`
std::vector<FaceCandidate> CandidatesOf(const cv::Mat& eye, const PerceptionConfig& config) {
  Perception perception(config, CameraIntrinsics{eye.cols, eye.rows, 60.0});
  EyeResult r;
  perception.ProcessEye(eye, Eye::kLeft, &r);
  return r.face_candidates;
}

// an LFW face (40, of the tuned half) as the twin's left eye renders it 2.0 m away, the rest of
// the image flattened: a 4 px window in a corner of its 12 px print outscores the face's own, and
// was then refused as too far; windows too narrow for a face within max_distance_m are not searched
TEST(FaceDetectorTest, ASmallFaceIsNotOutscoredByAWindowTooFarToReport) {
  const cv::Mat eye = cv::imread(test::SourcePath("tests/data/small_face_lfw040_2.0m.png"), cv::IMREAD_COLOR);
  ASSERT_FALSE(eye.empty());
  const auto best_window = [&](const PerceptionConfig& config) {
    FaceCandidate best;
    for (const auto& c : CandidatesOf(eye, config)) {
      if (c.match.valid && (!best.match.valid || c.match.score > best.match.score)) best = c;
    }
    return best;
  };
  PerceptionConfig config = DefaultPerceptionConfig();
  const FaceCandidate found = best_window(config);
  ASSERT_EQ(found.verdict, CandidateVerdict::kFace);
  EXPECT_NEAR(found.match.x_px + 0.5 * found.match.width_px(), 162, 3);  // the print's middle, 158..166
  EXPECT_NEAR(found.distance_m, 2.0, 0.5);
  const double far_window_px = FaceJudge(config.face).WindowPx(config.face.max_distance_m, 207.8);
  EXPECT_GE(found.match.width_px(), far_window_px);
  config.face.max_distance_m = 100;  // every window searched, as before
  const FaceCandidate tiny = best_window(config);
  ASSERT_TRUE(tiny.match.valid);
  EXPECT_LT(tiny.match.width_px(), far_window_px) << "a window a face 3 m away could not have";
  EXPECT_GT(tiny.match.score, found.match.score);
  EXPECT_GT(tiny.distance_m, 3.0);
}

// an LFW face (72, of the held-out half) as the twin's left eye renders it 1.5 m away, the rest
// of the image flattened: its 23 px print is too washed out for the template at 0.8 (the first
// look scores it at least small_first_look_score), and the second look, with its black level
// taken off, finds it
TEST(FaceDetectorTest, ASmallWashedOutFaceIsFoundOnTheSecondLook) {
  const cv::Mat eye = cv::imread(test::SourcePath("tests/data/small_face_lfw072_1.5m.png"), cv::IMREAD_COLOR);
  ASSERT_FALSE(eye.empty());
  const auto faces = [&](const PerceptionConfig& config, TemplateMatch* match) {
    int n = 0;
    for (const auto& c : CandidatesOf(eye, config)) {
      if (c.verdict == CandidateVerdict::kFace) {
        ++n;
        *match = c.match;
      }
    }
    return n;
  };
  PerceptionConfig config = DefaultPerceptionConfig();
  TemplateMatch m;
  ASSERT_EQ(faces(config, &m), 1);
  EXPECT_GE(m.score, config.face.ratio_template.small_accept_score);
  EXPECT_NEAR(m.x_px + 0.5 * m.width_px(), 165, 4);  // the print's middle, 158..172
  EXPECT_NEAR(m.y_px + 0.5 * m.height_px(), 118, 4);
  config.face.ratio_template.small_black_level_percentile = 0;
  EXPECT_EQ(faces(config, &m), 0) << "one look only";
  config = DefaultPerceptionConfig();
  config.face.ratio_template.small_first_look_score = 0.95;
  EXPECT_EQ(faces(config, &m), 0) << "the second look rescues only what the first nearly took";
  config = DefaultPerceptionConfig();
  config.face.ratio_template.small_below_px = 16;
  EXPECT_EQ(faces(config, &m), 0) << "a print wider than small_below_px gets one look";
}

// an LFW face (79, of the held-out half) rendered 1.5 m away, the rest of the image flattened:
// small and washed out, and its forehead above its skin region; only the levelled look grown
// upwards finds it
TEST(FaceDetectorTest, ASmallWashedOutFaceWithItsForeheadAboveTheSkinIsFoundLevelledAndTaller) {
  const cv::Mat eye = cv::imread(test::SourcePath("tests/data/small_face_lfw079_1.5m.png"), cv::IMREAD_COLOR);
  ASSERT_FALSE(eye.empty());
  const auto face = [&](const PerceptionConfig& config) {
    FaceCandidate found;
    for (const auto& c : CandidatesOf(eye, config)) {
      if (c.verdict == CandidateVerdict::kFace) found = c;
    }
    return found;
  };
  PerceptionConfig config = DefaultPerceptionConfig();
  const FaceCandidate found = face(config);
  ASSERT_EQ(found.verdict, CandidateVerdict::kFace);
  EXPECT_NEAR(found.match.x_px + 0.5 * found.match.width_px(), 166, 4);  // the print's middle, 156..176
  EXPECT_LT(found.match.y_px, found.region_box.y) << "the window reaches above the skin region";
  EXPECT_GE(found.match.score, config.face.ratio_template.above_accept_score);
  config.face.ratio_template.above_fraction = 0;
  EXPECT_NE(face(config).verdict, CandidateVerdict::kFace) << "levelled, not grown";
  config = DefaultPerceptionConfig();
  config.face.ratio_template.small_black_level_percentile = 0;
  EXPECT_NE(face(config).verdict, CandidateVerdict::kFace) << "grown, not levelled";
}

}  // namespace
}  // namespace mexi
