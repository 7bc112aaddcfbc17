#include "perception/perception.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <spdlog/spdlog.h>

#include "perception/faces/face_finder_registry.h"

namespace mexi {

namespace {

PerceptionConfig WithCamera(PerceptionConfig c, const CameraIntrinsics& camera) {
  c.camera = camera;
  ValidatePerceptionConfig(c, "perception config");
  return c;
}

}  // namespace

// one eye alone sees a face 0.9 m away 0.05 rad off the other eye's direction: without the
// eye's place a detection that passes from one eye to both would jump by that much
void HeadDirection(double u_px, double v_px, const cv::Size& size, double focal_px, const EyePose& pose,
                   const EyePlacement& eye, Percept* p) {
  const double cx = 0.5 * (size.width - 1), cy = 0.5 * (size.height - 1);
  const double azimuth = pose.yaw_rad + std::atan2(cx - u_px, focal_px);
  const double elevation = pose.pitch_rad + std::atan2(cy - v_px, focal_px);
  p->azimuth_rad = azimuth;
  p->elevation_rad = elevation;
  const auto& c = eye.centre_m;
  if (!(p->distance_m > 0.0) || (c[0] == 0.0 && c[1] == 0.0 && c[2] == 0.0 && eye.camera_offset_m == 0.0)) return;
  const double k = eye.camera_offset_m * std::cos(pose.pitch_rad);
  const double d = p->distance_m;
  const double x = c[0] + k * std::cos(pose.yaw_rad) + d * std::cos(elevation) * std::cos(azimuth);
  const double y = c[1] + k * std::sin(pose.yaw_rad) + d * std::cos(elevation) * std::sin(azimuth);
  const double z = c[2] + eye.camera_offset_m * std::sin(pose.pitch_rad) + d * std::sin(elevation);
  p->azimuth_rad = std::atan2(y, x);
  p->elevation_rad = std::atan2(z, std::hypot(x, y));
  p->distance_m = std::sqrt(x * x + y * y + z * z);
}

Perception::Perception(const PerceptionConfig& config, const HeadSensors& sensors, PerceptionExecution execution)
    : config_(WithCamera(config, sensors.eye)),
      lut_(config_.color_classes),
      left_pipeline_{ColorSegmenter(&lut_, config_.segmentation), MakeFaceFinder(config_.face), {}, {}},
      right_pipeline_{ColorSegmenter(&lut_, config_.segmentation), MakeFaceFinder(config_.face), {}, {}},
      helper_(execution.parallel_eyes ? std::make_unique<HelperThread>() : nullptr),
      skin_id_(config_.ClassId("skin")),
      toy_a_id_(config_.ClassId("toy_a")),
      toy_b_id_(config_.ClassId("toy_b")),
      black_id_(config_.ClassId("tux_black")),
      white_id_(config_.ClassId("tux_white")),
      yellow_id_(config_.ClassId("tux_yellow")),
      mics_(sensors.mics),
      left_placement_(sensors.left_eye),
      right_placement_(sensors.right_eye),
      tracker_(config_.tracking) {
  fused_.reserve(32);
  class_colors_.push_back(cv::Scalar(128, 128, 128));
  for (const auto& c : config_.color_classes) {
    class_colors_.push_back(cv::Scalar(c.draw_bgr[0], c.draw_bgr[1], c.draw_bgr[2]));
  }
}

Perception Perception::FromFile(const std::string& config_path) {
  return Perception(LoadPerceptionConfig(config_path));
}

std::string_view Name(FrameFault fault) {
  switch (fault) {
    case FrameFault::kNone: return "none";
    case FrameFault::kEmpty: return "an empty image";
    case FrameFault::kWrongType: return "not an 8-bit BGR image";
    case FrameFault::kTooSmall: return "an image too small to look at";
    case FrameFault::kBlack: return "an all-black image (a covered or dead camera, or nothing rendered?)";
    case FrameFault::kOpenCvError: return "an image OpenCV failed on";
  }
  return "?";
}

namespace {

// no byte above `level`; stops at the first brighter one, so a normal frame costs a few bytes
bool IsBlack(const cv::Mat& bgr, int level) {
  const std::size_t row_bytes = static_cast<std::size_t>(bgr.cols) * bgr.elemSize();
  for (int y = 0; y < bgr.rows; ++y) {
    const std::uint8_t* p = bgr.ptr<std::uint8_t>(y);
    if (std::any_of(p, p + row_bytes, [level](std::uint8_t v) { return v > level; })) return false;
  }
  return true;
}

}  // namespace

std::uint64_t Perception::rejected_frames() const {
  std::uint64_t n = 0;
  for (std::size_t f = 1; f < kFrameFaultCount; ++f) n += rejected_[f];
  return n;
}

void Perception::CountRefusal(const cv::Mat& bgr, const EyeResult& r) {
  const auto f = static_cast<std::size_t>(r.fault);
  const std::uint64_t n = ++rejected_[f];
  if (n < next_log_[f]) return;
  next_log_[f] = next_log_[f] == 0 ? 10 : next_log_[f] * 10;
  const char* side = r.eye == Eye::kRight ? "right" : "left";
  const std::string& detail = PipelineFor(r.eye).fault_detail;
  if (n == 1) {
    spdlog::warn(
        "perception: {} eye: {} ({}x{}, type {}{}{}): no percepts from it (further ones are counted, "
        "logged at 10, 100, ...)",
        side, Name(r.fault), bgr.cols, bgr.rows, bgr.type(), detail.empty() ? "" : ": ", detail);
  } else {
    spdlog::warn("perception: {} eye images refused so far as {} (latest: {} eye)", n, Name(r.fault), side);
  }
}

void Perception::ProcessEye(const cv::Mat& bgr, Eye eye, EyeResult* r) {
  Examine(bgr, eye, EyePose{}, EyePlacement{}, r);
  if (r->fault != FrameFault::kNone) CountRefusal(bgr, *r);
}

void Perception::Examine(const cv::Mat& bgr, Eye eye, const EyePose& pose, const EyePlacement& placement,
                         EyeResult* r) {
  r->eye = eye;
  r->fault = FrameFault::kNone;
  r->image_size = bgr.size();
  r->class_colors = class_colors_;
  EyePipeline& pipeline = PipelineFor(eye);
  pipeline.fault_detail.clear();
  FrameFault fault = FrameFault::kNone;
  if (bgr.empty()) {
    fault = FrameFault::kEmpty;
  } else if (bgr.dims != 2 || bgr.type() != CV_8UC3) {
    fault = FrameFault::kWrongType;
  } else if (bgr.rows < kMinFrameSidePx || bgr.cols < kMinFrameSidePx) {
    fault = FrameFault::kTooSmall;
  } else if (IsBlack(bgr, kBlackLevel)) {
    fault = FrameFault::kBlack;
  } else {
    try {
      Look(bgr, eye, pose, placement, &pipeline, r);
    } catch (const cv::Exception& e) {
      fault = FrameFault::kOpenCvError;
      pipeline.fault_detail = e.what();
    }
  }
  if (fault != FrameFault::kNone) {
    r->fault = fault;
    r->percepts.clear();
    r->face_candidates.clear();
    r->toys.clear();
    r->tuxes.clear();
    r->regions.clear();
  }
}

void Perception::Look(const cv::Mat& bgr, Eye eye, const EyePose& pose, const EyePlacement& placement,
                      EyePipeline* pipeline, EyeResult* r) {
  r->percepts.clear();
  r->face_candidates.clear();
  r->toys.clear();
  r->tuxes.clear();
  r->regions.clear();
  // the field of view is fixed; the focal length follows the frame's height
  r->focal_px = config_.camera.FocalPxForHeight(bgr.rows);

  pipeline->segmenter.Segment(bgr);
  r->regions = pipeline->segmenter.regions();

  pipeline->faces->Find(bgr, r->regions, skin_id_, r->focal_px, &r->face_candidates);
  DetectToys(r->regions, toy_a_id_, toy_b_id_, config_.toy, r->focal_px, &pipeline->objects, &r->toys);
  DetectTux(r->regions, black_id_, white_id_, yellow_id_, config_.tux, r->focal_px, &pipeline->objects, &r->tuxes);
  MakePercepts(eye, pose, placement, r);
}

// the eye's percepts from its faces, toys and Tux, their directions head-relative
void Perception::MakePercepts(Eye eye, const EyePose& pose, const EyePlacement& placement, EyeResult* r) {
  r->percepts.clear();
  const auto add = [&](PerceptType type, double strength, const cv::Rect& box, double cx_px, double cy_px,
                       double distance_m) {
    Percept p;
    p.type = type;
    p.strength = strength;
    p.box_x = box.x;
    p.box_y = box.y;
    p.box_w = box.width;
    p.box_h = box.height;
    p.image_x_px = cx_px;
    p.image_y_px = cy_px;
    p.distance_m = distance_m;
    p.eye = eye;
    HeadDirection(p.image_x_px, p.image_y_px, r->image_size, r->focal_px, pose, placement, &p);
    r->percepts.push_back(p);
  };
  for (const auto& c : r->face_candidates) {
    if (c.verdict != CandidateVerdict::kFace) continue;
    const cv::Rect box(static_cast<int>(std::lround(c.match.x_px)), static_cast<int>(std::lround(c.match.y_px)),
                       static_cast<int>(std::lround(c.match.width_px())),
                       static_cast<int>(std::lround(c.match.height_px())));
    add(PerceptType::kFace, c.strength, box, c.match.x_px + 0.5 * c.match.width_px(),
        c.match.y_px + 0.5 * c.match.height_px(), c.distance_m);
  }
  for (const auto& t : r->toys) add(PerceptType::kToy, t.strength, t.box, t.cx_px, t.cy_px, t.distance_m);
  for (const auto& t : r->tuxes) add(PerceptType::kTux, t.strength, t.box, t.cx_px, t.cy_px, t.distance_m);
}

void Perception::LookAtLeftEye(void* job) {
  const auto* j = static_cast<const EyeJob*>(job);
  j->perception->Examine(*j->bgr, Eye::kLeft, j->pose, j->perception->left_placement_, &j->perception->left_);
}

void Perception::Process(const cv::Mat& left_bgr, const cv::Mat& right_bgr, const SoundInput& sound,
                         const SensorPoses& poses, PerceptFrame* out) {
  const bool one_image = !left_bgr.empty() && left_bgr.data == right_bgr.data && left_bgr.size == right_bgr.size &&
                         left_bgr.step == right_bgr.step && left_bgr.type() == right_bgr.type();
  if (one_image) {
    Examine(left_bgr, Eye::kLeft, poses.left_eye, left_placement_, &left_);
    SeeWithTheRightEyeToo(poses.right_eye);
  } else if (helper_) {
    // the left eye on the helper thread, the right one here; each with its own pipeline
    EyeJob left_job{this, &left_bgr, poses.left_eye};
    helper_->Post(&LookAtLeftEye, &left_job);
    try {
      Examine(right_bgr, Eye::kRight, poses.right_eye, right_placement_, &right_);
    } catch (...) {
      helper_->Wait();  // the job points into this frame
      throw;
    }
    helper_->Wait();
  } else {
    Examine(left_bgr, Eye::kLeft, poses.left_eye, left_placement_, &left_);
    Examine(right_bgr, Eye::kRight, poses.right_eye, right_placement_, &right_);
  }
  if (left_.fault != FrameFault::kNone) CountRefusal(left_bgr, left_);
  if (right_.fault != FrameFault::kNone) CountRefusal(right_bgr, right_);
  fused_.clear();
  for (PerceptType type : {PerceptType::kFace, PerceptType::kToy, PerceptType::kTux}) {
    Fuse(type, &fused_);
  }
  mic_levels_ = ComputeMicLevels(sound, mics_, config_.sound);
  Percept noise;
  if (MakeNoisePercept(mic_levels_, mics_, config_.sound, &noise)) fused_.push_back(noise);
  if (config_.tracking.enabled) {
    tracker_.Update(fused_, poses.neck, &out->percepts);
  } else {
    out->percepts.assign(fused_.begin(), fused_.end());
  }
}

void Perception::SeeWithTheRightEyeToo(const EyePose& right_pose) {
  right_ = left_;  // the vectors keep their capacity
  right_.eye = Eye::kRight;
  right_pipeline_.fault_detail = left_pipeline_.fault_detail;
  if (right_.fault == FrameFault::kNone) MakePercepts(Eye::kRight, right_pose, right_placement_, &right_);
}

void Perception::Fuse(PerceptType type, std::vector<Percept>* out) {
  // greedy: the closest left/right pair in direction first; both within max_angle_deg
  const double max_angle = config_.fusion.max_angle_deg * kDegToRad;
  using Match = FusionScratch::Match;
  auto& [ls, rs, matches, lused, rused] = fusion_;
  ls.clear();
  rs.clear();
  matches.clear();
  for (const auto& p : left_.percepts) {
    if (p.type == type) ls.push_back(&p);
  }
  for (const auto& p : right_.percepts) {
    if (p.type == type) rs.push_back(&p);
  }
  for (int i = 0; i < static_cast<int>(ls.size()); ++i) {
    for (int j = 0; j < static_cast<int>(rs.size()); ++j) {
      const double a = std::hypot(ls[i]->azimuth_rad - rs[j]->azimuth_rad, ls[i]->elevation_rad - rs[j]->elevation_rad);
      if (a <= max_angle) matches.push_back({a, i, j});
    }
  }
  std::sort(matches.begin(), matches.end(), [](const Match& a, const Match& b) {
    if (a.angle != b.angle) return a.angle < b.angle;
    return a.l != b.l ? a.l < b.l : a.r < b.r;
  });
  lused.assign(ls.size(), 0);
  rused.assign(rs.size(), 0);
  for (const Match& m : matches) {
    if (lused[m.l] || rused[m.r]) continue;
    lused[m.l] = rused[m.r] = 1;
    const Percept& a = *ls[m.l];
    const Percept& b = *rs[m.r];
    // the image box comes from the eye that sees it more strongly (ties: left)
    Percept f = b.strength > a.strength ? b : a;
    f.strength = std::max(a.strength, b.strength);
    f.azimuth_rad = 0.5 * (a.azimuth_rad + b.azimuth_rad);
    f.elevation_rad = 0.5 * (a.elevation_rad + b.elevation_rad);
    f.distance_m = 0.5 * (a.distance_m + b.distance_m);
    f.eye = Eye::kBoth;
    out->push_back(f);
  }
  for (size_t i = 0; i < ls.size(); ++i) {
    if (!lused[i]) out->push_back(*ls[i]);
  }
  for (size_t j = 0; j < rs.size(); ++j) {
    if (!rused[j]) out->push_back(*rs[j]);
  }
}

}  // namespace mexi
