#include "perception/perception_config.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <numbers>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "common/input_error.h"
#include "perception/ratio_template.h"

namespace mexi {

double CameraIntrinsics::FocalPx() const { return FocalPxForHeight(height_px); }

double CameraIntrinsics::FocalPxForHeight(int rows) const {
  const double half_fovy = 0.5 * fovy_deg * std::numbers::pi / 180.0;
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
      {"L_forehead", "L_eye", 4},    {"R_forehead", "R_eye", 4},
      {"L_temple", "L_eye", 1},      {"R_temple", "R_eye", 1},
      {"nose_bridge", "L_eye", 3},   {"nose_bridge", "R_eye", 3},
      {"L_cheek", "L_eye", 2},       {"R_cheek", "R_eye", 2},
      {"nose_tip", "mouth", 3},      {"L_cheek", "mouth", 2},
      {"R_cheek", "mouth", 2},       {"M_forehead", "L_eye", 4},
      {"M_forehead", "R_eye", 4},    {"nose_tip", "L_eye", 2},
      {"nose_tip", "R_eye", 2},      {"chin", "mouth", 1},
      {"L_jaw", "mouth", 1},         {"R_jaw", "mouth", 1},
      {"upper_lip", "mouth", 3},     {"M_forehead", "mouth", 3},
      {"nose_bridge", "mouth", 3},   {"L_forehead", "mouth", 3},
      {"R_forehead", "mouth", 3},
  };
}

PerceptionConfig DefaultPerceptionConfig() {
  PerceptionConfig c;
  // order = priority: toy and tux colours first, so yellow/orange never becomes skin
  c.color_classes = {
      {"tux_yellow", {{"hsv", {40, 0.55, 0.45}, {70, 1.0, 1.0}}}, {0, 255, 255}},
      {"toy_a", {{"hsv", {90, 0.45, 0.2}, {150, 1.0, 1.0}}}, {0, 200, 0}},
      {"toy_b", {{"hsv", {270, 0.45, 0.2}, {330, 1.0, 1.0}}}, {255, 0, 255}},
      {"skin",
       {{"ycrcb", {50, 133, 77}, {240, 173, 127}}, {"rg", {0.36, 0.28, 90}, {0.465, 0.363, 765}}},
       {180, 105, 255}},
      {"tux_black", {{"hsv", {0, 0, 0}, {360, 1.0, 0.18}}}, {90, 90, 90}},
      {"tux_white", {{"hsv", {0, 0, 0.64}, {360, 0.15, 1.0}}}, {255, 255, 255}},
  };
  c.face.ratio_template.relations = DefaultTemplateRelations();
  return c;
}

namespace {

// reads YAML with the file and line of every problem
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void Fail(const YAML::Node& node, const std::string& what) const {
    const int line = node.IsDefined() && node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
    throw InputError(file_, line, what);
  }

  void RequireMap(const YAML::Node& node, const std::string& what) const {
    if (!node.IsMap()) Fail(node, what + " must be a mapping");
  }

  // unknown keys are typos: refuse them
  void CheckKeys(const YAML::Node& map, const std::string& where,
                 std::initializer_list<const char*> keys) const {
    for (const auto& kv : map) {
      const std::string key = kv.first.as<std::string>();
      const bool known = std::any_of(keys.begin(), keys.end(),
                                     [&](const char* k) { return key == k; });
      if (!known) Fail(kv.first, "unknown key '" + key + "' in " + where);
    }
  }

  template <typename T>
  void Get(const YAML::Node& map, const char* key, T* value) const {
    const YAML::Node n = map[key];
    if (!n.IsDefined()) return;
    try {
      *value = n.as<T>();
    } catch (const YAML::Exception&) {
      Fail(n, std::string("'") + key + "' has the wrong type");
    }
  }

  template <typename T, size_t N>
  void GetArray(const YAML::Node& map, const char* key, std::array<T, N>* value) const {
    const YAML::Node n = map[key];
    if (!n.IsDefined()) return;
    if (!n.IsSequence() || n.size() != N) {
      Fail(n, std::string("'") + key + "' must be a list of " + std::to_string(N) + " numbers");
    }
    for (size_t i = 0; i < N; ++i) {
      try {
        (*value)[i] = n[i].as<T>();
      } catch (const YAML::Exception&) {
        Fail(n[i], std::string("'") + key + "' must hold numbers");
      }
    }
  }

  void Check(bool ok, const YAML::Node& node, const std::string& what) const {
    if (!ok) Fail(node, what);
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

void ReadStrength(const Reader& r, const YAML::Node& n, StrengthMapping* s) {
  if (!n.IsDefined()) return;
  r.RequireMap(n, "strength");
  r.CheckKeys(n, "strength", {"near_m", "far_m"});
  r.Get(n, "near_m", &s->near_m);
  r.Get(n, "far_m", &s->far_m);
  r.Check(s->near_m >= 0 && s->far_m > s->near_m, n, "strength needs 0 <= near_m < far_m");
}

ColorRule ReadRule(const Reader& r, const YAML::Node& n) {
  r.RequireMap(n, "a colour rule");
  r.CheckKeys(n, "colour rule", {"space", "min", "max"});
  ColorRule rule;
  r.Get(n, "space", &rule.space);
  if (rule.space != "ycrcb" && rule.space != "hsv" && rule.space != "rg" && rule.space != "rgb") {
    r.Fail(n["space"].IsDefined() ? n["space"] : n,
           "unknown colour space '" + rule.space + "' (ycrcb, hsv, rg, rgb)");
  }
  r.Check(n["min"].IsDefined() && n["max"].IsDefined(), n, "a colour rule needs min and max");
  r.GetArray(n, "min", &rule.min);
  r.GetArray(n, "max", &rule.max);
  for (int i = 0; i < 3; ++i) {
    const bool hue_wraps = rule.space == "hsv" && i == 0;
    r.Check(hue_wraps || rule.min[i] <= rule.max[i], n["min"],
            "colour rule min must not exceed max (channel " + std::to_string(i) + ")");
  }
  return rule;
}

void ReadColorClasses(const Reader& r, const YAML::Node& n, PerceptionConfig* c) {
  r.Check(n.IsSequence() && n.size() > 0, n, "color_classes must be a non-empty list");
  c->color_classes.clear();
  for (const auto& item : n) {
    r.RequireMap(item, "a colour class");
    r.CheckKeys(item, "colour class", {"name", "rules", "space", "min", "max", "draw_bgr"});
    ColorClassConfig cls;
    r.Get(item, "name", &cls.name);
    r.Check(!cls.name.empty(), item, "a colour class needs a name");
    r.Check(c->ClassId(cls.name) == 0, item, "colour class '" + cls.name + "' defined twice");
    if (item["rules"].IsDefined()) {
      r.Check(item["rules"].IsSequence() && item["rules"].size() > 0, item["rules"],
              "rules must be a non-empty list");
      for (const auto& rule : item["rules"]) cls.rules.push_back(ReadRule(r, rule));
    } else {
      YAML::Node single(YAML::NodeType::Map);
      for (const char* k : {"space", "min", "max"}) {
        if (item[k].IsDefined()) single[k] = item[k];
      }
      r.Check(single.size() > 0, item, "colour class '" + cls.name + "' needs rules or min/max");
      // errors in a one-rule class point at the class
      try {
        cls.rules.push_back(ReadRule(r, single));
      } catch (const InputError& e) {
        r.Fail(item, e.message());
      }
    }
    r.GetArray(item, "draw_bgr", &cls.draw_bgr);
    c->color_classes.push_back(std::move(cls));
  }
  r.Check(c->color_classes.size() < 255, n, "at most 254 colour classes");
}

void ReadFace(const Reader& r, const YAML::Node& n, FaceConfig* f) {
  r.RequireMap(n, "face");
  r.CheckKeys(n, "face", {"candidate", "template", "width_m", "window_fraction", "strength",
                          "max_faces", "max_distance_m", "distance_from", "skin_fraction",
                          "off_axis_correction"});
  r.Get(n, "distance_from", &f->distance_from);
  r.Check(f->distance_from == "skin" || f->distance_from == "window", n["distance_from"],
          "distance_from must be 'skin' or 'window'");
  r.Get(n, "skin_fraction", &f->skin_fraction);
  r.Check(f->skin_fraction > 0 && f->skin_fraction <= 2, n["skin_fraction"],
          "skin_fraction must be in (0, 2]");
  r.Get(n, "off_axis_correction", &f->off_axis_correction);
  r.Get(n, "max_distance_m", &f->max_distance_m);
  r.Check(f->max_distance_m > 0, n["max_distance_m"], "max_distance_m must be > 0");
  r.Get(n, "width_m", &f->width_m);
  r.Check(f->width_m > 0, n["width_m"], "face width_m must be > 0");
  r.Get(n, "window_fraction", &f->window_fraction);
  r.Check(f->window_fraction > 0 && f->window_fraction <= 2, n["window_fraction"],
          "window_fraction must be in (0, 2]");
  r.Get(n, "max_faces", &f->max_faces);
  r.Check(f->max_faces >= 1, n["max_faces"], "max_faces must be >= 1");
  ReadStrength(r, n["strength"], &f->strength);
  if (const YAML::Node c = n["candidate"]; c.IsDefined()) {
    r.RequireMap(c, "face.candidate");
    r.CheckKeys(c, "face.candidate",
                {"min_area_px", "min_width_px", "max_axis_ratio", "min_fill", "min_aspect",
                 "max_aspect", "slack",
                 "upsample_to_px", "min_window_inside", "border_margin_px"});
    r.Get(c, "border_margin_px", &f->candidate.border_margin_px);
    r.Check(f->candidate.border_margin_px >= 0, c["border_margin_px"], "border_margin_px must be >= 0");
    auto& k = f->candidate;
    r.Get(c, "min_area_px", &k.min_area_px);
    r.Get(c, "min_width_px", &k.min_width_px);
    r.Get(c, "max_axis_ratio", &k.max_axis_ratio);
    r.Get(c, "min_fill", &k.min_fill);
    r.Get(c, "slack", &k.slack);
    r.Get(c, "min_aspect", &k.min_aspect);
    r.Get(c, "max_aspect", &k.max_aspect);
    r.Check(k.min_aspect > 0 && k.max_aspect >= k.min_aspect, c,
            "face candidate aspect needs 0 < min_aspect <= max_aspect");
    r.Get(c, "upsample_to_px", &k.upsample_to_px);
    r.Get(c, "min_window_inside", &k.min_window_inside);
    r.Check(k.min_window_inside >= 0 && k.min_window_inside <= 1, c["min_window_inside"],
            "min_window_inside must be in [0, 1]");
    r.Check(k.upsample_to_px >= 0 && k.upsample_to_px <= 512, c["upsample_to_px"],
            "upsample_to_px must be in [0, 512]");
    r.Check(k.max_axis_ratio >= 1.0, c, "max_axis_ratio must be >= 1");
    r.Check(k.min_fill >= 0 && k.min_fill <= 1, c, "min_fill must be in [0, 1]");
    r.Check(k.slack >= 0 && k.slack <= 2, c, "slack must be in [0, 2]");
  }
  if (const YAML::Node t = n["template"]; t.IsDefined()) {
    r.RequireMap(t, "face.template");
    r.CheckKeys(t, "face.template",
                {"ratio_threshold", "accept_score", "scale_step", "min_cell_px",
                 "min_window_fraction", "max_window_fraction", "position_steps", "refine_top", "group_weights",
                 "relations"});
    r.Get(t, "refine_top", &f->ratio_template.refine_top);
    r.Check(f->ratio_template.refine_top >= 0 && f->ratio_template.refine_top <= 16, t["refine_top"],
            "refine_top must be in [0, 16]");
    auto& k = f->ratio_template;
    r.Get(t, "ratio_threshold", &k.ratio_threshold);
    r.Check(k.ratio_threshold >= 1.0, t["ratio_threshold"], "ratio_threshold must be >= 1");
    r.Get(t, "accept_score", &k.accept_score);
    r.Check(k.accept_score > 0 && k.accept_score <= 1, t["accept_score"],
            "accept_score must be in (0, 1]");
    r.Get(t, "scale_step", &k.scale_step);
    r.Check(k.scale_step > 1.0 && k.scale_step <= 2.0, t["scale_step"],
            "scale_step must be in (1, 2]");
    r.Get(t, "min_cell_px", &k.min_cell_px);
    r.Check(k.min_cell_px >= 0.5, t["min_cell_px"], "min_cell_px must be >= 0.5");
    r.Get(t, "min_window_fraction", &k.min_window_fraction);
    r.Get(t, "max_window_fraction", &k.max_window_fraction);
    r.Check(k.min_window_fraction >= 0 && k.max_window_fraction >= k.min_window_fraction, t,
            "window fractions need 0 <= min_window_fraction <= max_window_fraction");
    r.Get(t, "position_steps", &k.position_steps);
    r.Check(k.position_steps >= 1, t["position_steps"], "position_steps must be >= 1");
    r.GetArray(t, "group_weights", &k.group_weights);
    for (double w : k.group_weights) r.Check(w >= 0, t["group_weights"], "weights must be >= 0");
    if (const YAML::Node rel = t["relations"]; rel.IsDefined()) {
      r.Check(rel.IsSequence() && rel.size() > 0, rel, "relations must be a non-empty list");
      k.relations.clear();
      for (const auto& item : rel) {
        r.Check(item.IsSequence() && item.size() == 3, item,
                "a relation is [bright_region, dark_region, group]");
        TemplateRelation tr;
        try {
          tr = {item[0].as<std::string>(), item[1].as<std::string>(), item[2].as<int>()};
        } catch (const YAML::Exception&) {
          r.Fail(item, "a relation is [bright_region, dark_region, group]");
        }
        r.Check(TemplateRegionId(tr.bright) >= 0, item[0], "unknown template region '" + tr.bright + "'");
        r.Check(TemplateRegionId(tr.dark) >= 0, item[1], "unknown template region '" + tr.dark + "'");
        r.Check(tr.group >= 1 && tr.group <= 4, item[2], "relation group must be 1..4");
        k.relations.push_back(tr);
      }
    }
  }
}

void Parse(const Reader& r, const YAML::Node& root, PerceptionConfig* c) {
  r.RequireMap(root, "the perception config");
  r.CheckKeys(root, "the perception config",
              {"camera", "color_classes", "segmentation", "face", "toy", "tux", "sound", "fusion"});
  if (const YAML::Node n = root["camera"]; n.IsDefined()) {
    r.RequireMap(n, "camera");
    r.CheckKeys(n, "camera", {"width_px", "height_px", "fovy_deg"});
    r.Get(n, "width_px", &c->camera.width_px);
    r.Get(n, "height_px", &c->camera.height_px);
    r.Get(n, "fovy_deg", &c->camera.fovy_deg);
    r.Check(c->camera.width_px > 0 && c->camera.height_px > 0, n, "camera size must be > 0");
    r.Check(c->camera.fovy_deg > 1 && c->camera.fovy_deg < 179, n["fovy_deg"],
            "fovy_deg must be in (1, 179)");
  }
  if (root["color_classes"].IsDefined()) ReadColorClasses(r, root["color_classes"], c);
  if (const YAML::Node n = root["segmentation"]; n.IsDefined()) {
    r.RequireMap(n, "segmentation");
    r.CheckKeys(n, "segmentation", {"min_area_px", "connectivity", "max_regions"});
    r.Get(n, "min_area_px", &c->segmentation.min_area_px);
    r.Get(n, "connectivity", &c->segmentation.connectivity);
    r.Get(n, "max_regions", &c->segmentation.max_regions);
    r.Check(c->segmentation.connectivity == 4 || c->segmentation.connectivity == 8,
            n["connectivity"], "connectivity must be 4 or 8");
    r.Check(c->segmentation.min_area_px >= 1, n["min_area_px"], "min_area_px must be >= 1");
    r.Check(c->segmentation.max_regions >= 1, n["max_regions"], "max_regions must be >= 1");
  }
  if (root["face"].IsDefined()) ReadFace(r, root["face"], &c->face);
  if (const YAML::Node n = root["toy"]; n.IsDefined()) {
    r.RequireMap(n, "toy");
    r.CheckKeys(n, "toy", {"ball_diameter_m", "min_roundness", "max_area_ratio",
                           "touch_tolerance", "min_area_px", "strength"});
    auto& t = c->toy;
    r.Get(n, "ball_diameter_m", &t.ball_diameter_m);
    r.Check(t.ball_diameter_m > 0, n["ball_diameter_m"], "ball_diameter_m must be > 0");
    r.Get(n, "min_roundness", &t.min_roundness);
    r.Check(t.min_roundness >= 0 && t.min_roundness <= 1, n["min_roundness"],
            "min_roundness must be in [0, 1]");
    r.Get(n, "max_area_ratio", &t.max_area_ratio);
    r.Check(t.max_area_ratio >= 1, n["max_area_ratio"], "max_area_ratio must be >= 1");
    r.Get(n, "touch_tolerance", &t.touch_tolerance);
    r.Check(t.touch_tolerance >= 0 && t.touch_tolerance < 1, n["touch_tolerance"],
            "touch_tolerance must be in [0, 1)");
    r.Get(n, "min_area_px", &t.min_area_px);
    ReadStrength(r, n["strength"], &t.strength);
  }
  if (const YAML::Node n = root["tux"]; n.IsDefined()) {
    r.RequireMap(n, "tux");
    r.CheckKeys(n, "tux", {"height_m", "min_black_area_px", "min_white_fraction",
                           "max_white_fraction", "max_white_offset", "yellow_margin",
                           "min_yellow_area_px", "strength"});
    auto& t = c->tux;
    r.Get(n, "height_m", &t.height_m);
    r.Check(t.height_m > 0, n["height_m"], "height_m must be > 0");
    r.Get(n, "min_black_area_px", &t.min_black_area_px);
    r.Get(n, "min_white_fraction", &t.min_white_fraction);
    r.Get(n, "max_white_fraction", &t.max_white_fraction);
    r.Check(t.max_white_fraction >= t.min_white_fraction, n, "white fractions: min > max");
    r.Get(n, "max_white_offset", &t.max_white_offset);
    r.Get(n, "yellow_margin", &t.yellow_margin);
    r.Get(n, "min_yellow_area_px", &t.min_yellow_area_px);
    ReadStrength(r, n["strength"], &t.strength);
  }
  if (const YAML::Node n = root["sound"]; n.IsDefined()) {
    r.RequireMap(n, "sound");
    r.CheckKeys(n, "sound", {"left_mic_m", "right_mic_m", "min_distance_m", "head_shadow",
                             "full_scale", "min_strength"});
    auto& s = c->sound;
    r.GetArray(n, "left_mic_m", &s.left_mic_m);
    r.GetArray(n, "right_mic_m", &s.right_mic_m);
    r.Check(s.left_mic_m[1] > s.right_mic_m[1], n, "the left mic must be at larger y than the right");
    r.Get(n, "min_distance_m", &s.min_distance_m);
    r.Check(s.min_distance_m > 0, n["min_distance_m"], "min_distance_m must be > 0");
    r.Get(n, "head_shadow", &s.head_shadow);
    r.Check(s.head_shadow >= 0 && s.head_shadow <= 1, n["head_shadow"],
            "head_shadow must be in [0, 1]");
    r.Get(n, "full_scale", &s.full_scale);
    r.Check(s.full_scale > 0, n["full_scale"], "full_scale must be > 0");
    r.Get(n, "min_strength", &s.min_strength);
  }
  if (const YAML::Node n = root["fusion"]; n.IsDefined()) {
    r.RequireMap(n, "fusion");
    r.CheckKeys(n, "fusion", {"max_angle_deg"});
    r.Get(n, "max_angle_deg", &c->fusion.max_angle_deg);
    r.Check(c->fusion.max_angle_deg > 0, n["max_angle_deg"], "max_angle_deg must be > 0");
  }
}

}  // namespace

PerceptionConfig ParsePerceptionConfig(const std::string& yaml_text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw InputError(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, e.msg);
  }
  PerceptionConfig c = DefaultPerceptionConfig();
  try {
    Parse(Reader(file), root, &c);
  } catch (const YAML::Exception& e) {
    // e.g. a key that is not a scalar
    throw InputError(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, e.msg);
  }
  ValidatePerceptionConfig(c, file);
  return c;
}

PerceptionConfig LoadPerceptionConfig(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot read the perception config");
  std::stringstream ss;
  ss << in.rdbuf();
  return ParsePerceptionConfig(ss.str(), path);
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
  check(c.segmentation.connectivity == 4 || c.segmentation.connectivity == 8,
        "connectivity must be 4 or 8");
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
