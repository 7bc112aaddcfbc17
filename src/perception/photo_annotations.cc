#include "perception/photo_annotations.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <utility>

#include "common/yaml_keys.h"

namespace mexi {

bool AnnotatedPhoto::Shows(PerceptType type) const {
  return std::find(objects.begin(), objects.end(), Name(type)) != objects.end();
}

namespace {

namespace y = mexi::yaml;

// kept in the file for people, not read
void NotRead(const y::Slot&, void*) {}

void ReadFaceBox(const y::Slot& s, AnnotatedFace* face) {
  const auto b = y::Value<std::array<int, 4>>(s.file, s.value, s.what, 0, 1e6);
  if (b[2] <= 0 || b[3] <= 0) y::Fail(s.file, s.value, "box: width and height must be positive");
  face->box = cv::Rect(b[0], b[1], b[2], b[3]);
}

void ReadPhotoFaces(const y::Slot& s, AnnotatedPhoto* p) {
  const y::Key<AnnotatedFace> keys[] = {
      y::Required<AnnotatedFace>("box", ReadFaceBox), y::Optional("grey", &AnnotatedFace::grey),
      y::Optional("missed", &AnnotatedFace::missed), y::Optional("template_missed", &AnnotatedFace::template_missed),
      y::Optional<AnnotatedFace>("note", NotRead)};
  for (const YAML::Node& f : y::List(s.file, s.value, s.what)) {
    AnnotatedFace face;
    y::Read({s.file, f, "face"}, keys, &face);
    p->faces.push_back(face);
  }
}

void ReadPhotoFile(const y::Slot& s, AnnotatedPhoto* p) {
  p->file = y::String(s.file, s.value, s.what);
  if (std::filesystem::path(p->file).is_relative()) {
    p->file = (std::filesystem::path(s.file).parent_path() / p->file).string();  // beside the file
  }
}

void ReadPhotoObjects(const y::Slot& s, AnnotatedPhoto* p) {
  p->objects = y::Strings(s.file, s.value, s.what);
  for (const std::string& o : p->objects) {
    if (o != "face" && o != "toy" && o != "tux")
      y::Fail(s.file, s.value, "objects: '" + o + "' is none of face, toy, tux");
  }
}

void ReadPhotoList(const y::Slot& s, std::vector<AnnotatedPhoto>* photos) {
  const y::Key<AnnotatedPhoto> keys[] = {y::Required<AnnotatedPhoto>("file", ReadPhotoFile),
                                         y::Optional<AnnotatedPhoto>("package", NotRead),
                                         y::Required<AnnotatedPhoto>("objects", ReadPhotoObjects),
                                         y::Optional<AnnotatedPhoto>("faces", ReadPhotoFaces),
                                         y::Optional("known_false", &AnnotatedPhoto::known_false, 0, 1000),
                                         y::Optional("template_false", &AnnotatedPhoto::template_false, 0, 1000),
                                         y::Optional<AnnotatedPhoto>("note", NotRead)};
  for (const YAML::Node& n : y::List(s.file, s.value, s.what)) {
    AnnotatedPhoto p;
    y::Read({s.file, n, "photo"}, keys, &p);
    photos->push_back(std::move(p));
  }
}

}  // namespace

std::vector<AnnotatedPhoto> LoadAnnotatedPhotos(const std::string& path) {
  const YAML::Node root = y::LoadFile(path);
  const y::Key<std::vector<AnnotatedPhoto>> keys[] = {
      y::Required<std::vector<AnnotatedPhoto>>("photos", ReadPhotoList)};
  std::vector<AnnotatedPhoto> photos;
  y::Read({path, root, "photographs"}, keys, &photos);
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
