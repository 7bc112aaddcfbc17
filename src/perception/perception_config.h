#pragma once
// Perception configuration: plain structs, loaded from config/perception.yaml and validated
// at load time (InputError with the file and line) and again by Perception's constructor.

#include <array>
#include <cstdint>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mexi {

// the config's angles are in degrees
inline constexpr double kDegToRad = std::numbers::pi / 180.0;

/// Pinhole model of one eye camera (MuJoCo style: square pixels, vertical field of view).
struct CameraIntrinsics {
  int width_px = 320;
  int height_px = 240;
  double fovy_deg = 60.0;

  /// Focal length in pixels for an image of `height_px` rows.
  double FocalPx() const;
  /// Same field of view, another image height (real photos, other render sizes).
  double FocalPxForHeight(int rows) const;
};

/// The colour spaces of the rules, by their names in the config:
///   ycrcb: Y, Cr, Cb in 0..255 (BT.601, offset 128)
///   hsv:   H in degrees 0..360 (min > max wraps around red), S and V in 0..1
///   rg:    r = R/(R+G+B), g = G/(R+G+B) in 0..1, and the sum R+G+B in 0..765
///   rgb:   R, G, B in 0..255
enum class ColorSpace : std::uint8_t { kYCrCb, kHsv, kRg, kRgb };

/// A colour space's name in the config ("ycrcb", "hsv", "rg", "rgb"), and back.
std::string_view Name(ColorSpace space);
std::optional<ColorSpace> ColorSpaceNamed(std::string_view name);

/// One box in one colour space; a pixel passes when every channel lies in [min, max].
struct ColorRule {
  ColorSpace space = ColorSpace::kYCrCb;
  std::array<double, 3> min{0, 0, 0};
  std::array<double, 3> max{255, 255, 255};
};

/// A colour class: a pixel belongs to it when all its rules hold (AND) and, where any_of is
/// given, all rules of one of its alternatives too. Classes are tried in config order; the first
/// that holds wins.
struct ColorClassConfig {
  std::string name;
  std::vector<ColorRule> rules;
  std::array<int, 3> draw_bgr{255, 255, 255};  // overlay colour
  std::vector<std::vector<ColorRule>> any_of;
};

struct SegmentationConfig {
  int min_area_px = 12;    // smaller regions are dropped
  int connectivity = 8;    // 4 or 8
  int max_regions = 1024;  // the largest are kept when there are more
};

/// Shape checks a skin region must pass before the template looks at it.
struct FaceCandidateConfig {
  int min_area_px = 40;
  int min_width_px = 10;
  double max_axis_ratio = 2.2;  // semi-major / semi-minor
  double min_fill = 0.50;       // area / bbox area
  double min_aspect = 0.8;      // bbox height / width: faces are about as tall as wide or taller
  double max_aspect = 2.0;
  double slack = 0.25;             // cut-out = bbox grown by this fraction on each side
  int upsample_to_px = 64;         // smaller skin regions are scaled up to this width first
  double min_window_inside = 0.8;  // window area share inside the skin bbox (a face is skin)
  int border_margin_px = 1;        // a region whose bbox comes this close to the image edge is cut
                                   // by it: no candidate (0 = border regions are candidates)
  double part_width_ratio = 1.5;   // a face inside or beside one this much wider is a part of it
                                   // (two eyes are not two faces; 0 = off)
  // a region at least this share of the image height, centred in the middle third, is searched
  // even where it meets the image edge: a close-up's face fills the view (0 = never); it must
  // score close_up_accept_score there
  double border_exempt_height = 0.5;
  double close_up_accept_score = 0.85;
};

/// A relation of the ratio template: mean(bright) > ratio_threshold * mean(dark).
struct TemplateRelation {
  std::string bright;
  std::string dark;
  int group = 1;  // 1..4, weight = group_weights[group - 1]
};

struct RatioTemplateConfig {
  double ratio_threshold = 1.1;
  double accept_score = 0.8;          // weighted fraction of satisfied relations
  double scale_step = 1.1;            // window growth per scale
  double min_cell_px = 1.0;           // smallest template cell (window 14 x 16 cells)
  double min_window_fraction = 0.4;   // window width >= this * candidate bbox width
  double max_window_fraction = 0.85;  // and <= this: a window the blob's full width fits its outline
  int position_steps = 12;            // position step = window width / position_steps (>= 1 px)
  int refine_top = 3;                 // the best coarse windows refined at 1 px and half scale steps (0 = off)
  double black_level_percentile = 0;  // the cut-out's grey less this percentile of it before the ratios (0 = off)
  // a skin region the template rejects is searched once more with its box grown upwards by
  // above_fraction of its height (the forehead may lie above the skin), accepted at
  // above_accept_score (0 = off)
  double above_fraction = 0.15;
  double above_accept_score = 0.85;
  // a skin region narrower than small_below_px that the template rejected with a score of at
  // least small_first_look_score is searched once more with small_black_level_percentile taken
  // off, and accepted at small_accept_score; where that fails, grown upwards as the taller look
  // (0 = off)
  double small_black_level_percentile = 2;
  int small_below_px = 64;
  double small_first_look_score = 0.7;
  double small_accept_score = 0.8;
  std::array<double, 4> group_weights{1, 2, 3, 4};
  std::vector<TemplateRelation> relations;  // empty = the 23 default relations
};

/// Strength as a function of distance: 1 at <= near_m, falling linearly to 0 at far_m.
struct StrengthMapping {
  double near_m = 0.5;
  double far_m = 3.0;
  double Strength(double distance_m) const;
};

/// Where a face's distance comes from: the ratio template's matching window (the paper's
/// scale, the default), the width of the skin region the window was found in, or that width
/// kept within the distances the window allows for any share of the face it may span.
enum class DistanceSource : std::uint8_t { kWindow, kSkin, kSkinWithinWindow };

/// Which detector finds faces: the paper's skin + ratio template (the default, and the one every
/// scenario uses), skin regions searched by OpenCV's Haar cascade or by dlib's HOG detector (real
/// photographs and cameras), or BlazeFace through OpenCV's DNN.
enum class FaceDetectorKind : std::uint8_t { kRatioTemplate, kBlazeFace, kSkinHaar, kSkinHog };

/// face.detector's name for a kind ("ratio_template", "blazeface", "skin_haar", "skin_hog"), and
/// back: the names the face finders are registered under (face_finder_registry.h).
std::string_view Name(FaceDetectorKind kind);
std::optional<FaceDetectorKind> FaceDetectorKindNamed(std::string_view name);

/// The verifier's place in the ratio-template detector (perception/faces/face_verifier.h).
struct FaceVerifierConfig {
  std::string model;                // the model file (a relative path is from the config's folder); empty: none
  double min_score = -0.5;          // an accepted window the verifier scores lower is looked for nearby,
  bool relocate = true;             // and the best window there is the face if it scores at least
  double relocate_min_score = 1.0;  // this; else the candidate is "unverified"
  double min_window_px = 8;         // narrower windows are not verified: too few pixels for a face's edges
  // skin regions at least this wide that fail the shape checks or meet the image's edge are
  // searched too, their windows verified (a face joined to its neck or a neighbour); 0 = never
  int search_refused_min_px = 24;
  double search_refused_min_score = 1.5;  // and such a window must score at least this
};

/// skin_haar and skin_hog: each skin region searched for faces, a face needing its centre in the region.
struct SkinSearchConfig {
  int min_region_px = 24;          // narrower skin regions are not searched
  double slack = 0.5;              // the search reaches this share of the region's size past its box
  double min_face_fraction = 0.3;  // the smallest face searched: this share of the region's shorter side,
  int min_face_px = 24;            // and at least this
};

/// skin_haar: the search by OpenCV's Haar cascade.
struct SkinHaarConfig : SkinSearchConfig {
  // a relative path is from the config's folder
  std::string cascade = "/usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml";
  int min_neighbours = 8;  // the cascade's detections a face needs (OpenCV's minNeighbors)
};

/// skin_hog: the search by dlib's frontal face detector (HOG features, a linear classifier).
struct SkinHogConfig : SkinSearchConfig {
  // every face from 32 px whatever the region's size: dlib's box is 0.96-1.2 of a face's width,
  // and the target counts faces from 40 px
  SkinHogConfig() : SkinSearchConfig{.min_face_fraction = 0.0, .min_face_px = 32} {}
  double min_score = 0.0;  // the classifier's score a face needs (dlib's own threshold is 0)
  // a search box is scaled to at most this many pixels; a larger one is searched for bigger
  // faces only (a 16 Mpx photograph's skin took 10 s and 0.9 GB without it); 0 = no limit
  double max_search_px = 12e6;
};

struct FaceConfig {
  FaceDetectorKind detector = FaceDetectorKind::kRatioTemplate;
  // the detector for real images (`mexi perceive`, `mexi live --camera`); the renders use `detector`
  FaceDetectorKind camera_detector = FaceDetectorKind::kSkinHog;
  SkinHaarConfig skin_haar;
  SkinHogConfig skin_hog;
  std::string blazeface_model = "data/blazeface/face_detection_front_128x128_barracuda.onnx";
  double blazeface_min_score = 0.5;
  double blazeface_box_fraction = 1.0;  // BlazeFace box width / face width
  FaceCandidateConfig candidate;
  RatioTemplateConfig ratio_template;
  FaceVerifierConfig verifier;
  double width_m = 0.15;          // real face width (cheek to cheek; the twin's face pictures)
  double window_fraction = 0.62;  // template window width / face width (measured)
  DistanceSource distance_from = DistanceSource::kWindow;
  double skin_fraction = 0.98;  // skin region width / face width (measured on rendered faces)
  // the shares of a face the window spans on faces of other proportions (skin_within_window)
  double window_fraction_min = 0.45;
  double window_fraction_max = 0.70;
  bool off_axis_correction = true;  // size-based depth -> range along the ray (faces facing the eye)
  StrengthMapping strength{0.5, 3.0};
  int max_faces = 32;           // per eye, best score first
  double max_distance_m = 3.0;  // farther matches are not reported (strength 0 there anyway)
};

struct ToyConfig {
  double ball_diameter_m = 0.07;
  double min_roundness = 0.6;    // semi-minor / semi-major of each ball
  double max_area_ratio = 2.5;   // larger / smaller ball area
  double touch_tolerance = 0.3;  // centre distance within (rA + rB) * (1 +- tol)
  int min_area_px = 12;
  StrengthMapping strength{0.3, 3.0};
};

struct TuxConfig {
  double height_m = 0.35;  // body height the black region spans
  int min_black_area_px = 40;
  double min_white_fraction = 0.05;  // white area / black area
  double max_white_fraction = 1.2;
  double max_white_offset = 0.35;  // |white cx - black cx| / black width
  double yellow_margin = 0.25;     // yellow centre within the black bbox grown by this fraction
  int min_yellow_area_px = 4;
  // the beak and feet together at least this share of the body's area: a size in pixels alone
  // lets specks of yellow near a black helmet make a Tux in a large photograph
  double min_yellow_fraction = 0.01;
  double min_belly_inside = 0.8;  // share of the belly's box inside the body's (0 = no part checks)
  double min_belly_height = 0.3;  // the belly's centre at least this far down the body (of its height)
  double min_belly_width = 0.35;  // the belly spans at least this share of the body's width
  double min_belly_fill = 0.45;   // the belly is an oval: its area at least this share of its box
  double min_distance_m = 0.25;   // nearer (larger) is no Tux
  // Tux stands: a body longer than round_axis_ratio times its width whose long axis leans more
  // than max_tilt_deg from the vertical is a slanted band, no Tux (0 = no check)
  double max_tilt_deg = 30;
  double round_axis_ratio = 1.5;
  StrengthMapping strength{0.5, 3.5};
};

/// Microphones and hearing: level = loudness * (1 m / max(r, min_distance_m))^2 * shadow gain.
/// Where the two microphones are, in the head frame (+x forward, +y left, +z up).
struct MicPositions {
  std::array<double, 3> left_m{0.0, 0.08, 0.0};
  std::array<double, 3> right_m{0.0, -0.08, 0.0};
};

struct SoundConfig {
  MicPositions mics;  // when no model gives them (photos, tests); a run takes the model's
  double min_distance_m = 0.1;
  double head_shadow = 0.5;    // 0 = none; 1 = the far side hears nothing of a source at 90 deg
  double full_scale = 1.0;     // mic level mapped to strength 1
  double min_strength = 0.02;  // weaker sound gives no percept
};

struct FusionConfig {
  double max_angle_deg = 10.0;  // left/right detections of a type closer than this are one object
};

/// Tracks (docs/perception.md#tracks): one per object, kept across ticks by a constant-velocity
/// Kalman filter on its direction; the percepts the behaviours read are the tracks.
struct TrackingConfig {
  bool enabled = true;
  double tick_s = 0.04;                    // the filter's time step (the run's tick)
  double gate_deg = 8.0;                   // a detection joins a track whose predicted direction is this close
  double max_distance_ratio = 1.6;         // ... and whose distance is within this factor (size)
  int max_missed_ticks = 8;                // a track lives on this many ticks without a detection
  double miss_decay = 0.85;                // its strength is multiplied by this each missed tick
  double strength_alpha = 0.5;             // strength and distance: s += alpha * (detected - s)
  double measurement_noise_deg = 0.6;      // direction noise of one detection (1 sigma)
  double acceleration_noise_deg_s2 = 150;  // the filter's process noise (1 sigma)
  double coast_velocity_decay = 0.5;       // a missed tick damps the track's velocity by this
  bool smooth_direction = true;            // detected ticks give the filtered direction (lag) or the detection's
  int max_tracks = 8;                      // per type
};

struct PerceptionConfig {
  CameraIntrinsics camera;
  std::vector<ColorClassConfig> color_classes;
  SegmentationConfig segmentation;
  FaceConfig face;
  ToyConfig toy;
  TuxConfig tux;
  SoundConfig sound;
  FusionConfig fusion;
  TrackingConfig tracking;

  /// Index (1-based class id) of a class by name, 0 when absent.
  int ClassId(const std::string& name) const;
};

/// The 23 default relations of the reconstructed template (docs/perception.md).
std::vector<TemplateRelation> DefaultTemplateRelations();

/// Built-in defaults, equal to config/perception.yaml as shipped.
PerceptionConfig DefaultPerceptionConfig();

/// Loads and validates a YAML file; throws InputError(file, line, what).
PerceptionConfig LoadPerceptionConfig(const std::string& path);
/// Same from YAML text; `file` names it in errors.
PerceptionConfig ParsePerceptionConfig(const std::string& yaml_text, const std::string& file);

/// The config for real images (a camera, a photograph): face.camera_detector finds the faces.
PerceptionConfig ForCameraImages(PerceptionConfig config);

/// Throws InputError(file, 0, what) when a value is out of range.
void ValidatePerceptionConfig(const PerceptionConfig& config, const std::string& file);

}  // namespace mexi
