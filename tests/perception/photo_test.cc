// Real photographs from Debian packages with hand-annotated faces (tests/data/photos.yaml), run
// through the pipeline `mexi perceive` runs (Perception::ProcessEye, the camera's field of view
// 60 degrees, the real images' face detector), and through the paper's ratio template. The
// target is every colour face at least 40 px wide found and no percept of a type a photo does
// not show, nor a face off its annotated faces. It is not met on every photograph: faces marked
// `missed` and a photo's `known_false` percepts are what the real images' detector gets wrong,
// `template_missed` and `template_false` the template's (docs/perception.md, "Real
// photographs"); any other miss or false percept fails, and a marked face that is found is
// reported so that its mark can go.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "perception/faces/blazeface_detector.h"
#include "perception/faces/face_verifier.h"
#include "perception/faces/haar_face_detector.h"
#include "perception/perception.h"
#include "perception/photo_annotations.h"
#include "perception/test_util.h"

namespace mexi {
namespace {

using Face = AnnotatedFace;
using Photo = AnnotatedPhoto;

std::vector<Photo> LoadPhotos() { return LoadAnnotatedPhotos(test::SourcePath("tests/data/photos.yaml")); }

// a detector's marks in tests/data/photos.yaml
struct Marks {
  bool Face::*missed;
  int Photo::*known_false;
};

// `config` on every installed photograph: each counted face not marked missed is found, and no
// photograph has more false percepts than it is marked with
PhotoTally CheckEveryPhoto(const PerceptionConfig& config, const Marks& marks) {
  int looked_at = 0, marked_missed = 0, known_false = 0, false_percepts = 0;
  PhotoTally tally;
  for (const Photo& photo : LoadPhotos()) {
    const cv::Mat image = cv::imread(photo.file, cv::IMREAD_COLOR);
    if (image.empty()) continue;  // its package is not installed
    ++looked_at;
    Perception perception(config, CameraIntrinsics{image.cols, image.rows, 60.0});
    EyeResult r;
    perception.ProcessEye(image, Eye::kLeft, &r);
    int false_here = 0;  // percepts of a type the photo does not show, then faces off its faces
    for (const Percept& p : r.percepts) {
      if (p.type != PerceptType::kFace && !photo.Shows(p.type)) {
        ++false_here;
        std::printf("%s: a false %s (%.2f) at %d,%d %dx%d\n", photo.file.c_str(), std::string(Name(p.type)).c_str(),
                    p.strength, p.box_x, p.box_y, p.box_w, p.box_h);
      }
    }
    const PhotoScore scored = ScoreFaces(photo, FaceBoxes(r.percepts));
    tally.Add(photo, scored);
    for (const cv::Rect2d& d : scored.off) {
      ++false_here;
      std::printf("%s: a false face at %.0f,%.0f %.0fx%.0f\n", photo.file.c_str(), d.x, d.y, d.width, d.height);
    }
    const int known = photo.*marks.known_false;
    false_percepts += false_here;
    known_false += known;
    EXPECT_LE(false_here, known) << photo.file << ": " << false_here << " false percepts";
    if (false_here < known) {
      std::printf("%s: %d false percepts, %d known: lower its mark\n", photo.file.c_str(), false_here, known);
    }
    for (std::size_t f = 0; f < photo.faces.size(); ++f) {
      const Face& face = photo.faces[f];
      const bool found = scored.hits[f] > 0, missed = face.*marks.missed;
      std::printf("%s: face at %d,%d %dx%d %s%s\n", photo.file.c_str(), face.box.x, face.box.y, face.box.width,
                  face.box.height, found ? "found" : "missed", face.grey ? " (grey photograph)" : "");
      if (!face.Counted()) continue;
      marked_missed += missed;
      if (missed && found) std::printf("  marked missed but found: remove its mark\n");
      EXPECT_TRUE(found || missed) << photo.file << ": the face at " << face.box.x << "," << face.box.y << " is missed";
    }
  }
  if (looked_at == 0) return tally;
  std::printf("%d photographs: %d of %d colour faces >= 40 px found (%d marked missed), %d false percepts (%d known)\n",
              looked_at, tally.found, tally.counted, marked_missed, false_percepts, known_false);
  return tally;
}

// what `mexi perceive` and `mexi live --camera` run: face.camera_detector (skin_hog as shipped)
TEST(PhotoTest, EveryColourFaceOf40PxNotMarkedMissedIsFoundAndNothingFalseBeyondTheKnown) {
  const PerceptionConfig config = ForCameraImages(LoadPerceptionConfig(test::SourcePath("config/perception.yaml")));
  ASSERT_EQ(config.face.detector, FaceDetectorKind::kSkinHog) << "the shipped camera detector";
  const PhotoTally ours = CheckEveryPhoto(config, {&Face::missed, &Photo::known_false});
  if (ours.counted == 0) GTEST_SKIP() << "no photograph's package is installed (tools/setup.sh installs them)";
  // the peers on the same photographs, for the figures beside ours
  HaarFaceDetector haar;
  BlazeFaceDetector blazeface(test::SourcePath(kBlazeFaceModelRelPath));
  PhotoTally haar_tally, blazeface_tally;
  for (const Photo& photo : LoadPhotos()) {
    const cv::Mat image = cv::imread(photo.file, cv::IMREAD_COLOR);
    if (image.empty()) continue;
    if (haar.loaded()) {
      std::vector<cv::Rect2d> boxes;
      for (const cv::Rect& b : haar.Detect(image)) boxes.emplace_back(b);
      haar_tally.Add(photo, ScoreFaces(photo, boxes));
    }
    if (blazeface.loaded()) {
      std::vector<cv::Rect2d> boxes;
      for (const BlazeFaceDetection& d : blazeface.Detect(image)) boxes.push_back(d.box);
      blazeface_tally.Add(photo, ScoreFaces(photo, boxes));
    }
  }
  if (haar.loaded()) {
    std::printf("  Haar: %d of %d found, %d false faces\n", haar_tally.found, haar_tally.counted,
                haar_tally.false_faces);
    // the skin regions keep the detector off the crowd, the dogs and the cars
    EXPECT_LT(ours.false_faces, haar_tally.false_faces);
    EXPECT_GE(ours.found, haar_tally.found);
  }
  if (blazeface.loaded()) {
    std::printf("  BlazeFace: %d of %d found, %d false faces\n", blazeface_tally.found, blazeface_tally.counted,
                blazeface_tally.false_faces);
  }
}

// the paper's ratio template (face.detector, every scenario's) on the same photographs
TEST(PhotoTest, WithTheRatioTemplateOnlyTheFacesMarkedForItAreMissed) {
  const PerceptionConfig config = LoadPerceptionConfig(test::SourcePath("config/perception.yaml"));
  ASSERT_EQ(config.face.detector, FaceDetectorKind::kRatioTemplate);
  const PhotoTally ours = CheckEveryPhoto(config, {&Face::template_missed, &Photo::template_false});
  if (ours.counted == 0) GTEST_SKIP() << "no photograph's package is installed (tools/setup.sh installs them)";
}

// the verifier (config/face_verifier.yaml, off in the shipped config; docs/perception.md, 2.6)
// on the same photographs: half the false faces, and faces joined to their necks or
// neighbours found in the regions the shape checks refuse
TEST(PhotoTest, TheVerifierHalvesTheFalseFacesAndFindsMoreFaces) {
  PerceptionConfig config = LoadPerceptionConfig(test::SourcePath("config/perception.yaml"));
  ASSERT_TRUE(config.face.verifier.model.empty()) << "the shipped config has it off";
  PhotoTally off, on;
  for (const Photo& photo : LoadPhotos()) {
    const cv::Mat image = cv::imread(photo.file, cv::IMREAD_COLOR);
    if (image.empty()) GTEST_SKIP() << photo.file << " is not installed (tools/setup.sh installs it)";
    for (PhotoTally* tally : {&off, &on}) {
      config.face.verifier.model = tally == &on ? test::SourcePath(kFaceVerifierModelRelPath) : "";
      Perception perception(config, CameraIntrinsics{image.cols, image.rows, 60.0});
      EyeResult r;
      perception.ProcessEye(image, Eye::kLeft, &r);
      tally->Add(photo, ScoreFaces(photo, FaceBoxes(r.percepts)));
    }
  }
  std::printf("colour faces >= 40 px found: %d of %d without the verifier, %d with; false faces %d and %d\n", off.found,
              off.counted, on.found, off.false_faces, on.false_faces);
  EXPECT_LE(on.false_faces, 5);
  EXPECT_LE(2 * on.false_faces, off.false_faces);
  EXPECT_GE(on.found, 32);
  EXPECT_GT(on.found, off.found);
}

// in dlib's 2008_001009.jpg the boy's face is joined by skin to his neck: the shape checks refuse
// the region, and only the verifier's search of refused regions finds the face, its window
// moved up from the template's on mouth and chin
TEST(PhotoTest, WithTheVerifierAFaceInARegionRefusedForItsShapeIsFound) {
  const std::string file = "/usr/share/doc/libdlib19.1/examples/faces/2008_001009.jpg";
  const cv::Mat image = cv::imread(file, cv::IMREAD_COLOR);
  if (image.empty()) GTEST_SKIP() << "libdlib19.1 is not installed (tools/setup.sh installs it)";
  const cv::Rect face(145, 64, 76, 99);  // tests/data/photos.yaml
  PerceptionConfig config = LoadPerceptionConfig(test::SourcePath("config/perception.yaml"));
  const auto look = [&](bool verify, CandidateVerdict* region_verdict) {
    config.face.verifier.model = verify ? test::SourcePath(kFaceVerifierModelRelPath) : "";
    Perception perception(config, CameraIntrinsics{image.cols, image.rows, 60.0});
    EyeResult r;
    perception.ProcessEye(image, Eye::kLeft, &r);
    for (const FaceCandidate& c : r.face_candidates) {
      if (c.region_box.contains((face.tl() + face.br()) / 2)) *region_verdict = c.verdict;
    }
    int on_face = 0;
    for (const Percept& p : r.percepts) {
      on_face += p.type == PerceptType::kFace && face.contains(cv::Point2d(p.image_x_px, p.image_y_px));
    }
    return on_face;
  };
  CandidateVerdict without = CandidateVerdict::kTooSmall, with = CandidateVerdict::kTooSmall;
  EXPECT_EQ(look(false, &without), 0);
  EXPECT_EQ(without, CandidateVerdict::kBadShape);
  EXPECT_EQ(look(true, &with), 1);
  EXPECT_EQ(with, CandidateVerdict::kFace);
}

// a face that fills a 512 px portrait: its skin (hair included) meets the image's edges, and only
// the close-up rule lets the template look at it (docs/perception.md, "Close-ups")
TEST(PhotoTest, AFaceFillingA512PxPortraitIsFoundThoughItsSkinMeetsTheEdges) {
  const Photo astronaut = LoadPhotos().at(0);
  const cv::Mat photo = cv::imread(astronaut.file, cv::IMREAD_COLOR);
  if (photo.empty()) GTEST_SKIP() << "python3-skimage is not installed";
  const cv::Rect face = astronaut.faces.at(0).box;
  PerceptionConfig config = LoadPerceptionConfig(test::SourcePath("config/perception.yaml"));
  PerceptionConfig no_close_ups = config;
  no_close_ups.face.candidate.border_exempt_height = 0;
  // crops a little wider than the face, up to one that leaves only the chin's margin
  for (const cv::Rect& crop : {cv::Rect(150, 40, 150, 190), cv::Rect(165, 55, 120, 160), cv::Rect(175, 75, 100, 125)}) {
    cv::Mat portrait;
    const double scale = 512.0 / crop.height;
    cv::resize(photo(crop), portrait, cv::Size(), scale, scale, cv::INTER_CUBIC);
    const cv::Rect face_px((face.x - crop.x) * scale, (face.y - crop.y) * scale, face.width * scale,
                           face.height * scale);
    const auto faces_on_it = [&](const PerceptionConfig& c) {
      Perception perception(c, CameraIntrinsics{portrait.cols, portrait.rows, 60.0});
      EyeResult r;
      perception.ProcessEye(portrait, Eye::kLeft, &r);
      int on_face = 0, elsewhere = 0;
      for (const Percept& p : r.percepts) {
        const bool hit = p.type == PerceptType::kFace && face_px.contains(cv::Point2d(p.image_x_px, p.image_y_px));
        (hit ? on_face : elsewhere) += 1;
      }
      EXPECT_EQ(elsewhere, 0) << "crop at " << crop.x << "," << crop.y;
      return on_face;
    };
    EXPECT_EQ(faces_on_it(config), 1) << "crop at " << crop.x << "," << crop.y << ", " << portrait.cols << "x"
                                      << portrait.rows;
    EXPECT_EQ(faces_on_it(no_close_ups), 0) << "crop at " << crop.x << "," << crop.y;
  }
}

}  // namespace
}  // namespace mexi
