#include "perception/object_detectors.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mexi {

void DetectToys(const std::vector<Region>& regions, int toy_a_id, int toy_b_id, const ToyConfig& config,
                double focal_px, ObjectDetectorScratch* scratch, std::vector<ObjectDetection>* out) {
  using Pair = ObjectDetectorScratch::Pair;
  auto ball_ok = [&](const Region& r) {
    return r.area_px >= config.min_area_px && r.roundness() >= config.min_roundness;
  };
  std::vector<Pair>& pairs = scratch->pairs;
  pairs.clear();
  for (int i = 0; i < static_cast<int>(regions.size()); ++i) {
    if (regions[i].color != toy_a_id || !ball_ok(regions[i])) continue;
    for (int j = 0; j < static_cast<int>(regions.size()); ++j) {
      if (regions[j].color != toy_b_id || !ball_ok(regions[j])) continue;
      const Region& a = regions[i];
      const Region& b = regions[j];
      const double area_ratio = static_cast<double>(std::max(a.area_px, b.area_px)) / std::min(a.area_px, b.area_px);
      if (area_ratio > config.max_area_ratio) continue;
      // the semi-major axis is the radius even when the other ball hides part of this one
      const double touch = a.semi_major_px + b.semi_major_px;
      const double d = std::hypot(a.cx_px - b.cx_px, a.cy_px - b.cy_px);
      const double err = std::abs(d / touch - 1.0);
      if (err > config.touch_tolerance) continue;
      const double fit = config.touch_tolerance > 0 ? 1.0 - err / config.touch_tolerance : 1.0;
      pairs.push_back(
          {i, j, std::clamp(0.5 + 0.5 * fit, 0.0, 1.0) * std::min(1.0, 0.5 * (a.roundness() + b.roundness()) + 0.1)});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& p, const Pair& q) {
    if (p.confidence != q.confidence) return p.confidence > q.confidence;
    return p.a != q.a ? p.a < q.a : p.b < q.b;
  });

  out->clear();
  std::vector<std::uint8_t>& used = scratch->used;
  used.assign(regions.size(), 0);
  for (const Pair& p : pairs) {
    if (used[p.a] || used[p.b]) continue;
    used[p.a] = used[p.b] = 1;
    const Region& a = regions[p.a];
    const Region& b = regions[p.b];
    ObjectDetection t;
    t.box = a.box() | b.box();
    t.cx_px = 0.5 * (a.cx_px + b.cx_px);
    t.cy_px = 0.5 * (a.cy_px + b.cy_px);
    t.size_px = std::max(a.semi_major_px, b.semi_major_px);
    t.distance_m = focal_px * 0.5 * config.ball_diameter_m / t.size_px;
    t.strength = config.strength.Strength(t.distance_m);
    t.confidence = p.confidence;
    t.AddRegion(p.a);
    t.AddRegion(p.b);
    out->push_back(t);
  }
}

namespace {

// Tux's parts in their places: the white belly lies inside the black body (no wider, mostly
// within its box) and in its lower part
bool BellyInPlace(const Region& body, const Region& belly, const TuxConfig& c) {
  if (c.min_belly_inside <= 0) return true;
  const cv::Rect inside = belly.box() & body.box();
  const double share = static_cast<double>(inside.area()) / std::max(1, belly.box().area());
  const bool no_wider = belly.width_px() <= body.width_px();
  const bool wide_enough = belly.width_px() >= c.min_belly_width * body.width_px();
  const bool low = belly.cy_px >= body.y_min + c.min_belly_height * body.height_px();
  return share >= c.min_belly_inside && no_wider && wide_enough && low;
}

// Tux stands upright: a body elongated along a slant is a band or a stripe; a roundish one has
// no direction to judge
bool Upright(const Region& body, const TuxConfig& c) {
  if (c.max_tilt_deg <= 0 || body.semi_minor_px <= 0) return true;
  if (body.semi_major_px / body.semi_minor_px <= c.round_axis_ratio) return true;
  const double tilt_rad = 0.5 * std::numbers::pi - std::abs(body.angle_rad);
  return tilt_rad <= c.max_tilt_deg * kDegToRad;
}

// the beak sits above the belly's middle near the body's column; the feet at the body's bottom
bool YellowInPlace(const Region& body, const Region& belly, const Region& y, const TuxConfig& c) {
  if (c.min_belly_inside <= 0) return true;
  const bool beak = y.cy_px <= belly.cy_px && std::abs(y.cx_px - body.cx_px) <= c.max_white_offset * body.width_px();
  const bool foot = y.cy_px >= body.y_min + 0.75 * body.height_px();
  return beak || foot;
}

// the belly: the largest white oval of a fitting size in the body's column, touching or inside
// the body's box; -1 when none
int FindBelly(const std::vector<Region>& regions, const Region& body, int white_id, const TuxConfig& config,
              const std::vector<std::uint8_t>& used) {
  int belly = -1;
  const cv::Rect grown(body.x_min - 1, body.y_min - 1, body.width_px() + 2, body.height_px() + 2);
  for (int j = 0; j < static_cast<int>(regions.size()); ++j) {
    const Region& w = regions[j];
    if (w.color != white_id || used[j]) continue;
    const double fraction = static_cast<double>(w.area_px) / body.area_px;
    if (fraction < config.min_white_fraction || fraction > config.max_white_fraction) continue;
    if (w.fill() < config.min_belly_fill) continue;
    const bool inside_rows = w.cy_px >= body.y_min && w.cy_px <= body.y_max;
    const bool near_column = std::abs(w.cx_px - body.cx_px) <= config.max_white_offset * body.width_px();
    const bool touches = (w.box() & grown).area() > 0;
    if (inside_rows && near_column && touches && (belly < 0 || w.area_px > regions[belly].area_px)) belly = j;
  }
  return belly;
}

// beak and feet: yellow regions near the body, where a beak or a foot would be
void FindYellowParts(const std::vector<Region>& regions, const Region& body, const Region& belly, int yellow_id,
                     const TuxConfig& config, const std::vector<std::uint8_t>& used, std::vector<int>* yellow) {
  const double mx = config.yellow_margin * body.width_px();
  const double my = config.yellow_margin * body.height_px();
  yellow->clear();
  for (int j = 0; j < static_cast<int>(regions.size()); ++j) {
    const Region& y = regions[j];
    if (y.color != yellow_id || used[j] || y.area_px < config.min_yellow_area_px) continue;
    if (y.cx_px >= body.x_min - mx && y.cx_px <= body.x_max + mx && y.cy_px >= body.y_min - my &&
        y.cy_px <= body.y_max + my && YellowInPlace(body, belly, y, config)) {
      yellow->push_back(j);
    }
  }
}

// at least one yellow part, and all of them a share of the body's area: the yellow is a beak and
// feet, not specks that a large image resolves
bool EnoughYellow(const std::vector<Region>& regions, const Region& body, const std::vector<int>& yellow,
                  const TuxConfig& config) {
  int area_px = 0;
  for (int j : yellow) area_px += regions[j].area_px;
  return !yellow.empty() && area_px >= config.min_yellow_fraction * body.area_px;
}

// body, belly and yellow parts as one detection: position and height from body and belly
ObjectDetection TuxFrom(const std::vector<Region>& regions, int body, int belly, const std::vector<int>& yellow,
                        const TuxConfig& config, double focal_px) {
  ObjectDetection t;
  t.box = regions[body].box() | regions[belly].box();
  t.AddRegion(body);
  t.AddRegion(belly);
  for (int j : yellow) t.AddRegion(j);
  // the belly's hole pulls the black centroid up: the body box gives the position;
  // feet may hang below the body, so body and belly give the height
  t.cx_px = t.box.x + 0.5 * (t.box.width - 1);
  t.cy_px = t.box.y + 0.5 * (t.box.height - 1);
  t.size_px = t.box.height;
  for (int j : yellow) t.box |= regions[j].box();
  t.distance_m = focal_px * config.height_m / t.size_px;
  t.strength = config.strength.Strength(t.distance_m);
  // one yellow part is enough; beak plus feet fit better
  t.confidence = std::min(1.0, 0.7 + 0.1 * static_cast<double>(yellow.size()));
  return t;
}

}  // namespace

void DetectTux(const std::vector<Region>& regions, int black_id, int white_id, int yellow_id, const TuxConfig& config,
               double focal_px, ObjectDetectorScratch* scratch, std::vector<ObjectDetection>* out) {
  out->clear();
  std::vector<std::uint8_t>& used = scratch->used;
  used.assign(regions.size(), 0);
  // regions come largest first, so the largest black body is tried first
  for (int i = 0; i < static_cast<int>(regions.size()); ++i) {
    const Region& body = regions[i];
    if (body.color != black_id || body.area_px < config.min_black_area_px || used[i]) continue;
    if (!Upright(body, config)) continue;
    const int belly = FindBelly(regions, body, white_id, config, used);
    if (belly < 0) continue;
    FindYellowParts(regions, body, regions[belly], yellow_id, config, used, &scratch->yellow);
    if (!EnoughYellow(regions, body, scratch->yellow, config) || !BellyInPlace(body, regions[belly], config)) continue;
    used[i] = used[belly] = 1;
    for (int j : scratch->yellow) used[j] = 1;
    const ObjectDetection t = TuxFrom(regions, i, belly, scratch->yellow, config, focal_px);
    // a plausible size: not nearer than a Tux could stand to the eye
    if (t.distance_m < config.min_distance_m) continue;
    out->push_back(t);
  }
}

std::vector<ObjectDetection> DetectToys(const std::vector<Region>& regions, int toy_a_id, int toy_b_id,
                                        const ToyConfig& config, double focal_px) {
  ObjectDetectorScratch scratch;
  std::vector<ObjectDetection> out;
  DetectToys(regions, toy_a_id, toy_b_id, config, focal_px, &scratch, &out);
  return out;
}

std::vector<ObjectDetection> DetectTux(const std::vector<Region>& regions, int black_id, int white_id, int yellow_id,
                                       const TuxConfig& config, double focal_px) {
  ObjectDetectorScratch scratch;
  std::vector<ObjectDetection> out;
  DetectTux(regions, black_id, white_id, yellow_id, config, focal_px, &scratch, &out);
  return out;
}

}  // namespace mexi
