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

}  // namespace
}  // namespace mexi
