#pragma once
// Photographs with hand-annotated faces (the format of tests/data/photos.yaml) and how a
// detector's faces score on them: a face is found when a detection's centre lies in its box;
// a detection on no face, or a percept of a type the photograph does not show, is false.
// Used by `mexi eval-perception --photos FILE` and tests/perception/photo_test.cc.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "common/percept.h"

namespace mexi {

/// The least width of a face the photographs' target counts.
inline constexpr int kCountedFacePx = 40;

struct AnnotatedFace {
  cv::Rect box;                  // forehead or hairline to chin, cheek to cheek (image pixels)
  bool grey = false;             // in a grey photograph: no skin for a colour detector
  bool missed = false;           // marks of what the shipped detectors miss (the tests' only)
  bool template_missed = false;  // (`missed`: the real images' detector; the ratio template's)
  /// The target counts it: a colour face at least min_width_px wide.
  bool Counted(int min_width_px = kCountedFacePx) const { return !grey && box.width >= min_width_px; }
};

struct AnnotatedPhoto {
  std::string file;
  std::vector<std::string> objects;  // the percept types it shows ("face", "toy", "tux")
  std::vector<AnnotatedFace> faces;
  int known_false = 0;     // false percepts of the real images' detector (the tests' mark)
  int template_false = 0;  // and of the ratio template
  bool Shows(PerceptType type) const;
};

/// Reads a photographs file; a malformed one is an InputError naming file and line. A relative
/// photograph path is from the file's folder; the photographs themselves are not looked at here
/// (a missing one is skipped where they are read).
std::vector<AnnotatedPhoto> LoadAnnotatedPhotos(const std::string& path);

/// A detector's faces on one photograph.
struct PhotoScore {
  std::vector<int> hits;        // per annotated face: the detections centred in its box
  std::vector<cv::Rect2d> off;  // detections centred on no annotated face
};
PhotoScore ScoreFaces(const AnnotatedPhoto& photo, const std::vector<cv::Rect2d>& faces_found);

/// A face percept's box in image pixels (centred on its image position).
cv::Rect2d FaceBox(const Percept& p);
/// The boxes of the face percepts among `percepts`.
std::vector<cv::Rect2d> FaceBoxes(const std::vector<Percept>& percepts);

/// Found and false faces over photographs, counting the colour faces at least min_width_px wide.
struct PhotoTally {
  int counted = 0, found = 0, false_faces = 0;
  void Add(const AnnotatedPhoto& photo, const PhotoScore& score, int min_width_px = kCountedFacePx);
};

}  // namespace mexi
