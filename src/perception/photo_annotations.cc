#include "perception/photo_annotations.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <utility>

#include "common/yaml_fields.h"

namespace mexi {

bool AnnotatedPhoto::Shows(PerceptType type) const {
  return std::find(objects.begin(), objects.end(), Name(type)) != objects.end();
}

std::vector<AnnotatedPhoto> LoadAnnotatedPhotos(const std::string& path) {
  const YAML::Node root = yaml::LoadFile(path);
  yaml::CheckKeys(path, root, "photographs", {"photos"});
  std::vector<AnnotatedPhoto> photos;
  for (const YAML::Node& n : yaml::List(path, yaml::Require(path, root, "photos", "photographs"), "photos")) {
    yaml::CheckKeys(path, n, "photo", {"file", "package", "objects", "faces", "known_false", "template_false", "note"});
    AnnotatedPhoto p;
    p.file = yaml::String(path, yaml::Require(path, n, "file", "photo"), "file");
    if (std::filesystem::path(p.file).is_relative()) {
      p.file = (std::filesystem::path(path).parent_path() / p.file).string();  // beside the file
    }
    p.objects = yaml::Strings(path, yaml::Require(path, n, "objects", "photo"), "objects");
    for (const std::string& o : p.objects) {
      if (o != "face" && o != "toy" && o != "tux") {
        yaml::Fail(path, n["objects"], "objects: '" + o + "' is none of face, toy, tux");
      }
    }
    if (const YAML::Node faces = yaml::Field(n, "faces"); faces.IsDefined()) {
      for (const YAML::Node& f : yaml::List(path, faces, "faces")) {
        yaml::CheckKeys(path, f, "face", {"box", "grey", "missed", "template_missed", "note"});
        const auto b = yaml::Vector<std::array<int, 4>>(path, yaml::Require(path, f, "box", "face"), "box", 4, 0, 1e6);
        if (b[2] <= 0 || b[3] <= 0) yaml::Fail(path, f["box"], "box: width and height must be positive");
        AnnotatedFace face;
        face.box = cv::Rect(b[0], b[1], b[2], b[3]);
        yaml::Get(path, f, "grey", &face.grey);
        yaml::Get(path, f, "missed", &face.missed);
        yaml::Get(path, f, "template_missed", &face.template_missed);
        p.faces.push_back(face);
      }
    }
    yaml::Get(path, n, "known_false", &p.known_false, 0, 1000);
    yaml::Get(path, n, "template_false", &p.template_false, 0, 1000);
    photos.push_back(std::move(p));
  }
  return photos;
}

PhotoScore ScoreFaces(const AnnotatedPhoto& photo, const std::vector<cv::Rect2d>& faces_found) {
  PhotoScore s;
  s.hits.assign(photo.faces.size(), 0);
  for (const cv::Rect2d& d : faces_found) {
    const cv::Point2d centre = (d.tl() + d.br()) * 0.5;
    bool on_a_face = false;
    for (std::size_t f = 0; f < photo.faces.size(); ++f) {
      if (!cv::Rect2d(photo.faces[f].box).contains(centre)) continue;
      ++s.hits[f];
      on_a_face = true;
    }
    if (!on_a_face) s.off.push_back(d);
  }
  return s;
}

cv::Rect2d FaceBox(const Percept& p) {
  return {p.image_x_px - 0.5 * p.box_w, p.image_y_px - 0.5 * p.box_h, static_cast<double>(p.box_w),
          static_cast<double>(p.box_h)};
}

std::vector<cv::Rect2d> FaceBoxes(const std::vector<Percept>& percepts) {
  std::vector<cv::Rect2d> boxes;
  for (const Percept& p : percepts) {
    if (p.type == PerceptType::kFace) boxes.push_back(FaceBox(p));
  }
  return boxes;
}

void PhotoTally::Add(const AnnotatedPhoto& photo, const PhotoScore& score, int min_width_px) {
  false_faces += static_cast<int>(score.off.size());
  for (std::size_t f = 0; f < photo.faces.size(); ++f) {
    if (!photo.faces[f].Counted(min_width_px)) continue;
    ++counted;
    found += score.hits[f] > 0;
  }
}

}  // namespace mexi
