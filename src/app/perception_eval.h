#pragma once
// Perception measured against the simulator's truth (issue 3, docs/perception.md#evaluation):
// per eye image, a face that the truth says is there (in view, unoccluded, 0.5-2.0 m away,
// its box wholly inside the image) is a hit when a detection's centre lies inside its true
// box; a detection is correct when its centre lies inside any face actor's true box.

#include <opencv2/core.hpp>
#include <vector>

#include "common/percept.h"
#include "sim/ground_truth.h"
#include "sim/scene_builder.h"

namespace mexi {

struct FaceScoreConfig {
  double min_distance_m = 0.5;   // faces counted for recall: this close ...
  double max_distance_m = 2.0;   // ... to this far
  int haar_min_size_px = 24;     // Haar's smallest window: "faces it can see" are this wide
};

struct DetectionCounts {
  int expected = 0;        // faces that should have been found
  int hits = 0;            // of those, found
  int expected_visible_to_haar = 0, hits_visible_to_haar = 0;  // faces at least the Haar window wide
  int detections = 0;      // everything reported as a face
  int correct = 0;         // of those, on a real face
  std::vector<double> distance_rel_errors;  // |estimate - truth| / truth, per hit with a distance

  double recall() const { return expected ? static_cast<double>(hits) / expected : 0.0; }
  double precision() const { return detections ? static_cast<double>(correct) / detections : 1.0; }
  double recall_visible_to_haar() const {
    return expected_visible_to_haar ? static_cast<double>(hits_visible_to_haar) / expected_visible_to_haar : 0.0;
  }
  double median_distance_rel_error() const;
};

struct ImageDetection {
  cv::Rect box;
  double distance_m = -1;  // < 0: unknown
};

/// Scores one eye image's face detections against the truth of that eye.
void ScoreFaces(const std::vector<BuiltActor>& actors, const std::vector<ActorTruth>& truth, int eye,
                cv::Size image_size, const std::vector<ImageDetection>& detections, const FaceScoreConfig& config,
                DetectionCounts* counts);

/// The face percepts of one eye as detections.
std::vector<ImageDetection> FaceDetections(const std::vector<Percept>& percepts);

}  // namespace mexi
