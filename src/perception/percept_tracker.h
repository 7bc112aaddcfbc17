#pragma once
// Tracks (docs/perception.md#tracks): one per object (face, toy, Tux), kept across ticks so that
// a percept does not vanish with one missed detection. Each track is a constant-velocity
// cv::KalmanFilter on the object's direction in the neck base's frame (the head's direction
// plus the neck's pose, so that a track that coasts stays where the object is while the head
// turns); detections join tracks by direction and distance (image position and size).

#include <array>
#include <vector>

#include <opencv2/video/tracking.hpp>

#include "common/percept.h"
#include "perception/perception_config.h"

namespace mexi {

/// The neck's pose relative to its base (small-angle: yaw and pitch add to directions).
struct NeckPose {
  double pan_rad = 0.0;   // > 0 turns the head to its left
  double tilt_rad = 0.0;  // > 0 turns the head up
};

class PerceptTracker {
 public:
  /// Object types that get tracks; other percepts (noise) pass through untouched.
  static constexpr std::array<PerceptType, 3> kTrackedTypes{PerceptType::kFace, PerceptType::kToy, PerceptType::kTux};

  explicit PerceptTracker(const TrackingConfig& config);

  /// One tick: `detections` (this tick's fused percepts, head-relative, seen with the neck at
  /// `neck`) update the tracks; `out` is refilled with one percept per live track
  /// (head-relative, smoothed, with its track id) and the untracked percepts. Allocates
  /// nothing once the track slots exist.
  void Update(const std::vector<Percept>& detections, const NeckPose& neck, std::vector<Percept>* out);
  /// The same with the head still.
  void Update(const std::vector<Percept>& detections, std::vector<Percept>* out) { Update(detections, {}, out); }

  /// Forgets every track (a new scene, a cut in the video).
  void Reset();

  int live_tracks() const;
  int next_id() const { return next_id_; }

 private:
  struct Track {
    bool live = false;
    int id = -1;
    PerceptType type = PerceptType::kFace;
    cv::KalmanFilter kf;  // state: azimuth, elevation, their rates (neck-base frame, rad, rad/s)
    cv::Mat measurement;  // 2 x 1
    Percept last;         // the latest detection joined (its box, eye, ...)
    double strength = 0, distance_m = 0;
    int hits = 0, missed = 0;
  };
  struct Pair {
    double angle;
    int track, detection;
  };

  void Start(Track& t, const Percept& d);
  void Join(Track& t, const Percept& d);
  void Coast(Track& t);
  void Emit(const Track& t, std::vector<Percept>* out) const;
  Track* FreeSlot(PerceptType type, double strength);

  TrackingConfig config_;
  NeckPose neck_;              // the neck during the current Update
  std::vector<Track> tracks_;  // kTrackedTypes.size() * max_tracks slots
  std::vector<Pair> pairs_;
  std::vector<std::uint8_t> joined_, used_;
  int next_id_ = 0;
};

}  // namespace mexi
