#pragma once
// The perception tower (SPEC §4): both eye images -> colour regions -> faces, toys, Tux;
// the microphones -> noise; the two eyes' detections fused into one percept per object.

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>

#include "common/helper_thread.h"
#include "perception/color_segmenter.h"
#include "perception/faces/face_finder.h"
#include "perception/object_detectors.h"
#include "common/percept.h"
#include "perception/percept_tracker.h"
#include "perception/perception_config.h"
#include "perception/sound.h"

namespace mexi {

/// Orientation of an eye camera relative to the head (the eye servos), added to the
/// eye-camera-relative direction of what it sees. Small-angle: yaw and pitch simply add.
struct EyePose {
  double yaw_rad = 0.0;    // > 0 turns the eye to the head's left
  double pitch_rad = 0.0;  // > 0 turns the eye up
};

/// Where the sensors point this tick: both eyes relative to the head, the head relative to
/// the neck's base. Zero: straight ahead (a photo, a still head).
struct SensorPoses {
  EyePose left_eye, right_eye;
  NeckPose neck;
};

/// Where an eye sits in the head frame (+x forward, +y left, +z up), relative to the point the
/// percepts' directions are taken from (the eyes' midpoint): its rotation centre, and how far in
/// front of that centre the camera sits on the optical axis. Zero: a lone camera at the origin.
struct EyePlacement {
  std::array<double, 3> centre_m{0.0, 0.0, 0.0};
  double camera_offset_m = 0.0;
};

/// Sets p's head-relative azimuth and elevation (> 0: left, up) from its image position as
/// seen by an eye at `pose` and `eye`. Where p->distance_m > 0 and the eye has a place, the
/// point is put on the eye's ray and both its direction and distance are taken from the eyes'
/// midpoint; otherwise the eye's angles are used as they are.
void HeadDirection(double u_px, double v_px, const cv::Size& size, double focal_px, const EyePose& pose,
                   const EyePlacement& eye, Percept* p);

/// What the head's sensors are, from the model: the eye cameras' intrinsics and places, and
/// the microphones' positions (docs/architecture.md, the assembly).
struct HeadSensors {
  CameraIntrinsics eye;
  MicPositions mics;
  EyePlacement left_eye, right_eye;
};

/// Why an eye image was not looked at (docs/perception.md, "Frames that go wrong"): it gives
/// no percepts, is counted and logged (the first of each kind, then at 10, 100, ...).
enum class FrameFault : std::uint8_t {
  kNone = 0,
  kEmpty,        // an empty cv::Mat
  kWrongType,    // not 8-bit BGR (CV_8UC3) or not 2-D
  kTooSmall,     // fewer than kMinFrameSidePx rows or columns
  kBlack,        // no byte above kBlackLevel: a covered or dead camera, a renderer that drew nothing
  kOpenCvError,  // OpenCV threw while looking at it
};
inline constexpr std::size_t kFrameFaultCount = 6;
std::string_view Name(FrameFault fault);

/// Everything one eye found, kept for overlays and evaluation.
struct EyeResult {
  Eye eye = Eye::kNone;
  FrameFault fault = FrameFault::kNone;  // kNone: the image was looked at
  cv::Size image_size;
  double focal_px = 0;
  std::vector<Region> regions;
  std::vector<FaceCandidate> face_candidates;
  std::vector<ObjectDetection> toys;
  std::vector<ObjectDetection> tuxes;
  std::vector<Percept> percepts;         // this eye's percepts (faces, toys, tux)
  std::vector<cv::Scalar> class_colors;  // overlay colour per class id (0 = none)
};

/// How perception runs, not what it perceives: the percepts are the same either way.
struct PerceptionExecution {
  /// The left eye is looked at on a helper thread while the caller's thread looks at the right
  /// one (docs/performance.md): a tick's perception takes the longer eye's time, not both.
  bool parallel_eyes = false;
};

class Perception {
 public:
  /// The smallest eye image looked at (run.yaml's smallest eye size).
  static constexpr int kMinFrameSidePx = 16;
  /// An image with no byte above this is black: nothing in it could be perceived (the
  /// darkest colour class a percept needs starts at 50).
  static constexpr int kBlackLevel = 8;

  /// `sensors` override config.camera and config.sound.mics. Throws InputError when the
  /// config is invalid.
  Perception(const PerceptionConfig& config, const HeadSensors& sensors, PerceptionExecution execution = {});
  /// One camera (a photo, a video), the config's microphones.
  Perception(const PerceptionConfig& config, const CameraIntrinsics& camera, PerceptionExecution execution = {})
      : Perception(config, HeadSensors{camera, config.sound.mics, {}, {}}, execution) {}
  explicit Perception(const PerceptionConfig& config) : Perception(config, config.camera) {}
  // the eyes' pipelines point at the colour table
  Perception(const Perception&) = delete;
  Perception& operator=(const Perception&) = delete;

  /// Loads config/perception.yaml-style files; throws InputError(file, line, what).
  static Perception FromFile(const std::string& config_path);

  /// Forgets every track (tracking.enabled): the next tick starts afresh.
  void ResetTracks() { tracker_.Reset(); }

  /// One tick: both eyes and the microphones. `out->percepts` is refilled (capacity kept) with
  /// the tracks (tracking.enabled; otherwise this tick's fused detections) and the noise;
  /// `out->t_s` is left to the caller. Directions are head-relative through the eye poses;
  /// tracks are kept in the neck base's frame, so that one that coasts through missed
  /// detections stays on its object while the head turns. An eye image that is empty, black,
  /// too small or not 8-bit BGR gives no percepts (see FrameFault); nothing throws. One image
  /// given as both eyes' (hardware mode's one camera) is looked at once, and the right eye's
  /// percepts are the left's seen from the right eye.
  void Process(const cv::Mat& left_bgr, const cv::Mat& right_bgr, const SoundInput& sound, const SensorPoses& poses,
               PerceptFrame* out);

  /// One image (a photo, a video frame): the same pipeline, the eye looking straight ahead,
  /// no fusion, no sound.
  void ProcessEye(const cv::Mat& bgr, Eye eye, EyeResult* result);

  bool parallel_eyes() const { return helper_ != nullptr; }

  /// Eye images refused so far (FrameFault other than kNone): in all, and of one kind.
  /// For the run summary.
  std::uint64_t rejected_frames() const;
  std::uint64_t rejected_frames(FrameFault fault) const { return rejected_[static_cast<std::size_t>(fault)]; }

  const EyeResult& left() const { return left_; }
  const EyeResult& right() const { return right_; }
  const MicLevels& mic_levels() const { return mic_levels_; }
  /// This tick's detections, the two eyes fused, before tracking.
  const std::vector<Percept>& detections() const { return fused_; }
  const PerceptTracker& tracker() const { return tracker_; }
  const PerceptionConfig& config() const { return config_; }
  const ColorLut& lut() const { return lut_; }

 private:
  // what one eye looks with: its own buffers, so that the two eyes can be looked at at once
  struct EyePipeline {
    ColorSegmenter segmenter;
    std::unique_ptr<FaceFinder> faces;  // face.detector's
    ObjectDetectorScratch objects;
    std::string fault_detail;  // OpenCV's message when it threw
  };
  // the fusion's working lists, kept so that a tick allocates nothing
  struct FusionScratch {
    struct Match {
      double angle;
      int l, r;
    };
    std::vector<const Percept*> ls, rs;
    std::vector<Match> matches;
    std::vector<std::uint8_t> lused, rused;
  };
  // one eye's job for the helper thread
  struct EyeJob {
    Perception* perception;
    const cv::Mat* bgr;
    EyePose pose;
  };
  static void LookAtLeftEye(void* job);

  void Fuse(PerceptType type, std::vector<Percept>* out);
  // looks at one image with the eye's pipeline; touches nothing the other eye uses
  void Examine(const cv::Mat& bgr, Eye eye, const EyePose& pose, const EyePlacement& placement, EyeResult* result);
  void Look(const cv::Mat& bgr, Eye eye, const EyePose& pose, const EyePlacement& placement, EyePipeline* pipeline,
            EyeResult* result);
  // the eye's percepts from its face candidates, toys and Tux
  void MakePercepts(Eye eye, const EyePose& pose, const EyePlacement& placement, EyeResult* result);
  // the right eye's result from the left's, for the same image: its percepts' directions
  // from the right eye's pose and placement
  void SeeWithTheRightEyeToo(const EyePose& right_pose);
  // counts and logs a refused image (on the caller's thread, in eye order)
  void CountRefusal(const cv::Mat& bgr, const EyeResult& result);
  EyePipeline& PipelineFor(Eye eye) { return eye == Eye::kRight ? right_pipeline_ : left_pipeline_; }

  PerceptionConfig config_;
  ColorLut lut_;
  EyePipeline left_pipeline_, right_pipeline_;
  std::unique_ptr<HelperThread> helper_;  // with parallel_eyes
  int skin_id_, toy_a_id_, toy_b_id_, black_id_, white_id_, yellow_id_;
  MicPositions mics_;
  EyePlacement left_placement_, right_placement_;
  EyeResult left_, right_;
  FusionScratch fusion_;
  std::vector<Percept> fused_;  // this tick's detections
  PerceptTracker tracker_;
  MicLevels mic_levels_;
  std::vector<cv::Scalar> class_colors_;
  std::array<std::uint64_t, kFrameFaultCount> rejected_{};
  std::array<std::uint64_t, kFrameFaultCount> next_log_{};  // log when the count reaches it
};

/// What an overlay shows: the accepted percepts only (the default), or everything looked at.
enum class OverlayDetail : std::uint8_t { kPercepts, kDebug };

/// kPercepts: each accepted percept's box with its type, track id, strength and distance.
/// kDebug: also the region ellipses (class colours), face candidate boxes (grey: rejected by
/// shape, orange: rejected by the template), the template match (green, with its score), toy
/// and Tux boxes, and every percept's type and strength.
void DrawOverlay(cv::Mat& bgr, const EyeResult& result, OverlayDetail detail = OverlayDetail::kPercepts);

/// Boxes and labels of percepts (an eye's, or the tracks when their boxes are in this image).
void DrawPercepts(cv::Mat& bgr, const std::vector<Percept>& percepts);

/// A percept's label as DrawPercepts writes it: the text, its font scale and the box it covers.
struct PerceptLabel {
  std::string text;
  double font = 0;
  cv::Rect box;             // image pixels, the outline included
  int baseline_px = 0;      // the text's baseline lies this far above the box's bottom
  std::size_t percept = 0;  // whose label: an index into the percepts
};

/// Where the labels of `percepts` go in an image of `size` (one per percept with a box, in
/// their order): no wider than about its box allows (down to a legible least size), inside the image,
/// above its box, or below it where that would cover a label placed before.
std::vector<PerceptLabel> PlacePerceptLabels(const cv::Size& size, const std::vector<Percept>& percepts);

}  // namespace mexi
