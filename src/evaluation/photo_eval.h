#pragma once
// `mexi eval-perception --photos FILE`: a face detector on hand-annotated photographs (the
// format of tests/data/photos.yaml, perception/photo_annotations.h), scored as docs/perception.md
// ("Real photographs") scores them: every colour face of at least 40 px found, nothing false.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "perception/perception_config.h"
#include "perception/photo_annotations.h"

namespace mexi {

struct PhotoEvalRow {
  const AnnotatedPhoto* photo = nullptr;
  bool installed = false;  // the file is there (its package may not be)
  PhotoScore score;
  PhotoTally tally;
  int false_objects = 0;  // toys and Tux on a photograph without them
};

struct PhotoEvalResult {
  std::vector<PhotoEvalRow> rows;
  PhotoTally all;
  int looked_at = 0, false_objects = 0;
  bool TargetsMet() const {
    return looked_at > 0 && all.found == all.counted && all.false_faces == 0 && false_objects == 0;
  }
};

/// Each installed photograph through Perception::ProcessEye with `config` (a camera of
/// `fovy_deg`, as `mexi perceive` has). @throws InputError for a photograph that is there but
/// cannot be decoded.
PhotoEvalResult EvaluatePhotos(const std::vector<AnnotatedPhoto>& photos, const PerceptionConfig& config,
                               double fovy_deg = 60.0);

nlohmann::json PhotoEvalJson(const PhotoEvalResult& r, const PerceptionConfig& config);
void PrintPhotoEval(const PhotoEvalResult& r, const PerceptionConfig& config);

}  // namespace mexi
