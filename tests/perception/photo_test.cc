// Real photographs from Debian packages with hand-annotated faces (tests/data/photos.yaml), run
// through the pipeline `mexi perceive` runs (Perception::ProcessEye, the camera's field of view
// 60 degrees): every colour face at least 40 px wide is found, and no photo gets a percept of a
// type it does not show, nor a face off its annotated faces.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <yaml-cpp/yaml.h>

#include "perception/perception.h"
#include "perception/test_util.h"

namespace mexi {
namespace {

struct Face {
  cv::Rect box;
  bool grey = false;
};

struct Photo {
  std::string file;
  std::vector<std::string> objects;
  std::vector<Face> faces;
};

std::vector<Photo> LoadPhotos() {
  const YAML::Node root = YAML::LoadFile(test::SourcePath("tests/data/photos.yaml"));
  std::vector<Photo> photos;
  for (const auto& n : root["photos"]) {
    Photo p;
    p.file = n["file"].as<std::string>();
    for (const auto& o : n["objects"]) p.objects.push_back(o.as<std::string>());
    for (const auto& f : n["faces"]) {
      const auto b = f["box"].as<std::vector<int>>();
      p.faces.push_back({cv::Rect(b.at(0), b.at(1), b.at(2), b.at(3)), f["grey"].as<bool>(false)});
    }
    photos.push_back(p);
  }
  return photos;
}

bool Shows(const Photo& p, PerceptType type) {
  for (const auto& o : p.objects) {
    if (o == Name(type)) return true;
  }
  return false;
}

TEST(PhotoTest, EveryColourFaceOf40PxIsFoundAndNothingFalse) {
  const PerceptionConfig config = LoadPerceptionConfig(test::SourcePath("config/perception.yaml"));
  int looked_at = 0, required = 0, found = 0, false_percepts = 0;
  for (const Photo& photo : LoadPhotos()) {
    const cv::Mat image = cv::imread(photo.file, cv::IMREAD_COLOR);
    if (image.empty()) continue;  // its package is not installed
    ++looked_at;
    Perception perception(config, CameraIntrinsics{image.cols, image.rows, 60.0});
    EyeResult r;
    perception.ProcessEye(image, Eye::kLeft, &r);
    std::vector<int> hits(photo.faces.size(), 0);
    for (const Percept& p : r.percepts) {
      const cv::Point2d centre(p.image_x_px, p.image_y_px);
      bool on_a_face = false;
      for (std::size_t f = 0; f < photo.faces.size(); ++f) {
        if (p.type == PerceptType::kFace && photo.faces[f].box.contains(centre)) {
          ++hits[f];
          on_a_face = true;
        }
      }
      const bool false_one = p.type == PerceptType::kFace ? !on_a_face : !Shows(photo, p.type);
      if (false_one) {
        ++false_percepts;
        ADD_FAILURE() << photo.file << ": a false " << Name(p.type) << " (" << p.strength << ") at " << p.box_x << ","
                      << p.box_y << " " << p.box_w << "x" << p.box_h;
      }
    }
    for (std::size_t f = 0; f < photo.faces.size(); ++f) {
      const Face& face = photo.faces[f];
      std::printf("%s: face at %d,%d %dx%d %s%s\n", photo.file.c_str(), face.box.x, face.box.y, face.box.width,
                  face.box.height, hits[f] ? "found" : "missed", face.grey ? " (grey photograph)" : "");
      if (face.box.width < 40 || face.grey) continue;
      ++required;
      found += hits[f] > 0;
      EXPECT_GT(hits[f], 0) << photo.file << ": the face at " << face.box.x << "," << face.box.y << " is missed";
    }
  }
  if (looked_at == 0) GTEST_SKIP() << "python3-skimage and opencv-doc are not installed";
  std::printf("%d photographs: %d of %d colour faces >= 40 px found, %d false percepts\n", looked_at, found, required,
              false_percepts);
  EXPECT_EQ(false_percepts, 0);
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
