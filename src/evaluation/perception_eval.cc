#include "evaluation/perception_eval.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include "rig/closed_loop.h"
#include "outputs/image_file.h"
#include "common/input_error.h"
#include "perception/faces/blazeface_detector.h"
#include "perception/faces/haar_face_detector.h"

namespace mexi {

double DetectionCounts::median_distance_rel_error() const {
  if (distance_rel_errors.empty()) return 0.0;
  std::vector<double> v = distance_rel_errors;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(v.begin(), mid));
}

namespace {
bool Contains(const EyeTruth& t, const cv::Point2d& p) {
  return p.x >= t.box_x0_px && p.x <= t.box_x1_px && p.y >= t.box_y0_px && p.y <= t.box_y1_px;
}
cv::Point2d Centre(const cv::Rect& r) { return {r.x + 0.5 * r.width, r.y + 0.5 * r.height}; }
}  // namespace

void ScoreFaces(const std::vector<BuiltActor>& actors, const std::vector<ActorTruth>& truth, int eye,
                cv::Size image_size, const std::vector<ImageDetection>& detections, const FaceScoreConfig& config,
                DetectionCounts* counts) {
  for (std::size_t a = 0; a < actors.size(); ++a) {
    if (actors[a].type != ActorType::kFace) continue;
    const EyeTruth& t = truth[a].eye[eye];
    const bool in_view = t.visible && t.box_x0_px >= 0 && t.box_y0_px >= 0 && t.box_x1_px < image_size.width &&
                         t.box_y1_px < image_size.height;
    const double d = truth[a].distance_m;
    if (!in_view || d < config.min_distance_m || d > config.max_distance_m) continue;
    ++counts->expected;
    const bool haar_sized = t.box_x1_px - t.box_x0_px >= config.haar_min_size_px;
    counts->expected_visible_to_haar += haar_sized ? 1 : 0;
    const auto hit = std::find_if(detections.begin(), detections.end(),
                                  [&](const ImageDetection& det) { return Contains(t, Centre(det.box)); });
    if (hit == detections.end()) continue;
    ++counts->hits;
    counts->hits_visible_to_haar += haar_sized ? 1 : 0;
    if (hit->distance_m > 0) counts->distance_rel_errors.push_back(std::abs(hit->distance_m - d) / d);
  }
  for (const auto& det : detections) {
    ++counts->detections;
    for (std::size_t a = 0; a < actors.size(); ++a) {
      if (actors[a].type == ActorType::kFace && truth[a].eye[eye].visible &&
          Contains(truth[a].eye[eye], Centre(det.box))) {
        ++counts->correct;
        break;
      }
    }
  }
}

std::vector<ImageDetection> FaceDetections(const std::vector<Percept>& percepts) {
  std::vector<ImageDetection> out;
  for (const auto& p : percepts) {
    if (p.type != PerceptType::kFace) continue;
    out.push_back({cv::Rect(p.box_x, p.box_y, p.box_w, p.box_h), std::isnan(p.distance_m) ? -1.0 : p.distance_m});
  }
  return out;
}

}  // namespace mexi

// ---- the face protocol -----------------------------------------------------------------------

namespace mexi {

namespace {

// the eyes' cameras at rest (models/mexi.xml): their midpoint is where the truth measures from
const Eigen::Vector3d kEyesMidpoint_m(0.109, 0.0, 0.479);
constexpr double kEyeHalfBaseline_m = 0.045;
constexpr double kEyeFovyDeg = 60.0;
constexpr double kPi = 3.14159265358979323846;

struct Segment {
  Eigen::Vector3d from, to;
  int ticks = 0;
  FacePlacement placement = FacePlacement::kCentred;
  FaceMotion motion = FaceMotion::kStanding;
  int distance_index = 0;
};

// where a face at distance d stands: centred, or near the left border of the left eye
// (side +1) or the right border of the right eye (side -1), its outer edge margin inside
Eigen::Vector3d PlaceFace(double d, FacePlacement placement, int side, double half_hfov_rad, double margin_rad) {
  if (placement == FacePlacement::kCentred) return kEyesMidpoint_m + Eigen::Vector3d(d, 0, 0);
  const Eigen::Vector3d eye = kEyesMidpoint_m + Eigen::Vector3d(0, side * kEyeHalfBaseline_m, 0);
  const double half_face = std::atan2(0.5 * kFaceWidth_m, d);
  const double theta = side * (half_hfov_rad - half_face - margin_rad);
  return eye + Eigen::Vector3d(d * std::cos(theta), d * std::sin(theta), 0);
}

std::vector<Segment> ProtocolSegments(const FaceProtocolOptions& o, double tick_s, double eye_aspect) {
  const double half_hfov = std::atan(std::tan(0.5 * kEyeFovyDeg * kPi / 180) * eye_aspect);
  const double margin = o.border_margin_deg * kPi / 180;
  const double walk_m = o.walk_speed_m_s * tick_s * (o.walking_ticks - 1);
  std::vector<Segment> segments;
  int side = 1;
  for (int di = 0; di < static_cast<int>(o.distances_m.size()); ++di) {
    const double d = o.distances_m[di];
    for (FacePlacement pl : {FacePlacement::kCentred, FacePlacement::kBorder}) {
      const Eigen::Vector3d at = PlaceFace(d, pl, side, half_hfov, margin);
      segments.push_back({at, at, o.standing_ticks, pl, FaceMotion::kStanding, di});
      // walking: centred from one side of the middle to the other; at the border inwards
      const double dir = pl == FacePlacement::kCentred ? 1.0 : -side;
      const Eigen::Vector3d from = pl == FacePlacement::kCentred ? at - Eigen::Vector3d(0, 0.5 * walk_m, 0) : at;
      segments.push_back(
          {from, from + Eigen::Vector3d(0, dir * walk_m, 0), o.walking_ticks, pl, FaceMotion::kWalking, di});
      if (pl == FacePlacement::kBorder) side = -side;
    }
  }
  return segments;
}

}  // namespace

int FaceCount(FaceSet set) { return set == FaceSet::kLfw ? kLfwFaceCount : kDlibFaceCount; }

std::string FaceTexture(FaceSet set, int face) {
  return set == FaceSet::kLfw ? fmt::format("lfw:{}", face) : fmt::format("photo:dlib_{:02d}", face);
}

Scenario FaceProtocolScenario(int face, const FaceProtocolOptions& o, double tick_s, double eye_aspect,
                              std::vector<FaceProtocolTick>* kinds) {
  if (o.standing_ticks < 2 || o.walking_ticks < 2) {
    throw InputError("face protocol", 0, "segments need at least 2 ticks each");
  }
  Scenario s;
  s.name = fmt::format("face_protocol_{:03d}", face);
  s.file = s.name;
  ActorSpec a;
  a.name = "visitor";
  a.type = ActorType::kFace;
  a.texture = FaceTexture(o.face_set, face);
  kinds->clear();
  int k = 0;
  for (const Segment& seg : ProtocolSegments(o, tick_s, eye_aspect)) {
    a.path.push_back({k * tick_s, seg.from, std::nullopt});
    a.path.push_back({(k + seg.ticks - 1) * tick_s, seg.to, std::nullopt});
    for (int i = 0; i < seg.ticks; ++i) kinds->push_back({seg.placement, seg.motion, seg.distance_index});
    k += seg.ticks;
  }
  s.actors.push_back(a);
  s.duration_s = k * tick_s;
  // an empty servo keyframe: commands come from the script, so the head stays at rest
  s.servo_script.push_back(ServoKeyframe{});
  return s;
}

namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// the protocol's peers and the time they took
struct FacePeers {
  HaarFaceDetector haar;
  bool use_haar = false;
  std::unique_ptr<BlazeFaceDetector> blaze;  // null: no model
  double haar_s = 0, blaze_s = 0;
  int haar_images = 0;

  FacePeers(const FaceProtocolOptions& o) : use_haar(o.haar) {
    if (use_haar && !haar.loaded()) {
      throw InputError(kDefaultHaarCascadePath, 0, "cannot load the Haar cascade (Debian's opencv-data)");
    }
    if (!o.blazeface_model.empty()) {
      blaze = std::make_unique<BlazeFaceDetector>(o.blazeface_model);
      if (!blaze->loaded()) blaze.reset();
    }
  }

  // both peers on one eye image, scored into the row
  void Score(const cv::Mat& image, int eye, const ClosedLoop& loop, const FaceScoreConfig& score,
             FaceProtocolRow* row) {
    const auto& actors = loop.scene().actors;
    if (blaze) {
      const auto t0 = Clock::now();
      std::vector<ImageDetection> found;
      for (const auto& f : blaze->Detect(image)) found.push_back({cv::Rect(f.box), -1});
      blaze_s += SecondsSince(t0);
      ScoreFaces(actors, loop.truth(), eye, image.size(), found, score, &row->blazeface);
    }
    if (!use_haar) return;
    const auto t0 = Clock::now();
    std::vector<ImageDetection> found;
    for (const auto& f : haar.Detect(image, score.haar_min_size_px)) found.push_back({f, -1});
    haar_s += SecondsSince(t0);
    ++haar_images;
    ScoreFaces(actors, loop.truth(), eye, image.size(), found, score, &row->haar);
  }
};

// an eye image where ours missed the face, as rendered (for `mexi perceive`) and with
// everything perception looked at drawn on it
void SaveMiss(const cv::Mat& image, const EyeResult& result, const std::string& dir, int tick, int eye) {
  const std::string stem = fmt::format("{}/miss_{:04d}_{}", dir, tick, eye == 0 ? "left" : "right");
  WriteImageFile(stem + ".png", image);
  cv::Mat annotated = image.clone();
  DrawOverlay(annotated, result, OverlayDetail::kDebug);
  WriteImageFile(stem + "_debug.png", annotated);
}

// one face's scene, ticked through; ours and the peers scored on every eye image
FaceProtocolRow RunProtocolFace(int face, const FaceProtocolOptions& o, const RunConfig& config,
                                const std::string& model_path, const std::string& data_dir, const std::string& out_dir,
                                FacePeers* peers, double* perception_s, int* ticks) {
  FaceScoreConfig score;
  score.min_distance_m = 0.45;  // the nearest segment stands at 0.5 m
  const double tick_s = 1.0 / config.tick_rate_hz;
  const double aspect = static_cast<double>(config.render.eye_width_px) / config.render.eye_height_px;
  std::vector<FaceProtocolTick> kinds;
  const Scenario scenario = FaceProtocolScenario(face, o, tick_s, aspect, &kinds);
  const std::string dir = (std::filesystem::path(out_dir) / scenario.name).string();
  std::filesystem::create_directories(dir);
  ClosedLoop loop(scenario, config, ServoBusOptions{}, model_path, data_dir, dir);
  FaceProtocolRow row;
  row.face = face;
  row.tuned = o.face_set == FaceSet::kLfw && face < o.tuned_faces_below;
  row.ours_by_distance.resize(o.distances_m.size());
  for (int k = 0; k < static_cast<int>(kinds.size()); ++k) {
    loop.Tick(k);
    const FaceProtocolTick& kind = kinds[k];
    DetectionCounts* counts[] = {&row.ours,
                                 &row.ours_by[static_cast<int>(kind.placement)][static_cast<int>(kind.motion)],
                                 &row.ours_by_distance[kind.distance_index]};
    for (int eye = 0; eye < 2; ++eye) {
      const EyeResult& r = eye == 0 ? loop.perception().left() : loop.perception().right();
      const cv::Mat& image = eye == 0 ? loop.left_eye() : loop.right_eye();
      const auto dets = FaceDetections(r.percepts);
      const int missed_before = row.ours.expected - row.ours.hits;
      for (DetectionCounts* c : counts)
        ScoreFaces(loop.scene().actors, loop.truth(), eye, image.size(), dets, score, c);
      if (o.save_misses && row.ours.expected - row.ours.hits > missed_before) SaveMiss(image, r, dir, k, eye);
      peers->Score(image, eye, loop, score, &row);
    }
  }
  *perception_s += loop.times().perception_s;
  *ticks += static_cast<int>(kinds.size());
  return row;
}

}  // namespace

FaceProtocolResult RunFaceProtocol(const FaceProtocolOptions& o, const RunConfig& config, const std::string& model_path,
                                   const std::string& data_dir, const std::string& out_dir) {
  const auto t0 = Clock::now();
  FaceProtocolResult result;
  FacePeers peers(o);
  result.blazeface = peers.blaze != nullptr;
  double perception_s = 0;
  for (int face : o.faces) {
    result.rows.push_back(
        RunProtocolFace(face, o, config, model_path, data_dir, out_dir, &peers, &perception_s, &result.frames));
  }
  result.wall_s = SecondsSince(t0);
  result.ours_ms = result.frames ? 1000 * perception_s / result.frames : 0;
  result.haar_ms = peers.haar_images ? 1000 * peers.haar_s / peers.haar_images : 0;
  result.blazeface_ms = result.frames ? 1000 * peers.blaze_s / (2 * result.frames) : 0;
  return result;
}

}  // namespace mexi
