#pragma once
// The perception tower (SPEC §4): both eye images -> colour regions -> faces, toys, Tux;
// the microphones -> noise; the two eyes' detections fused into one percept per object.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "perception/color_segmenter.h"
#include "perception/face_detector.h"
#include "perception/object_detectors.h"
#include "perception/percept.h"
#include "perception/perception_config.h"
#include "perception/sound.h"

namespace mexi {

/// Orientation of an eye camera relative to the head (the eye servos), added to the
/// eye-camera-relative direction of what it sees. Small-angle: yaw and pitch simply add.
struct EyePose {
  double yaw_rad = 0.0;    // > 0 turns the eye to the head's left
  double pitch_rad = 0.0;  // > 0 turns the eye up
};

/// Everything one eye found, kept for overlays and evaluation.
struct EyeResult {
  Eye eye = Eye::kNone;
  cv::Size image_size;
  double focal_px = 0;
  std::vector<Region> regions;
  std::vector<FaceCandidate> face_candidates;
  std::vector<ObjectDetection> toys;
  std::vector<ObjectDetection> tuxes;
  std::vector<Percept> percepts;         // this eye's percepts (faces, toys, tux)
  std::vector<cv::Scalar> class_colors;  // overlay colour per class id (0 = none)
};

class Perception {
 public:
  /// `camera` overrides config.camera. Throws InputError when the config is invalid.
  Perception(const PerceptionConfig& config, const CameraIntrinsics& camera);
  explicit Perception(const PerceptionConfig& config) : Perception(config, config.camera) {}

  /// Loads config/perception.yaml-style files; throws InputError(file, line, what).
  static Perception FromFile(const std::string& config_path);

  void SetEyePoses(const EyePose& left, const EyePose& right) {
    left_pose_ = left;
    right_pose_ = right;
  }

  /// One tick: both eyes (an empty image skips that eye) and the microphones. `out->percepts`
  /// is refilled (capacity kept); `out->t_s` is left to the caller. Directions are
  /// head-relative through the eye poses (zero poses: eye-camera-relative).
  void Process(const cv::Mat& left_bgr, const cv::Mat& right_bgr, const SoundInput& sound,
               PerceptFrame* out);

  /// One image (a photo, a video frame): the same pipeline, no fusion, no sound.
  void ProcessEye(const cv::Mat& bgr, Eye eye, EyeResult* result);

  const EyeResult& left() const { return left_; }
  const EyeResult& right() const { return right_; }
  const MicLevels& mic_levels() const { return mic_levels_; }
  const PerceptionConfig& config() const { return config_; }
  const ColorLut& lut() const { return lut_; }

 private:
  void Fuse(PerceptType type, PerceptFrame* out) const;

  PerceptionConfig config_;
  ColorLut lut_;
  ColorSegmenter segmenter_;
  FaceDetector faces_;
  int skin_id_, toy_a_id_, toy_b_id_, black_id_, white_id_, yellow_id_;
  EyePose left_pose_, right_pose_;
  EyeResult left_, right_;
  MicLevels mic_levels_;
  std::vector<cv::Scalar> class_colors_;
};

/// Draws region ellipses (class colours), face candidate boxes (grey: rejected by shape,
/// orange: rejected by the template), the template match (green, with its score), toy and
/// Tux boxes, and every percept's type and strength.
void DrawOverlay(cv::Mat& bgr, const EyeResult& result);

}  // namespace mexi
