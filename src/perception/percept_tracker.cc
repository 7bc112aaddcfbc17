#include "perception/percept_tracker.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mexi {

namespace {
constexpr int kMinHitsToCoast = 2;  // a track seen once only is dropped at its first miss
}  // namespace

PerceptTracker::PerceptTracker(const TrackingConfig& config) : config_(config) {
  const std::size_t slots = kTrackedTypes.size() * static_cast<std::size_t>(config.max_tracks);
  tracks_.resize(slots);
  const double dt = config.tick_s;
  const double sa = config.acceleration_noise_deg_s2 * kDegToRad;
  const double sm = config.measurement_noise_deg * kDegToRad;
  for (Track& t : tracks_) {
    t.kf.init(4, 2, 0, CV_64F);
    t.kf.transitionMatrix = (cv::Mat_<double>(4, 4) << 1, 0, dt, 0, 0, 1, 0, dt, 0, 0, 1, 0, 0, 0, 0, 1);
    cv::setIdentity(t.kf.measurementMatrix);
    // white-noise acceleration: Q = sa^2 [dt^4/4 dt^3/2; dt^3/2 dt^2] per axis
    const double q11 = static_cast<double>(sa * sa * std::pow(dt, 4) / 4);
    const double q12 = static_cast<double>(sa * sa * std::pow(dt, 3) / 2);
    const double q22 = static_cast<double>(sa * sa * dt * dt);
    t.kf.processNoiseCov = (cv::Mat_<double>(4, 4) << q11, 0, q12, 0, 0, q11, 0, q12, q12, 0, q22, 0, 0, q12, 0, q22);
    cv::setIdentity(t.kf.measurementNoiseCov, cv::Scalar::all(sm * sm));
    t.measurement = cv::Mat::zeros(2, 1, CV_64F);
  }
  pairs_.reserve(slots * 16);
  joined_.reserve(slots);
  used_.reserve(64);
}

void PerceptTracker::Reset() {
  for (Track& t : tracks_) t.live = false;
}

int PerceptTracker::live_tracks() const {
  return static_cast<int>(std::count_if(tracks_.begin(), tracks_.end(), [](const Track& t) { return t.live; }));
}

void PerceptTracker::Start(Track& t, const Percept& d) {
  t.live = true;
  t.id = next_id_++;
  t.type = d.type;
  t.last = d;
  t.strength = d.strength;
  t.distance_m = d.distance_m;
  t.hits = 1;
  t.missed = 0;
  const double sm = config_.measurement_noise_deg * kDegToRad;
  t.kf.statePost.at<double>(0) = static_cast<double>(d.azimuth_rad + neck_.pan_rad);
  t.kf.statePost.at<double>(1) = static_cast<double>(d.elevation_rad + neck_.tilt_rad);
  t.kf.statePost.at<double>(2) = 0;
  t.kf.statePost.at<double>(3) = 0;
  // the first rate is unknown: up to about 1 rad/s
  cv::setIdentity(t.kf.errorCovPost, cv::Scalar::all(1.0));
  t.kf.errorCovPost.at<double>(0, 0) = t.kf.errorCovPost.at<double>(1, 1) = static_cast<double>(sm * sm);
}

void PerceptTracker::Join(Track& t, const Percept& d) {
  t.measurement.at<double>(0) = static_cast<double>(d.azimuth_rad + neck_.pan_rad);
  t.measurement.at<double>(1) = static_cast<double>(d.elevation_rad + neck_.tilt_rad);
  t.kf.correct(t.measurement);
  t.last = d;
  const double a = config_.strength_alpha;
  t.strength += a * (d.strength - t.strength);
  if (std::isnan(t.distance_m)) {
    t.distance_m = d.distance_m;
  } else if (!std::isnan(d.distance_m)) {
    t.distance_m += a * (d.distance_m - t.distance_m);
  }
  ++t.hits;
  t.missed = 0;
}

void PerceptTracker::Coast(Track& t) {
  ++t.missed;
  if (t.hits < kMinHitsToCoast || t.missed > config_.max_missed_ticks) {
    t.live = false;
    return;
  }
  // the prediction stands (predict() copied it to statePost); the rate fades while unseen
  t.kf.statePost.at<double>(2) *= static_cast<double>(config_.coast_velocity_decay);
  t.kf.statePost.at<double>(3) *= static_cast<double>(config_.coast_velocity_decay);
  t.strength *= config_.miss_decay;
}

void PerceptTracker::Emit(const Track& t, std::vector<Percept>* out) const {
  Percept p = t.last;
  p.track_id = t.id;
  p.missed_ticks = t.missed;
  p.strength = t.strength;
  p.distance_m = t.distance_m;
  // detected this tick: the filtered direction, or the detection's own (smooth_direction off:
  // no lag in the head's control loop); coasting: the filter's prediction
  if (config_.smooth_direction || t.missed > 0) {
    p.azimuth_rad = t.kf.statePost.at<double>(0) - neck_.pan_rad;
    p.elevation_rad = t.kf.statePost.at<double>(1) - neck_.tilt_rad;
  }
  out->push_back(p);
}

// a free slot for a new track of `type`; with none free, the weakest track of that type gives
// way to a stronger detection
PerceptTracker::Track* PerceptTracker::FreeSlot(PerceptType type, double strength) {
  const std::size_t n = static_cast<std::size_t>(config_.max_tracks);
  const std::size_t k =
      static_cast<std::size_t>(std::find(kTrackedTypes.begin(), kTrackedTypes.end(), type) - kTrackedTypes.begin());
  Track* weakest = nullptr;
  for (std::size_t i = k * n; i < (k + 1) * n; ++i) {
    Track& t = tracks_[i];
    if (!t.live) return &t;
    if (weakest == nullptr || t.strength < weakest->strength) weakest = &t;
  }
  return weakest != nullptr && weakest->strength < strength ? weakest : nullptr;
}

void PerceptTracker::Update(const std::vector<Percept>& detections, const NeckPose& neck, std::vector<Percept>* out) {
  neck_ = neck;  // this tick's, for the helpers below
  out->clear();
  for (Track& t : tracks_) {
    if (t.live) t.kf.predict();
  }
  const double gate = config_.gate_deg * kDegToRad;
  used_.assign(detections.size(), 0);
  joined_.assign(tracks_.size(), 0);
  // greedy association, closest pairs first (ties: lower track slot, then detection)
  pairs_.clear();
  for (int i = 0; i < static_cast<int>(tracks_.size()); ++i) {
    const Track& t = tracks_[i];
    if (!t.live) continue;
    const double az = t.kf.statePre.at<double>(0), el = t.kf.statePre.at<double>(1);
    for (int j = 0; j < static_cast<int>(detections.size()); ++j) {
      const Percept& d = detections[j];
      if (d.type != t.type) continue;
      const double angle = std::hypot(d.azimuth_rad + neck_.pan_rad - az, d.elevation_rad + neck_.tilt_rad - el);
      if (angle > gate) continue;
      if (!std::isnan(d.distance_m) && !std::isnan(t.distance_m) && d.distance_m > 0 && t.distance_m > 0) {
        const double ratio = std::max(d.distance_m / t.distance_m, t.distance_m / d.distance_m);
        if (ratio > config_.max_distance_ratio) continue;
      }
      pairs_.push_back({angle, i, j});
    }
  }
  std::sort(pairs_.begin(), pairs_.end(), [](const Pair& a, const Pair& b) {
    if (a.angle != b.angle) return a.angle < b.angle;
    return a.track != b.track ? a.track < b.track : a.detection < b.detection;
  });
  for (const Pair& p : pairs_) {
    if (joined_[p.track] || used_[p.detection]) continue;
    joined_[p.track] = used_[p.detection] = 1;
    Join(tracks_[p.track], detections[p.detection]);
  }
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    if (tracks_[i].live && !joined_[i]) Coast(tracks_[i]);
  }
  for (std::size_t j = 0; j < detections.size(); ++j) {
    const Percept& d = detections[j];
    const bool tracked = std::find(kTrackedTypes.begin(), kTrackedTypes.end(), d.type) != kTrackedTypes.end();
    if (!tracked) continue;
    if (used_[j]) continue;
    if (Track* t = FreeSlot(d.type, d.strength)) Start(*t, d);
  }
  for (const Track& t : tracks_) {
    if (t.live) Emit(t, out);
  }
  for (const Percept& d : detections) {
    if (std::find(kTrackedTypes.begin(), kTrackedTypes.end(), d.type) == kTrackedTypes.end()) out->push_back(d);
  }
}

}  // namespace mexi
