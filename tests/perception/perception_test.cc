#include "perception/perception.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/input_error.h"
#include "perception/test_util.h"

namespace mexi {
namespace {

// an eye view: the toy left of centre, Tux right of it, the astronaut's face (if installed)
// near the top; `shift_px` moves everything sideways (the other eye's parallax)
cv::Mat Scene(int shift_px, const cv::Mat& face_photo) {
  cv::Mat img(240, 320, CV_8UC3, cv::Scalar(90, 110, 100));
  cv::circle(img, cv::Point(70 + shift_px, 150), 10, test::kToyA, cv::FILLED);
  cv::circle(img, cv::Point(70 + shift_px, 170), 10, test::kToyB, cv::FILLED);
  const cv::Point c(250 + shift_px, 160);
  const int h = 70;
  cv::ellipse(img, c, cv::Size(h * 3 / 10, h / 2), 0, 0, 360, test::kBlack, cv::FILLED);
  cv::ellipse(img, c + cv::Point(0, h / 10), cv::Size(h / 5, h * 3 / 10), 0, 0, 360, test::kWhite, cv::FILLED);
  cv::ellipse(img, c + cv::Point(0, -h * 3 / 10), cv::Size(6, 3), 0, 0, 360, test::kYellow, cv::FILLED);
  if (!face_photo.empty()) {
    cv::Mat face;
    cv::resize(face_photo(cv::Rect(180, 62, 90, 104)), face, cv::Size(40, 46), 0, 0, cv::INTER_AREA);
    face.copyTo(img(cv::Rect(140 + shift_px, 20, 40, 46)));
  }
  return img;
}

TEST(PerceptionTest, BothEyesFuseIntoOnePerceptPerObject) {
  const cv::Mat photo = cv::imread(test::kAstronautPath, cv::IMREAD_COLOR);
  Perception perception(LoadPerceptionConfig(test::SourcePath("config/perception.yaml")));
  SoundInput sound;
  sound.sources.push_back({{1.0, 1.0, 0.5}, 0.8, true});
  PerceptFrame frame;
  perception.Process(Scene(0, photo), Scene(-4, photo), sound, SensorPoses{}, &frame);

  EXPECT_EQ(test::CountPercepts(frame, PerceptType::kToy), 1);
  EXPECT_EQ(test::CountPercepts(frame, PerceptType::kTux), 1);
  EXPECT_EQ(test::CountPercepts(frame, PerceptType::kNoise), 1);
  if (!photo.empty()) {
    EXPECT_EQ(test::CountPercepts(frame, PerceptType::kFace), 1);
  }
  for (const Percept& p : frame.percepts) {
    EXPECT_GE(p.strength, 0.0);
    EXPECT_LE(p.strength, 1.0);
    if (p.type == PerceptType::kNoise) {
      EXPECT_GT(p.azimuth_rad, 0.0);  // the sound is to the left
      continue;
    }
    EXPECT_EQ(p.eye, Eye::kBoth) << Name(p.type);
    EXPECT_TRUE(std::isfinite(p.distance_m));
  }
  const Percept* toy = frame.Strongest(PerceptType::kToy);
  const Percept* tux = frame.Strongest(PerceptType::kTux);
  ASSERT_TRUE(toy && tux);
  // image left of centre = the head's left = azimuth > 0; below centre = elevation < 0
  EXPECT_GT(toy->azimuth_rad, 0.0);
  EXPECT_LT(tux->azimuth_rad, 0.0);
  EXPECT_LT(toy->elevation_rad, 0.0);
  // pinhole: azimuth = atan((cx - u) / f), averaged over the eyes (u = 70 and 66)
  const double f = perception.config().camera.FocalPx();
  EXPECT_NEAR(toy->azimuth_rad, 0.5 * (std::atan2(159.5 - 70, f) + std::atan2(159.5 - 66, f)), 0.01);
  // the per-eye results stay for overlays
  EXPECT_FALSE(perception.left().regions.empty());
  EXPECT_EQ(perception.left().toys.size(), 1u);
  EXPECT_EQ(perception.right().tuxes.size(), 1u);
  EXPECT_GT(perception.mic_levels().left, perception.mic_levels().right);
}

TEST(PerceptionTest, EyePoseTurnsTheDirection) {
  Perception perception(DefaultPerceptionConfig());
  PerceptFrame frame;
  perception.Process(Scene(0, cv::Mat()), cv::Mat(), SoundInput{}, SensorPoses{}, &frame);
  const Percept* toy = frame.Strongest(PerceptType::kToy);
  ASSERT_NE(toy, nullptr);
  EXPECT_EQ(toy->eye, Eye::kLeft);  // only the left eye saw it
  const double az = toy->azimuth_rad;
  perception.Process(Scene(0, cv::Mat()), cv::Mat(), SoundInput{}, SensorPoses{{0.2, -0.1}, {0.2, -0.1}, {}}, &frame);
  toy = frame.Strongest(PerceptType::kToy);
  ASSERT_NE(toy, nullptr);
  EXPECT_NEAR(toy->azimuth_rad, az + 0.2, 1e-12);
  EXPECT_EQ(test::CountPercepts(frame, PerceptType::kNoise), 0);
}

// the head's directions are taken from the eyes' midpoint: each eye, turned or not, places a
// point 0.9 m straight ahead of the midpoint straight ahead, though it sees it 0.05 rad aside
TEST(PerceptionTest, EachEyeGivesTheDirectionFromTheEyesMidpoint) {
  const cv::Size size(320, 240);
  const double focal_px = 120 / std::tan(30.0 * std::numbers::pi / 180.0);
  const double cx = 0.5 * (size.width - 1), cy = 0.5 * (size.height - 1);
  const double target[3] = {0.9, 0.0, 0.1};
  for (const double side : {1.0, -1.0}) {
    for (const double yaw : {0.0, 0.25}) {
      const EyePlacement eye{{0.0, side * 0.045, 0.0}, 0.027};
      const EyePose pose{yaw, -0.05};
      // the point as this eye's camera sees it: a ray and the range along it
      const double lens[3] = {0.027 * std::cos(-0.05) * std::cos(yaw),
                              side * 0.045 + 0.027 * std::cos(-0.05) * std::sin(yaw), 0.027 * std::sin(-0.05)};
      const double dx = target[0] - lens[0], dy = target[1] - lens[1], dz = target[2] - lens[2];
      const double az = std::atan2(dy, dx), el = std::atan2(dz, std::hypot(dx, dy));
      Percept p;
      p.distance_m = std::sqrt(dx * dx + dy * dy + dz * dz);
      HeadDirection(cx - focal_px * std::tan(az - yaw), cy - focal_px * std::tan(el + 0.05), size, focal_px, pose, eye,
                    &p);
      EXPECT_NEAR(p.azimuth_rad, 0.0, 1e-9) << side << " " << yaw;
      EXPECT_NEAR(p.elevation_rad, std::atan2(0.1, 0.9), 1e-9);
      EXPECT_NEAR(p.distance_m, std::hypot(0.9, 0.1), 1e-9);
      // without its place the eye's own angle is the percept's
      Percept lone;
      lone.distance_m = p.distance_m;
      HeadDirection(cx - focal_px * std::tan(az - yaw), cy - focal_px * std::tan(el + 0.05), size, focal_px, pose,
                    EyePlacement{}, &lone);
      EXPECT_NEAR(lone.azimuth_rad, az, 1e-9);
      EXPECT_GT(std::abs(lone.azimuth_rad), 0.04);
    }
  }
}

TEST(PerceptionTest, FarApartDetectionsStaySeparate) {
  // the toy in different places in the two eyes: two objects, one per eye
  Perception perception(DefaultPerceptionConfig());
  PerceptFrame frame;
  perception.Process(Scene(0, cv::Mat()), Scene(150, cv::Mat()), SoundInput{}, SensorPoses{}, &frame);
  int left = 0, right = 0;
  for (const auto& p : frame.percepts) {
    if (p.type != PerceptType::kToy) continue;
    left += p.eye == Eye::kLeft;
    right += p.eye == Eye::kRight;
  }
  EXPECT_EQ(left, 1);
  EXPECT_EQ(right, 1);
}

TEST(PerceptionTest, OverlayDrawsOnTheImage) {
  Perception perception(DefaultPerceptionConfig());
  PerceptFrame frame;
  const cv::Mat img = Scene(0, cv::imread(test::kAstronautPath, cv::IMREAD_COLOR));
  perception.Process(img, img, SoundInput{}, SensorPoses{}, &frame);
  cv::Mat drawn = img.clone();
  DrawOverlay(drawn, perception.left());
  cv::Mat diff;
  cv::absdiff(drawn, img, diff);
  cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
  EXPECT_GT(cv::countNonZero(diff), 200);
  // the toy's box is drawn in magenta
  const auto& toy = perception.left().toys.at(0).box;
  EXPECT_EQ(drawn.at<cv::Vec3b>(toy.y, toy.x + toy.width / 2), cv::Vec3b(255, 0, 255));
  cv::imwrite(std::string(MEXI_BINARY_DIR) + "/perception_overlay.png", drawn);
  // --debug adds the regions and candidates: far more drawn than the percepts alone
  cv::Mat debug = img.clone();
  DrawOverlay(debug, perception.left(), OverlayDetail::kDebug);
  cv::Mat debug_diff;
  cv::absdiff(debug, img, debug_diff);
  cv::cvtColor(debug_diff, debug_diff, cv::COLOR_BGR2GRAY);
  EXPECT_GT(cv::countNonZero(debug_diff), cv::countNonZero(diff) + 200);
}

// a collage: a row of small faces side by side in a large photograph, and one big face; each
// label stays near its box, inside the image, and covers no other label
TEST(PerceptionTest, LabelsOfFacesSideBySideCoverNoOtherLabel) {
  const cv::Size size(1200, 900);
  std::vector<Percept> percepts;
  const auto face = [](int x, int y, int w) {
    Percept p;
    p.type = PerceptType::kFace;
    p.box_x = x;
    p.box_y = y;
    p.box_w = w;
    p.box_h = w * 8 / 7;
    p.strength = 0.85;
    p.distance_m = 1.12;
    return p;
  };
  for (int k = 0; k < 8; ++k) percepts.push_back(face(20 + 70 * k, 300, 60));
  percepts.push_back(face(900, 10, 250));              // at the top: its label goes below
  percepts.push_back(face(size.width - 40, 600, 40));  // at the right edge
  const std::vector<PerceptLabel> labels = PlacePerceptLabels(size, percepts);
  ASSERT_EQ(labels.size(), percepts.size());
  const double image_font = size.height / 600.0;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const cv::Rect& l = labels[i].box;
    EXPECT_EQ(l & cv::Rect(cv::Point(), size), l) << "label " << i << " leaves the image";
    EXPECT_LT(std::abs(l.x - percepts[i].box_x), l.width) << "label " << i << " is near its box";
    for (std::size_t j = 0; j < i; ++j) EXPECT_EQ((l & labels[j].box).area(), 0) << i << " covers " << j;
  }
  EXPECT_LT(labels[0].font, 0.5 * image_font) << "a small face's label is smaller than the image's";
  EXPECT_DOUBLE_EQ(labels[8].font, image_font) << "a big face's label keeps the image's size";
  EXPECT_GT(labels[8].box.y, percepts[8].box_y + percepts[8].box_h);
  EXPECT_NE(labels[0].text.find("face 0.85 1.12m"), std::string::npos);
}

// two frames' percepts (of the same size) are the same, bit for bit; returns the faces among them
int ExpectSamePercepts(const PerceptFrame& a, const PerceptFrame& b) {
  int faces = 0;
  for (std::size_t i = 0; i < a.percepts.size() && i < b.percepts.size(); ++i) {
    const Percept &p = a.percepts[i], &q = b.percepts[i];
    EXPECT_EQ(p.type, q.type);
    EXPECT_EQ(p.eye, q.eye);
    EXPECT_EQ(p.strength, q.strength);
    EXPECT_EQ(p.azimuth_rad, q.azimuth_rad);
    EXPECT_EQ(p.elevation_rad, q.elevation_rad);
    EXPECT_EQ(p.box_x, q.box_x);
    EXPECT_EQ(p.box_w, q.box_w);
    if (std::isfinite(p.distance_m) || std::isfinite(q.distance_m)) {
      EXPECT_EQ(p.distance_m, q.distance_m);
    }
    faces += p.type == PerceptType::kFace;
  }
  return faces;
}

TEST(PerceptionTest, ParallelEyesGiveTheSamePerceptsAsOneAfterTheOther) {
  const cv::Mat photo = cv::imread(test::kAstronautPath, cv::IMREAD_COLOR);
  const PerceptionConfig config = LoadPerceptionConfig(test::SourcePath("config/perception.yaml"));
  Perception serial(config, config.camera), parallel(config, config.camera, PerceptionExecution{true});
  ASSERT_FALSE(serial.parallel_eyes());
  ASSERT_TRUE(parallel.parallel_eyes());
  SoundInput sound;
  sound.sources.push_back({{1.0, 1.0, 0.5}, 0.8, true});
  PerceptFrame a, b;
  const cv::Mat black = cv::Mat::zeros(240, 320, CV_8UC3);
  int faces = 0;
  // scenes moving across the view, an eye that goes black now and then
  for (int k = 0; k < 12; ++k) {
    const cv::Mat left = k % 5 == 4 ? black : Scene(3 * k - 20, photo), right = Scene(3 * k - 24, photo);
    serial.Process(left, right, sound, SensorPoses{}, &a);
    parallel.Process(left, right, sound, SensorPoses{}, &b);
    ASSERT_EQ(a.percepts.size(), b.percepts.size()) << "tick " << k;
    faces += ExpectSamePercepts(a, b);
    EXPECT_EQ(serial.left().fault, parallel.left().fault);
    EXPECT_EQ(serial.left().regions.size(), parallel.left().regions.size());
    EXPECT_EQ(serial.right().face_candidates.size(), parallel.right().face_candidates.size());
  }
  EXPECT_EQ(serial.rejected_frames(FrameFault::kBlack), 2u);
  EXPECT_EQ(parallel.rejected_frames(FrameFault::kBlack), 2u);
  if (!photo.empty()) {
    EXPECT_GT(faces, 0);
  }
}

TEST(PerceptionTest, OneImageForBothEyesIsSeenByEachFromItsPlace) {
  // hardware mode's one camera gives both eyes the same image: looked at once, it gives the
  // percepts of two looks at two copies, each eye's directions from its own place and pose;
  // with the template on the scene and with the camera detector on the astronaut's photograph
  // (its middle 4:3, as a camera frames it)
  const cv::Mat photo = cv::imread(test::kAstronautPath, cv::IMREAD_COLOR);
  if (photo.empty()) GTEST_SKIP() << test::kAstronautPath << " missing (python3-skimage)";
  const PerceptionConfig shipped = LoadPerceptionConfig(test::SourcePath("config/perception.yaml"));
  cv::Mat camera_frame;
  cv::resize(photo(cv::Rect(0, 64, 512, 384)), camera_frame, cv::Size(320, 240), 0, 0, cv::INTER_AREA);
  for (const bool real : {false, true}) {
    const PerceptionConfig config = real ? ForCameraImages(shipped) : shipped;
    HeadSensors head;
    head.eye = config.camera;
    head.left_eye = {{0.0, 0.045, 0.0}, 0.027};
    head.right_eye = {{0.0, -0.045, 0.0}, 0.027};
    Perception once(config, head), twice(config, head);
    PerceptFrame a, b;
    int faces = 0;
    for (int k = 0; k < 6; ++k) {
      const cv::Mat img = real ? camera_frame : Scene(10 * k - 20, photo);
      const SensorPoses poses{{0.1, -0.05}, {0.12, -0.04}, {}};
      once.Process(img, img, SoundInput{}, poses, &a);
      twice.Process(img, img.clone(), SoundInput{}, poses, &b);
      ASSERT_EQ(a.percepts.size(), b.percepts.size()) << "tick " << k;
      faces += ExpectSamePercepts(a, b);
      ASSERT_EQ(once.right().percepts.size(), twice.right().percepts.size());
      for (std::size_t i = 0; i < once.right().percepts.size(); ++i) {
        EXPECT_EQ(once.right().percepts[i].eye, Eye::kRight);
        EXPECT_EQ(once.right().percepts[i].azimuth_rad, twice.right().percepts[i].azimuth_rad);
        EXPECT_EQ(once.right().percepts[i].distance_m, twice.right().percepts[i].distance_m);
        EXPECT_NE(once.right().percepts[i].azimuth_rad, once.left().percepts[i].azimuth_rad);
      }
      EXPECT_EQ(once.right().face_candidates.size(), twice.right().face_candidates.size());
    }
    EXPECT_GT(faces, 0) << Name(config.face.detector);
  }
}

TEST(PerceptionTest, InvalidConfigThrowsAtConstruction) {
  PerceptionConfig c = DefaultPerceptionConfig();
  c.color_classes.erase(c.color_classes.begin());  // no tux_yellow
  EXPECT_THROW(Perception{c}, InputError);
  EXPECT_THROW(Perception::FromFile("/nonexistent.yaml"), InputError);
}

}  // namespace
}  // namespace mexi
