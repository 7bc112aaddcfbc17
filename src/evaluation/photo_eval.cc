#include "evaluation/photo_eval.h"

#include <cstdio>
#include <filesystem>

#include "outputs/image_file.h"
#include "perception/perception.h"

namespace mexi {

PhotoEvalResult EvaluatePhotos(const std::vector<AnnotatedPhoto>& photos, const PerceptionConfig& config,
                               double fovy_deg) {
  PhotoEvalResult r;
  for (const AnnotatedPhoto& photo : photos) {
    PhotoEvalRow row;
    row.photo = &photo;
    row.installed = std::filesystem::exists(photo.file);
    if (row.installed) {
      const cv::Mat image = ReadImageFile(photo.file);
      Perception perception(config, CameraIntrinsics{image.cols, image.rows, fovy_deg});
      EyeResult eye;
      perception.ProcessEye(image, Eye::kLeft, &eye);
      for (const Percept& p : eye.percepts) row.false_objects += p.type != PerceptType::kFace && !photo.Shows(p.type);
      row.score = ScoreFaces(photo, FaceBoxes(eye.percepts));
      row.tally.Add(photo, row.score);
      r.all.Add(photo, row.score);
      r.false_objects += row.false_objects;
      ++r.looked_at;
    }
    r.rows.push_back(std::move(row));
  }
  return r;
}

nlohmann::json PhotoEvalJson(const PhotoEvalResult& r, const PerceptionConfig& config) {
  nlohmann::json j;
  j["detector"] = std::string(Name(config.face.detector));
  j["photographs"] = r.rows.size();
  j["looked_at"] = r.looked_at;
  j["faces_counted"] = r.all.counted;
  j["faces_found"] = r.all.found;
  j["false_faces"] = r.all.false_faces;
  j["false_objects"] = r.false_objects;
  j["targets_met"] = r.TargetsMet();
  j["photos"] = nlohmann::json::array();
  for (const PhotoEvalRow& row : r.rows) {
    nlohmann::json p{{"file", row.photo->file}, {"installed", row.installed}};
    if (row.installed) {
      p["faces_counted"] = row.tally.counted;
      p["faces_found"] = row.tally.found;
      p["false_faces"] = row.tally.false_faces;
      p["false_objects"] = row.false_objects;
      nlohmann::json missed = nlohmann::json::array();
      for (std::size_t f = 0; f < row.photo->faces.size(); ++f) {
        const AnnotatedFace& face = row.photo->faces[f];
        if (row.score.hits[f] == 0 && face.Counted()) {
          missed.push_back({face.box.x, face.box.y, face.box.width, face.box.height});
        }
      }
      p["missed"] = missed;
    }
    j["photos"].push_back(p);
  }
  return j;
}

void PrintPhotoEval(const PhotoEvalResult& r, const PerceptionConfig& config) {
  std::printf("photographs: %zu, %d looked at (the others are not there: skipped); detector %s\n", r.rows.size(),
              r.looked_at, std::string(Name(config.face.detector)).c_str());
  for (const PhotoEvalRow& row : r.rows) {
    if (!row.installed) continue;
    std::printf("  %2d of %2d faces >= 40 px found, %d false faces, %d false toys/Tux  %s\n", row.tally.found,
                row.tally.counted, row.tally.false_faces, row.false_objects, row.photo->file.c_str());
  }
  std::printf("  all: %d of %d colour faces >= 40 px found, %d false faces, %d false toys/Tux; targets %s\n",
              r.all.found, r.all.counted, r.all.false_faces, r.false_objects, r.TargetsMet() ? "met" : "NOT met");
}

}  // namespace mexi
