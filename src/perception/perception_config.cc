#include "perception/perception_config.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <numbers>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common/input_error.h"
#include "common/yaml_fields.h"
#include "perception/face_finder_registry.h"
#include "perception/ratio_template.h"

namespace mexi {

double CameraIntrinsics::FocalPx() const { return FocalPxForHeight(height_px); }

double CameraIntrinsics::FocalPxForHeight(int rows) const {
  const double half_fovy = 0.5 * fovy_deg * kDegToRad;
  return 0.5 * rows / std::tan(half_fovy);
}

double StrengthMapping::Strength(double distance_m) const {
  if (!std::isfinite(distance_m)) return 0.0;
  if (distance_m <= near_m) return 1.0;
  if (distance_m >= far_m) return 0.0;
  return (far_m - distance_m) / (far_m - near_m);
}

int PerceptionConfig::ClassId(const std::string& name) const {
  for (size_t i = 0; i < color_classes.size(); ++i) {
    if (color_classes[i].name == name) return static_cast<int>(i) + 1;
  }
  return 0;
}

std::vector<TemplateRelation> DefaultTemplateRelations() {
  // bright > dark; group 4 = most relevant (docs/perception.md, measured on LFW)
  return {
      {"L_forehead", "L_eye", 4},  {"R_forehead", "R_eye", 4},  {"L_temple", "L_eye", 1},   {"R_temple", "R_eye", 1},
      {"nose_bridge", "L_eye", 3}, {"nose_bridge", "R_eye", 3}, {"L_cheek", "L_eye", 2},    {"R_cheek", "R_eye", 2},
      {"nose_tip", "mouth", 3},    {"L_cheek", "mouth", 2},     {"R_cheek", "mouth", 2},    {"M_forehead", "L_eye", 4},
      {"M_forehead", "R_eye", 4},  {"nose_tip", "L_eye", 2},    {"nose_tip", "R_eye", 2},   {"chin", "mouth", 1},
      {"L_jaw", "mouth", 1},       {"R_jaw", "mouth", 1},       {"upper_lip", "mouth", 3},  {"M_forehead", "mouth", 3},
      {"nose_bridge", "mouth", 3}, {"L_forehead", "mouth", 3},  {"R_forehead", "mouth", 3},
  };
}

std::string_view Name(FaceDetectorKind kind) {
  const FaceFinderRegistration* f = FindFaceFinder(kind);
  return f != nullptr ? f->name : "?";
}

std::optional<FaceDetectorKind> FaceDetectorKindNamed(std::string_view name) {
  const FaceFinderRegistration* f = FindFaceFinder(name);
  if (f == nullptr) return std::nullopt;
  return f->kind;
}

namespace {

// in the order the config's message names them
constexpr std::array kColorSpaces = {ColorSpace::kYCrCb, ColorSpace::kHsv, ColorSpace::kRg, ColorSpace::kRgb};

}  // namespace

std::string_view Name(ColorSpace space) {
  switch (space) {
    case ColorSpace::kYCrCb: return "ycrcb";
    case ColorSpace::kHsv: return "hsv";
    case ColorSpace::kRg: return "rg";
    case ColorSpace::kRgb: return "rgb";
  }
  return "?";
}

std::optional<ColorSpace> ColorSpaceNamed(std::string_view name) {
  for (const ColorSpace space : kColorSpaces) {
    if (name == Name(space)) return space;
  }
  return std::nullopt;
}

PerceptionConfig DefaultPerceptionConfig() {
  PerceptionConfig c;
  // order = priority: toy and tux colours first, so yellow/orange never becomes skin
  c.color_classes = {
      {"tux_yellow", {{ColorSpace::kHsv, {40, 0.55, 0.45}, {70, 1.0, 1.0}}}, {0, 255, 255}, {}},
      {"toy_a", {{ColorSpace::kHsv, {90, 0.45, 0.2}, {150, 1.0, 1.0}}}, {0, 200, 0}, {}},
      {"toy_b", {{ColorSpace::kHsv, {270, 0.45, 0.2}, {330, 1.0, 1.0}}}, {255, 0, 255}, {}},
      // light skin in the narrow rg box; darker skin (below Y 120) reaches a higher r
      {"skin",
       {{ColorSpace::kYCrCb, {50, 133, 77}, {240, 173, 127}}},
       {180, 105, 255},
       {{{ColorSpace::kRg, {0.36, 0.28, 90}, {0.465, 0.363, 765}}},
        {{ColorSpace::kRg, {0.36, 0.25, 90}, {0.60, 0.363, 765}}, {ColorSpace::kYCrCb, {0, 0, 0}, {120, 255, 255}}}}},
      {"tux_black", {{ColorSpace::kHsv, {0, 0, 0}, {360, 1.0, 0.18}}}, {90, 90, 90}, {}},
      {"tux_white", {{ColorSpace::kHsv, {0, 0, 0.64}, {360, 0.15, 1.0}}}, {255, 255, 255}, {}},
  };
  c.face.ratio_template.relations = DefaultTemplateRelations();
  return c;
}

namespace {

namespace y = mexi::yaml;

constexpr int kMaxPx = 1 << 30;

// the reads of one file: every error names it, the line and the field
struct Reader {
  const std::string& file;

  void Check(bool ok, const YAML::Node& node, const std::string& what) const {
    if (!ok) y::Fail(file, node, what);
  }
};

void ReadStrength(const Reader& r, const YAML::Node& n, StrengthMapping* s) {
  if (!n.IsDefined()) return;
  y::CheckKeys(r.file, n, "strength", {"near_m", "far_m"});
  y::Get(r.file, n, "near_m", &s->near_m, 0.0, 1000.0);
  y::Get(r.file, n, "far_m", &s->far_m, 0.0, 1000.0);
  r.Check(s->far_m > s->near_m, n, "strength needs 0 <= near_m < far_m");
}

// "'a', 'b' or 'c'": the names a key may take
std::string OneOf(const std::vector<std::string_view>& names) {
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) list += i + 1 == names.size() ? " or " : ", ";
    list += "'" + std::string(names[i]) + "'";
  }
  return list;
}

// "a, b, c"
std::string ListOf(const std::vector<std::string_view>& names) {
  std::string list;
  for (std::string_view name : names) list += (list.empty() ? "" : ", ") + std::string(name);
  return list;
}

// a rule's space, by its name (the default's where none is given)
ColorSpace ReadColorSpace(const Reader& r, const YAML::Node& n) {
  std::string name(Name(ColorRule{}.space));  // the default
  y::Get(r.file, n, "space", &name);
  const std::optional<ColorSpace> space = ColorSpaceNamed(name);
  if (!space) {
    std::vector<std::string_view> names;
    for (const ColorSpace c : kColorSpaces) names.push_back(Name(c));
    y::Fail(r.file, n["space"].IsDefined() ? n["space"] : n,
            "unknown colour space '" + name + "' (" + ListOf(names) + ")");
  }
  return *space;
}

// space, min and max of `n`: a rule of a `rules` list, or a one-rule class itself
ColorRule ReadRule(const Reader& r, const YAML::Node& n) {
  ColorRule rule;
  rule.space = ReadColorSpace(r, n);
  r.Check(n["min"].IsDefined() && n["max"].IsDefined(), n, "a colour rule needs min and max");
  y::Get(r.file, n, "min", &rule.min, -1000.0, 1000.0);
  y::Get(r.file, n, "max", &rule.max, -1000.0, 1000.0);
  for (int i = 0; i < 3; ++i) {
    const bool hue_wraps = rule.space == ColorSpace::kHsv && i == 0;
    r.Check(hue_wraps || rule.min[i] <= rule.max[i], n["min"],
            "colour rule min must not exceed max (channel " + std::to_string(i) + ")");
  }
  return rule;
}

void ReadColorClasses(const Reader& r, const YAML::Node& n, PerceptionConfig* c) {
  y::List(r.file, n, "color_classes", 1);
  c->color_classes.clear();
  for (const auto& item : n) {
    y::CheckKeys(r.file, item, "colour class", {"name", "rules", "any_of", "space", "min", "max", "draw_bgr"});
    ColorClassConfig cls;
    cls.name = y::String(r.file, y::Require(r.file, item, "name", "colour class"), "name");
    r.Check(!cls.name.empty(), item, "a colour class needs a name");
    r.Check(c->ClassId(cls.name) == 0, item, "colour class '" + cls.name + "' defined twice");
    if (const YAML::Node rules = item["rules"]; rules.IsDefined()) {
      for (const auto& rule : y::List(r.file, rules, "rules", 1)) {
        y::CheckKeys(r.file, rule, "colour rule", {"space", "min", "max"});
        cls.rules.push_back(ReadRule(r, rule));
      }
    } else if (!item["any_of"].IsDefined()) {
      r.Check(item["space"].IsDefined() || item["min"].IsDefined() || item["max"].IsDefined(), item,
              "colour class '" + cls.name + "' needs rules, any_of or min/max");
      cls.rules.push_back(ReadRule(r, item));
    }
    if (const YAML::Node any_of = item["any_of"]; any_of.IsDefined()) {
      for (const auto& alternative : y::List(r.file, any_of, "any_of", 1)) {
        std::vector<ColorRule>& rules = cls.any_of.emplace_back();
        for (const auto& rule : y::List(r.file, alternative, "any_of alternative", 1)) {
          y::CheckKeys(r.file, rule, "colour rule", {"space", "min", "max"});
          rules.push_back(ReadRule(r, rule));
        }
      }
    }
    y::Get(r.file, item, "draw_bgr", &cls.draw_bgr, 0, 255);
    c->color_classes.push_back(std::move(cls));
  }
  r.Check(c->color_classes.size() < 255, n, "at most 254 colour classes");
}

void ReadCandidate(const Reader& r, const YAML::Node& c, FaceCandidateConfig* candidate) {
  const std::string& file = r.file;
  y::CheckKeys(file, c, "face.candidate",
               {"min_area_px", "min_width_px", "max_axis_ratio", "min_fill", "min_aspect", "max_aspect", "slack",
                "upsample_to_px", "min_window_inside", "border_margin_px", "part_width_ratio", "border_exempt_height",
                "close_up_accept_score"});
  auto& k = *candidate;
  y::Get(file, c, "close_up_accept_score", &k.close_up_accept_score, 1e-6, 1.0);
  y::Get(file, c, "border_exempt_height", &k.border_exempt_height, 0.0, 1.0);
  y::Get(file, c, "border_margin_px", &k.border_margin_px, 0, 10000);
  y::Get(file, c, "part_width_ratio", &k.part_width_ratio, 0.0, 100.0);
  y::Get(file, c, "min_area_px", &k.min_area_px, 0, kMaxPx);
  y::Get(file, c, "min_width_px", &k.min_width_px, 0, 1 << 20);
  y::Get(file, c, "max_axis_ratio", &k.max_axis_ratio, 1.0, 1000.0);
  y::Get(file, c, "min_fill", &k.min_fill, 0.0, 1.0);
  y::Get(file, c, "slack", &k.slack, 0.0, 2.0);
  y::Get(file, c, "min_aspect", &k.min_aspect, 1e-3, 1000.0);
  y::Get(file, c, "max_aspect", &k.max_aspect, 1e-3, 1000.0);
  r.Check(k.max_aspect >= k.min_aspect, c, "face candidate aspect needs 0 < min_aspect <= max_aspect");
  y::Get(file, c, "upsample_to_px", &k.upsample_to_px, 0, 512);
  y::Get(file, c, "min_window_inside", &k.min_window_inside, 0.0, 1.0);
}

void ReadRatioTemplate(const Reader& r, const YAML::Node& t, RatioTemplateConfig* ratio_template) {
  const std::string& file = r.file;
  y::CheckKeys(file, t, "face.template",
               {"ratio_threshold", "accept_score", "scale_step", "min_cell_px", "min_window_fraction",
                "max_window_fraction", "position_steps", "refine_top", "black_level_percentile", "above_fraction",
                "above_accept_score", "small_black_level_percentile", "small_below_px", "small_first_look_score",
                "small_accept_score", "group_weights", "relations"});
  auto& k = *ratio_template;
  y::Get(file, t, "refine_top", &k.refine_top, 0, 16);
  y::Get(file, t, "black_level_percentile", &k.black_level_percentile, 0.0, 50.0);
  y::Get(file, t, "above_fraction", &k.above_fraction, 0.0, 1.0);
  y::Get(file, t, "above_accept_score", &k.above_accept_score, 1e-6, 1.0);
  y::Get(file, t, "small_black_level_percentile", &k.small_black_level_percentile, 0.0, 50.0);
  y::Get(file, t, "small_below_px", &k.small_below_px, 0, 4096);
  y::Get(file, t, "small_first_look_score", &k.small_first_look_score, 0.0, 1.0);
  y::Get(file, t, "small_accept_score", &k.small_accept_score, 1e-6, 1.0);
  y::Get(file, t, "ratio_threshold", &k.ratio_threshold, 1.0, 1000.0);
  y::Get(file, t, "accept_score", &k.accept_score, 1e-6, 1.0);
  y::Get(file, t, "scale_step", &k.scale_step, 1.01, 2.0);
  y::Get(file, t, "min_cell_px", &k.min_cell_px, 0.5, 1000.0);
  y::Get(file, t, "min_window_fraction", &k.min_window_fraction, 0.0, 100.0);
  y::Get(file, t, "max_window_fraction", &k.max_window_fraction, 0.0, 100.0);
  r.Check(k.max_window_fraction >= k.min_window_fraction, t,
          "window fractions need 0 <= min_window_fraction <= max_window_fraction");
  y::Get(file, t, "position_steps", &k.position_steps, 1, 1000);
  y::Get(file, t, "group_weights", &k.group_weights, 0.0, 1000.0);
  if (const YAML::Node rel = t["relations"]; rel.IsDefined()) {
    k.relations.clear();
    for (const auto& item : y::List(file, rel, "relations", 1)) {
      r.Check(item.IsSequence() && item.size() == 3, item, "a relation is [bright_region, dark_region, group]");
      TemplateRelation tr{y::String(file, item[0], "relation"), y::String(file, item[1], "relation"),
                          static_cast<int>(y::Integer(file, item[2], "relation group", 1, 4))};
      r.Check(TemplateRegionId(tr.bright) >= 0, item[0], "unknown template region '" + tr.bright + "'");
      r.Check(TemplateRegionId(tr.dark) >= 0, item[1], "unknown template region '" + tr.dark + "'");
      k.relations.push_back(tr);
    }
  }
}

void ReadVerifier(const Reader& r, const YAML::Node& v, FaceVerifierConfig* verifier) {
  const std::string& file = r.file;
  y::CheckKeys(file, v, "face.verifier",
               {"model", "min_score", "min_window_px", "relocate", "relocate_min_score", "search_refused_min_px",
                "search_refused_min_score"});
  if (y::Get(file, v, "model", &verifier->model) && !verifier->model.empty()) {
    const std::filesystem::path model(verifier->model);
    if (model.is_relative()) verifier->model = (std::filesystem::path(file).parent_path() / model).string();
  }
  y::Get(file, v, "min_score", &verifier->min_score, -100.0, 100.0);
  y::Get(file, v, "min_window_px", &verifier->min_window_px, 0.0, 1e5);
  y::Get(file, v, "relocate", &verifier->relocate);
  y::Get(file, v, "relocate_min_score", &verifier->relocate_min_score, -100.0, 100.0);
  y::Get(file, v, "search_refused_min_px", &verifier->search_refused_min_px, 0, 1 << 20);
  y::Get(file, v, "search_refused_min_score", &verifier->search_refused_min_score, -100.0, 100.0);
}

// the keys every skin search has, besides its own
void ReadSkinSearch(const std::string& file, const YAML::Node& n, std::string_view name,
                    std::span<const std::string_view> own, SkinSearchConfig* s) {
  static constexpr std::array<std::string_view, 4> kKeys = {"min_region_px", "slack", "min_face_fraction",
                                                            "min_face_px"};
  y::CheckKeys(file, n, name, kKeys, own);
  y::Get(file, n, "min_region_px", &s->min_region_px, 1, 1 << 20);
  y::Get(file, n, "slack", &s->slack, 0.0, 5.0);
  y::Get(file, n, "min_face_fraction", &s->min_face_fraction, 0.0, 1.0);
  y::Get(file, n, "min_face_px", &s->min_face_px, 1, 1 << 20);
}

void ReadSkinHaar(const Reader& r, const YAML::Node& n, SkinHaarConfig* h) {
  const std::string& file = r.file;
  static constexpr std::array<std::string_view, 2> kOwn = {"cascade", "min_neighbours"};
  ReadSkinSearch(file, n, "face.skin_haar", kOwn, h);
  if (y::Get(file, n, "cascade", &h->cascade) && std::filesystem::path(h->cascade).is_relative()) {
    h->cascade = (std::filesystem::path(file).parent_path() / h->cascade).string();  // beside the config
  }
  y::Get(file, n, "min_neighbours", &h->min_neighbours, 0, 1000);
}

void ReadSkinHog(const Reader& r, const YAML::Node& n, SkinHogConfig* h) {
  static constexpr std::array<std::string_view, 2> kOwn = {"min_score", "max_search_px"};
  ReadSkinSearch(r.file, n, "face.skin_hog", kOwn, h);
  y::Get(r.file, n, "min_score", &h->min_score, -10.0, 10.0);
  y::Get(r.file, n, "max_search_px", &h->max_search_px, 0.0, 1e9);
}

// face.detector and face.camera_detector
void ReadDetectorKind(const Reader& r, const YAML::Node& n, const char* key, FaceDetectorKind* kind) {
  const YAML::Node d = n[key];
  if (!d.IsDefined()) return;
  std::string name;
  y::Get(r.file, n, key, &name);
  const std::optional<FaceDetectorKind> named = FaceDetectorKindNamed(name);
  if (!named) {
    std::vector<std::string_view> names;
    for (const FaceFinderRegistration& f : FaceFinderRegistry()) names.push_back(f.name);
    y::Fail(r.file, d, std::string(key) + " must be " + OneOf(names));
  }
  *kind = *named;
}

void ReadFace(const Reader& r, const YAML::Node& n, FaceConfig* f) {
  const std::string& file = r.file;
  // the keys packed, as clang-format packs a list of up to 19 (at 20 it goes one to a line)
  // clang-format off
  static constexpr std::array<std::string_view, 13> kKeys = {
      "candidate", "template", "width_m", "window_fraction", "strength", "max_faces", "max_distance_m",
      "distance_from", "skin_fraction", "window_fraction_min", "window_fraction_max", "off_axis_correction",
      "verifier"};
  // which detector finds faces, and the settings of those that are no ratio template
  static constexpr std::array<std::string_view, 7> kDetectorKeys = {
      "detector", "camera_detector", "skin_haar", "skin_hog", "blazeface_model", "blazeface_min_score",
      "blazeface_box_fraction"};
  // clang-format on
  y::CheckKeys(file, n, "face", kKeys, kDetectorKeys);
  if (const YAML::Node v = n["verifier"]; v.IsDefined()) ReadVerifier(r, v, &f->verifier);
  if (const YAML::Node h = n["skin_haar"]; h.IsDefined()) ReadSkinHaar(r, h, &f->skin_haar);
  if (const YAML::Node h = n["skin_hog"]; h.IsDefined()) ReadSkinHog(r, h, &f->skin_hog);
  ReadDetectorKind(r, n, "detector", &f->detector);
  ReadDetectorKind(r, n, "camera_detector", &f->camera_detector);
  y::Get(file, n, "blazeface_model", &f->blazeface_model);
  y::Get(file, n, "blazeface_min_score", &f->blazeface_min_score, 0.01, 0.99);
  y::Get(file, n, "blazeface_box_fraction", &f->blazeface_box_fraction, 0.1, 5.0);
  if (const YAML::Node d = n["distance_from"]; d.IsDefined()) {
    std::string source;
    y::Get(file, n, "distance_from", &source);
    r.Check(source == "skin" || source == "window" || source == "skin_within_window", d,
            "distance_from must be 'window', 'skin' or 'skin_within_window'");
    f->distance_from = source == "skin"     ? DistanceSource::kSkin
                       : source == "window" ? DistanceSource::kWindow
                                            : DistanceSource::kSkinWithinWindow;
  }
  y::Get(file, n, "skin_fraction", &f->skin_fraction, 1e-3, 2.0);
  y::Get(file, n, "window_fraction_min", &f->window_fraction_min, 1e-3, 2.0);
  y::Get(file, n, "window_fraction_max", &f->window_fraction_max, 1e-3, 2.0);
  r.Check(f->window_fraction_min <= f->window_fraction_max,
          n["window_fraction_max"].IsDefined() ? n["window_fraction_max"] : n,
          "face window fractions need window_fraction_min <= window_fraction_max");
  y::Get(file, n, "off_axis_correction", &f->off_axis_correction);
  y::Get(file, n, "max_distance_m", &f->max_distance_m, 1e-3, 1000.0);
  y::Get(file, n, "width_m", &f->width_m, 1e-3, 10.0);
  y::Get(file, n, "window_fraction", &f->window_fraction, 1e-3, 2.0);
  y::Get(file, n, "max_faces", &f->max_faces, 1, 1000);
  ReadStrength(r, n["strength"], &f->strength);
  if (const YAML::Node c = n["candidate"]; c.IsDefined()) ReadCandidate(r, c, &f->candidate);
  if (const YAML::Node t = n["template"]; t.IsDefined()) ReadRatioTemplate(r, t, &f->ratio_template);
}

void ReadTracking(const Reader& r, const YAML::Node& n, TrackingConfig* t) {
  const std::string& file = r.file;
  y::CheckKeys(
      file, n, "tracking",
      {"enabled", "tick_s", "gate_deg", "max_distance_ratio", "max_missed_ticks", "miss_decay", "strength_alpha",
       "measurement_noise_deg", "acceleration_noise_deg_s2", "coast_velocity_decay", "smooth_direction", "max_tracks"});
  y::Get(file, n, "enabled", &t->enabled);
  y::Get(file, n, "tick_s", &t->tick_s, 1e-4, 10.0);
  y::Get(file, n, "gate_deg", &t->gate_deg, 1e-3, 180.0);
  y::Get(file, n, "max_distance_ratio", &t->max_distance_ratio, 1.0, 100.0);
  y::Get(file, n, "max_missed_ticks", &t->max_missed_ticks, 0, 1000);
  y::Get(file, n, "miss_decay", &t->miss_decay, 0.0, 1.0);
  y::Get(file, n, "strength_alpha", &t->strength_alpha, 1e-3, 1.0);
  y::Get(file, n, "measurement_noise_deg", &t->measurement_noise_deg, 1e-4, 90.0);
  y::Get(file, n, "acceleration_noise_deg_s2", &t->acceleration_noise_deg_s2, 1e-4, 1e6);
  y::Get(file, n, "coast_velocity_decay", &t->coast_velocity_decay, 0.0, 1.0);
  y::Get(file, n, "smooth_direction", &t->smooth_direction);
  y::Get(file, n, "max_tracks", &t->max_tracks, 1, 256);
}

void ReadToy(const Reader& r, const YAML::Node& n, ToyConfig* toy) {
  const std::string& file = r.file;
  y::CheckKeys(file, n, "toy",
               {"ball_diameter_m", "min_roundness", "max_area_ratio", "touch_tolerance", "min_area_px", "strength"});
  auto& t = *toy;
  y::Get(file, n, "ball_diameter_m", &t.ball_diameter_m, 1e-3, 10.0);
  y::Get(file, n, "min_roundness", &t.min_roundness, 0.0, 1.0);
  y::Get(file, n, "max_area_ratio", &t.max_area_ratio, 1.0, 1000.0);
  y::Get(file, n, "touch_tolerance", &t.touch_tolerance, 0.0, 0.999);
  y::Get(file, n, "min_area_px", &t.min_area_px, 0, kMaxPx);
  ReadStrength(r, n["strength"], &t.strength);
}

void ReadTux(const Reader& r, const YAML::Node& n, TuxConfig* tux) {
  const std::string& file = r.file;
  y::CheckKeys(file, n, "tux",
               {"height_m", "min_black_area_px", "min_white_fraction", "max_white_fraction", "max_white_offset",
                "yellow_margin", "min_yellow_area_px", "min_yellow_fraction", "min_belly_inside", "min_belly_height",
                "min_belly_width", "min_belly_fill", "min_distance_m", "strength", "max_tilt_deg", "round_axis_ratio"});
  auto& t = *tux;
  y::Get(file, n, "height_m", &t.height_m, 1e-3, 10.0);
  y::Get(file, n, "min_black_area_px", &t.min_black_area_px, 0, kMaxPx);
  y::Get(file, n, "min_white_fraction", &t.min_white_fraction, 0.0, 1000.0);
  y::Get(file, n, "max_white_fraction", &t.max_white_fraction, 0.0, 1000.0);
  r.Check(t.max_white_fraction >= t.min_white_fraction, n, "white fractions: min > max");
  y::Get(file, n, "max_white_offset", &t.max_white_offset, 0.0, 1000.0);
  y::Get(file, n, "yellow_margin", &t.yellow_margin, 0.0, 1000.0);
  y::Get(file, n, "min_yellow_area_px", &t.min_yellow_area_px, 0, kMaxPx);
  y::Get(file, n, "min_yellow_fraction", &t.min_yellow_fraction, 0.0, 1.0);
  y::Get(file, n, "min_belly_inside", &t.min_belly_inside, 0.0, 1.0);
  y::Get(file, n, "min_belly_height", &t.min_belly_height, 0.0, 1.0);
  y::Get(file, n, "min_belly_width", &t.min_belly_width, 0.0, 1.0);
  y::Get(file, n, "min_belly_fill", &t.min_belly_fill, 0.0, 1.0);
  y::Get(file, n, "min_distance_m", &t.min_distance_m, 0.0, 100.0);
  y::Get(file, n, "max_tilt_deg", &t.max_tilt_deg, 0.0, 90.0);
  y::Get(file, n, "round_axis_ratio", &t.round_axis_ratio, 1.0, 100.0);
  ReadStrength(r, n["strength"], &t.strength);
}

void ReadSound(const Reader& r, const YAML::Node& n, SoundConfig* sound) {
  const std::string& file = r.file;
  y::CheckKeys(file, n, "sound",
               {"left_mic_m", "right_mic_m", "min_distance_m", "head_shadow", "full_scale", "min_strength"});
  auto& s = *sound;
  y::Get(file, n, "left_mic_m", &s.mics.left_m, -10.0, 10.0);
  y::Get(file, n, "right_mic_m", &s.mics.right_m, -10.0, 10.0);
  r.Check(s.mics.left_m[1] > s.mics.right_m[1], n, "the left mic must be at larger y than the right");
  y::Get(file, n, "min_distance_m", &s.min_distance_m, 1e-3, 100.0);
  y::Get(file, n, "head_shadow", &s.head_shadow, 0.0, 1.0);
  y::Get(file, n, "full_scale", &s.full_scale, 1e-9, 1e9);
  y::Get(file, n, "min_strength", &s.min_strength, 0.0, 1.0);
}

void Parse(const Reader& r, const YAML::Node& root, PerceptionConfig* c) {
  const std::string& file = r.file;
  y::CheckKeys(file, root, "the perception config",
               {"camera", "color_classes", "segmentation", "face", "toy", "tux", "sound", "fusion", "tracking"});
  if (const YAML::Node n = root["camera"]; n.IsDefined()) {
    y::CheckKeys(file, n, "camera", {"width_px", "height_px", "fovy_deg"});
    y::Get(file, n, "width_px", &c->camera.width_px, 1, 16384);
    y::Get(file, n, "height_px", &c->camera.height_px, 1, 16384);
    y::Get(file, n, "fovy_deg", &c->camera.fovy_deg, 1.0, 179.0);
  }
  if (root["color_classes"].IsDefined()) ReadColorClasses(r, root["color_classes"], c);
  if (const YAML::Node n = root["segmentation"]; n.IsDefined()) {
    y::CheckKeys(file, n, "segmentation", {"min_area_px", "connectivity", "max_regions"});
    y::Get(file, n, "min_area_px", &c->segmentation.min_area_px, 1, kMaxPx);
    y::Get(file, n, "connectivity", &c->segmentation.connectivity, 4, 8);
    r.Check(c->segmentation.connectivity == 4 || c->segmentation.connectivity == 8, n["connectivity"],
            "connectivity must be 4 or 8");
    y::Get(file, n, "max_regions", &c->segmentation.max_regions, 1, 1 << 20);
  }
  if (root["face"].IsDefined()) ReadFace(r, root["face"], &c->face);
  if (const YAML::Node n = root["toy"]; n.IsDefined()) ReadToy(r, n, &c->toy);
  if (const YAML::Node n = root["tux"]; n.IsDefined()) ReadTux(r, n, &c->tux);
  if (const YAML::Node n = root["sound"]; n.IsDefined()) ReadSound(r, n, &c->sound);
  if (const YAML::Node n = root["fusion"]; n.IsDefined()) {
    y::CheckKeys(file, n, "fusion", {"max_angle_deg"});
    y::Get(file, n, "max_angle_deg", &c->fusion.max_angle_deg, 1e-3, 180.0);
  }
  if (const YAML::Node n = root["tracking"]; n.IsDefined()) ReadTracking(r, n, &c->tracking);
}

}  // namespace

PerceptionConfig ParsePerceptionConfig(const std::string& yaml_text, const std::string& file) {
  PerceptionConfig c = DefaultPerceptionConfig();
  Parse(Reader{file}, y::LoadText(yaml_text, file), &c);
  ValidatePerceptionConfig(c, file);
  return c;
}

PerceptionConfig LoadPerceptionConfig(const std::string& path) {
  return ParsePerceptionConfig(y::ReadTextFile(path), path);
}

PerceptionConfig ForCameraImages(PerceptionConfig config) {
  config.face.detector = config.face.camera_detector;
  return config;
}

void ValidatePerceptionConfig(const PerceptionConfig& c, const std::string& file) {
  auto check = [&](bool ok, const std::string& what) {
    if (!ok) throw InputError(file, 0, what);
  };
  for (const char* name : {"skin", "toy_a", "toy_b", "tux_black", "tux_white", "tux_yellow"}) {
    check(c.ClassId(name) != 0, std::string("colour class '") + name + "' is required");
  }
  check(c.camera.width_px > 0 && c.camera.height_px > 0, "camera size must be > 0");
  check(c.camera.fovy_deg > 1 && c.camera.fovy_deg < 179, "fovy_deg must be in (1, 179)");
  check(c.segmentation.connectivity == 4 || c.segmentation.connectivity == 8, "connectivity must be 4 or 8");
  for (const auto& r : c.face.ratio_template.relations) {
    check(TemplateRegionId(r.bright) >= 0 && TemplateRegionId(r.dark) >= 0,
          "unknown template region in relation " + r.bright + " > " + r.dark);
    check(r.group >= 1 && r.group <= 4, "relation group must be 1..4");
  }
  double total = 0;
  for (const auto& r : c.face.ratio_template.relations) {
    total += c.face.ratio_template.group_weights[std::clamp(r.group, 1, 4) - 1];
  }
  check(c.face.ratio_template.relations.empty() || total > 0, "template weights sum to 0");
  check(c.face.ratio_template.ratio_threshold >= 1.0, "ratio_threshold must be >= 1");
  check(c.face.ratio_template.scale_step > 1.0, "scale_step must be > 1");
}

}  // namespace mexi
