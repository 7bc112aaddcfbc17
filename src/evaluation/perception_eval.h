#pragma once
// Perception measured against the simulator's truth (docs/perception.md#evaluation):
// per eye image, a face that the truth says is there (in view, unoccluded, 0.5-2.0 m away,
// its box wholly inside the image) is a hit when a detection's centre lies inside its true
// box; a detection is correct when its centre lies inside any face actor's true box.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "rig/run_config.h"
#include "common/percept.h"
#include "scenario/scenario.h"
#include "sim/ground_truth.h"
#include "sim/scene_builder.h"

namespace mexi {

struct FaceScoreConfig {
  double min_distance_m = 0.5;  // faces counted for recall: this close ...
  double max_distance_m = 2.0;  // ... to this far
  int haar_min_size_px = 24;    // Haar's smallest window: "faces it can see" are this wide
};

struct DetectionCounts {
  int expected = 0;                                            // faces that should have been found
  int hits = 0;                                                // of those, found
  int expected_visible_to_haar = 0, hits_visible_to_haar = 0;  // faces at least the Haar window wide
  int detections = 0;                                          // everything reported as a face
  int correct = 0;                                             // of those, on a real face
  std::vector<double> distance_rel_errors;                     // |estimate - truth| / truth, per hit with a distance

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

// ---- the face protocol (docs/perception.md#the-face-protocol) ---------------------------------
// Every LFW face, one scene each, the head held still: at each distance the face stands still
// and then walks sideways, once centred in front of the eyes and once near the border of one
// eye's image (left and right borders in turn). Every frame of both eyes is scored.

enum class FacePlacement : std::uint8_t { kCentred, kBorder };
enum class FaceMotion : std::uint8_t { kStanding, kWalking };

/// The faces the protocol prints: the 100 LFW crops of python3-skimage (faces 0-49 tuned on, 50-99
/// held out), or dlib's 55 colour face chips of five people (libdlib19.1), none of them tuned on.
enum class FaceSet { kLfw, kDlib };
inline constexpr int kLfwFaceCount = 100;
inline constexpr int kDlibFaceCount = 55;
int FaceCount(FaceSet set);
/// The face's texture: lfw:<n>, or photo:dlib_<nn> (data/faces/dlib_<nn>.png, tools/extract_faces.py).
std::string FaceTexture(FaceSet set, int face);

struct FaceProtocolOptions {
  FaceSet face_set = FaceSet::kLfw;
  std::vector<double> distances_m{0.5, 1.0, 1.5, 2.0};  // from the eyes' midpoint (the truth's)
  int standing_ticks = 4;                               // ticks per standing segment
  int walking_ticks = 8;                                // ticks per walking segment
  double walk_speed_m_s = 0.6;                          // sideways
  double border_margin_deg = 2.0;                       // the face's outer edge this far inside the image's edge
  std::vector<int> faces;                               // indices into face_set
  bool haar = true;                                     // run the Haar peer on the same frames (both eyes)
  std::string blazeface_model;                          // run the BlazeFace peer too (empty: not)
  int tuned_faces_below = 50;                           // LFW faces [0, this) are the half tuned on
  bool save_misses = false;                             // write eye images with a missed face (debug overlay)
};

/// Detection counts per segment kind: [placement][motion].
struct FaceProtocolRow {
  int face = 0;
  bool tuned = false;  // in the half that was tuned on
  DetectionCounts ours, haar, blazeface;
  DetectionCounts ours_by[2][2];
  std::vector<DetectionCounts> ours_by_distance;  // per options.distances_m
};

struct FaceProtocolResult {
  std::vector<FaceProtocolRow> rows;
  int frames = 0;           // ticks (each with two eye images)
  double wall_s = 0;        // the whole protocol
  double ours_ms = 0;       // perception per tick (both eyes)
  double haar_ms = 0;       // Haar per eye image
  double blazeface_ms = 0;  // BlazeFace per eye image
  bool blazeface = false;   // the BlazeFace peer ran
};

/// The protocol's scene for one face: keyframes so that every tick lands on a segment's
/// position exactly; the servo script holds the head still.
/// What one tick of the protocol shows: where the face stands and how it moves.
struct FaceProtocolTick {
  FacePlacement placement = FacePlacement::kCentred;
  FaceMotion motion = FaceMotion::kStanding;
  int distance_index = 0;  // into options.distances_m
};

/// `ticks` gets each tick's segment kind.
Scenario FaceProtocolScenario(int face, const FaceProtocolOptions& options, double tick_s, double eye_aspect,
                              std::vector<FaceProtocolTick>* ticks);

/// Runs the protocol; `out_dir` receives the scenes' files (one folder per face).
FaceProtocolResult RunFaceProtocol(const FaceProtocolOptions& options, const RunConfig& config,
                                   const std::string& model_path, const std::string& data_dir,
                                   const std::string& out_dir);

}  // namespace mexi
