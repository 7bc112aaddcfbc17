#include "perception/perception_config.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <numbers>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common/input_error.h"
#include "common/yaml_keys.h"
#include "perception/faces/face_finder_registry.h"
#include "perception/faces/ratio_template.h"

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

template <typename T>
using Check = std::function<void(const y::Slot&, const T&)>;

// the key, then a check against the keys before it, made whether the key is given or not
template <typename T>
y::Key<T> ThenCheck(y::Key<T> key, Check<T> check) {
  return y::Always<T>(
      key.name,
      [read = std::move(key.read), check = std::move(check)](const y::Slot& s, T* out) {
        if (s.value.IsDefined()) read(s, out);
        check(s, *out);
      },
      key.what);
}

// a mapping of `s`'s value read through `keys`, named as the key
template <typename T>
void ReadMap(const y::Slot& s, std::span<const y::Key<T>> keys, T* out) {
  y::Read({s.file, s.value, s.key}, keys, out);
}

void ReadStrength(const y::Slot& s, StrengthMapping* m) {
  const y::Key<StrengthMapping> keys[] = {y::Optional("near_m", &StrengthMapping::near_m, 0.0, 1000.0),
                                          y::Optional("far_m", &StrengthMapping::far_m, 0.0, 1000.0)};
  ReadMap<StrengthMapping>(s, keys, m);
  if (!(m->far_m > m->near_m)) y::Fail(s.file, s.value, "strength needs 0 <= near_m < far_m");
}

template <typename T>
y::Key<T> StrengthKey(StrengthMapping T::*member) {
  return y::Optional<T>("strength", [member](const y::Slot& s, T* out) { ReadStrength(s, &(out->*member)); });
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
void ReadColorSpace(const y::Slot& s, ColorRule* rule) {
  std::string name(Name(ColorRule{}.space));  // the default
  if (s.value.IsDefined()) name = y::String(s.file, s.value, s.what);
  const std::optional<ColorSpace> space = ColorSpaceNamed(name);
  if (!space) {
    std::vector<std::string_view> names;
    for (const ColorSpace c : kColorSpaces) names.push_back(Name(c));
    y::Fail(s.file, s.value.IsDefined() ? s.value : s.map,
            "unknown colour space '" + name + "' (" + ListOf(names) + ")");
  }
  rule->space = *space;
}

void ReadRuleMin(const y::Slot& s, ColorRule* rule) {
  if (!s.value.IsDefined() || !y::Field(s.map, "max").IsDefined())
    y::Fail(s.file, s.map, "a colour rule needs min and max");
  rule->min = y::Value<std::array<double, 3>>(s.file, s.value, s.what, -1000.0, 1000.0);
}

void ReadRuleMax(const y::Slot& s, ColorRule* rule) {
  rule->max = y::Value<std::array<double, 3>>(s.file, s.value, s.what, -1000.0, 1000.0);
  for (int i = 0; i < 3; ++i) {
    const bool hue_wraps = rule->space == ColorSpace::kHsv && i == 0;
    if (!(hue_wraps || rule->min[i] <= rule->max[i])) {
      y::Fail(s.file, y::Field(s.map, "min"),
              "colour rule min must not exceed max (channel " + std::to_string(i) + ")");
    }
  }
}

// space, min and max: a rule of a `rules` list, or a one-rule class itself
const std::array<y::Key<ColorRule>, 3>& RuleKeys() {
  static const std::array<y::Key<ColorRule>, 3> keys = {y::Always<ColorRule>("space", ReadColorSpace),
                                                        y::Always<ColorRule>("min", ReadRuleMin),
                                                        y::Always<ColorRule>("max", ReadRuleMax)};
  return keys;
}

// a list of rules, each a mapping of RuleKeys
std::vector<ColorRule> ReadRules(const std::string& file, const YAML::Node& list, std::string_view what) {
  std::vector<ColorRule> rules;
  for (const auto& node : y::List(file, list, what, 1)) {
    y::Read<ColorRule>({file, node, "colour rule"}, RuleKeys(), &rules.emplace_back());
  }
  return rules;
}

void ReadAnyOf(const y::Slot& s, ColorClassConfig* cls) {
  for (const auto& alternative : y::List(s.file, s.value, s.what, 1)) {
    cls->any_of.push_back(ReadRules(s.file, alternative, "any_of alternative"));
  }
}

// a rule key of the class itself: read only when it has neither `rules` nor `any_of` (ignored then)
y::Key<ColorClassConfig> OwnRuleKey(const y::Key<ColorRule>& key) {
  return y::Always<ColorClassConfig>(key.name, [read = key.read](const y::Slot& s, ColorClassConfig* cls) {
    if (y::Field(s.map, "rules").IsDefined() || y::Field(s.map, "any_of").IsDefined()) return;
    if (cls->rules.empty()) {
      const bool given = y::Field(s.map, "space").IsDefined() || y::Field(s.map, "min").IsDefined() ||
                         y::Field(s.map, "max").IsDefined();
      if (!given) y::Fail(s.file, s.map, "colour class '" + cls->name + "' needs rules, any_of or min/max");
      cls->rules.emplace_back();
    }
    read(s, &cls->rules.back());
  });
}

void ReadColorClasses(const y::Slot& s, PerceptionConfig* c) {
  const auto name = [c](const y::Slot& n, ColorClassConfig* cls) {
    cls->name = y::String(n.file, n.value, n.what);
    if (cls->name.empty()) y::Fail(n.file, n.map, "a colour class needs a name");
    if (c->ClassId(cls->name) != 0) y::Fail(n.file, n.map, "colour class '" + cls->name + "' defined twice");
  };
  const auto& rule = RuleKeys();
  const y::Key<ColorClassConfig> keys[] = {
      y::Required<ColorClassConfig>("name", name),
      y::Optional<ColorClassConfig>(
          "rules", [](const y::Slot& r, ColorClassConfig* cls) { cls->rules = ReadRules(r.file, r.value, r.what); }),
      y::Optional<ColorClassConfig>("any_of", ReadAnyOf),
      OwnRuleKey(rule[0]),
      OwnRuleKey(rule[1]),
      OwnRuleKey(rule[2]),
      y::Optional("draw_bgr", &ColorClassConfig::draw_bgr, 0, 255)};
  y::List(s.file, s.value, s.what, 1);
  c->color_classes.clear();
  for (const auto& item : s.value) {
    ColorClassConfig cls;
    y::Read({s.file, item, "colour class"}, keys, &cls);
    c->color_classes.push_back(std::move(cls));
  }
  if (c->color_classes.size() >= 255) y::Fail(s.file, s.value, "at most 254 colour classes");
}

void ReadCandidate(const y::Slot& s, FaceCandidateConfig* candidate) {
  using K = FaceCandidateConfig;
  const y::Key<K> keys[] = {y::Optional("min_area_px", &K::min_area_px, 0, kMaxPx),
                            y::Optional("min_width_px", &K::min_width_px, 0, 1 << 20),
                            y::Optional("max_axis_ratio", &K::max_axis_ratio, 1.0, 1000.0),
                            y::Optional("min_fill", &K::min_fill, 0.0, 1.0),
                            y::Optional("min_aspect", &K::min_aspect, 1e-3, 1000.0),
                            ThenCheck<K>(y::Optional("max_aspect", &K::max_aspect, 1e-3, 1000.0),
                                         [](const y::Slot& a, const K& k) {
                                           if (!(k.max_aspect >= k.min_aspect)) {
                                             y::Fail(a.file, a.map,
                                                     "face candidate aspect needs 0 < min_aspect <= max_aspect");
                                           }
                                         }),
                            y::Optional("slack", &K::slack, 0.0, 2.0),
                            y::Optional("upsample_to_px", &K::upsample_to_px, 0, 512),
                            y::Optional("min_window_inside", &K::min_window_inside, 0.0, 1.0),
                            y::Optional("border_margin_px", &K::border_margin_px, 0, 10000),
                            y::Optional("part_width_ratio", &K::part_width_ratio, 0.0, 100.0),
                            y::Optional("border_exempt_height", &K::border_exempt_height, 0.0, 1.0),
                            y::Optional("close_up_accept_score", &K::close_up_accept_score, 1e-6, 1.0)};
  y::Read({s.file, s.value, "face.candidate"}, keys, candidate);
}

TemplateRelation ReadRelation(const std::string& file, const YAML::Node& item) {
  if (!(item.IsSequence() && item.size() == 3))
    y::Fail(file, item, "a relation is [bright_region, dark_region, group]");
  TemplateRelation tr{y::String(file, item[0], "relation"), y::String(file, item[1], "relation"),
                      static_cast<int>(y::Integer(file, item[2], "relation group", 1, 4))};
  if (TemplateRegionId(tr.bright) < 0) y::Fail(file, item[0], "unknown template region '" + tr.bright + "'");
  if (TemplateRegionId(tr.dark) < 0) y::Fail(file, item[1], "unknown template region '" + tr.dark + "'");
  return tr;
}

void ReadRelations(const y::Slot& s, RatioTemplateConfig* t) {
  t->relations.clear();
  for (const auto& item : y::List(s.file, s.value, s.what, 1)) t->relations.push_back(ReadRelation(s.file, item));
}

void ReadRatioTemplate(const y::Slot& s, RatioTemplateConfig* ratio_template) {
  using K = RatioTemplateConfig;
  const y::Key<K> keys[] = {
      y::Optional("ratio_threshold", &K::ratio_threshold, 1.0, 1000.0),
      y::Optional("accept_score", &K::accept_score, 1e-6, 1.0),
      y::Optional("scale_step", &K::scale_step, 1.01, 2.0),
      y::Optional("min_cell_px", &K::min_cell_px, 0.5, 1000.0),
      y::Optional("min_window_fraction", &K::min_window_fraction, 0.0, 100.0),
      ThenCheck<K>(y::Optional("max_window_fraction", &K::max_window_fraction, 0.0, 100.0),
                   [](const y::Slot& a, const K& k) {
                     if (!(k.max_window_fraction >= k.min_window_fraction)) {
                       y::Fail(a.file, a.map, "window fractions need 0 <= min_window_fraction <= max_window_fraction");
                     }
                   }),
      y::Optional("position_steps", &K::position_steps, 1, 1000),
      y::Optional("refine_top", &K::refine_top, 0, 16),
      y::Optional("black_level_percentile", &K::black_level_percentile, 0.0, 50.0),
      y::Optional("above_fraction", &K::above_fraction, 0.0, 1.0),
      y::Optional("above_accept_score", &K::above_accept_score, 1e-6, 1.0),
      y::Optional("small_black_level_percentile", &K::small_black_level_percentile, 0.0, 50.0),
      y::Optional("small_below_px", &K::small_below_px, 0, 4096),
      y::Optional("small_first_look_score", &K::small_first_look_score, 0.0, 1.0),
      y::Optional("small_accept_score", &K::small_accept_score, 1e-6, 1.0),
      y::Optional("group_weights", &K::group_weights, 0.0, 1000.0),
      y::Optional<K>("relations", ReadRelations)};
  y::Read({s.file, s.value, "face.template"}, keys, ratio_template);
}

// a path in the config, from the config's folder when relative
std::string BesideConfig(const std::string& file, const std::string& path) {
  return (std::filesystem::path(file).parent_path() / path).string();
}

void ReadVerifierModel(const y::Slot& s, FaceVerifierConfig* v) {
  v->model = y::String(s.file, s.value, s.what);
  if (!v->model.empty() && std::filesystem::path(v->model).is_relative()) v->model = BesideConfig(s.file, v->model);
}

void ReadVerifier(const y::Slot& s, FaceVerifierConfig* verifier) {
  using K = FaceVerifierConfig;
  const y::Key<K> keys[] = {y::Optional<K>("model", ReadVerifierModel),
                            y::Optional("min_score", &K::min_score, -100.0, 100.0),
                            y::Optional("min_window_px", &K::min_window_px, 0.0, 1e5),
                            y::Optional("relocate", &K::relocate),
                            y::Optional("relocate_min_score", &K::relocate_min_score, -100.0, 100.0),
                            y::Optional("search_refused_min_px", &K::search_refused_min_px, 0, 1 << 20),
                            y::Optional("search_refused_min_score", &K::search_refused_min_score, -100.0, 100.0)};
  y::Read({s.file, s.value, "face.verifier"}, keys, verifier);
}

// the keys every skin search has, besides its own
const std::array<y::Key<SkinSearchConfig>, 4>& SkinSearchKeys() {
  using K = SkinSearchConfig;
  static const std::array<y::Key<K>, 4> keys = {y::Optional("min_region_px", &K::min_region_px, 1, 1 << 20),
                                                y::Optional("slack", &K::slack, 0.0, 5.0),
                                                y::Optional("min_face_fraction", &K::min_face_fraction, 0.0, 1.0),
                                                y::Optional("min_face_px", &K::min_face_px, 1, 1 << 20)};
  return keys;
}

// a skin search: the shared keys, then its own
template <typename T>
void ReadSkinSearch(const y::Slot& s, std::string_view where, std::span<const y::Key<T>> own, T* search) {
  y::CheckKeys(s.file, s.value, where, y::Names(SkinSearchKeys()), y::Names(own));
  const y::Map map{s.file, s.value, where};
  y::ReadKeys<SkinSearchConfig>(map, SkinSearchKeys(), search);
  y::ReadKeys(map, own, search);
}

void ReadCascade(const y::Slot& s, SkinHaarConfig* h) {
  h->cascade = y::String(s.file, s.value, s.what);
  if (std::filesystem::path(h->cascade).is_relative()) h->cascade = BesideConfig(s.file, h->cascade);
}

void ReadSkinHaar(const y::Slot& s, SkinHaarConfig* h) {
  const y::Key<SkinHaarConfig> own[] = {y::Optional<SkinHaarConfig>("cascade", ReadCascade),
                                        y::Optional("min_neighbours", &SkinHaarConfig::min_neighbours, 0, 1000)};
  ReadSkinSearch<SkinHaarConfig>(s, "face.skin_haar", own, h);
}

void ReadSkinHog(const y::Slot& s, SkinHogConfig* h) {
  const y::Key<SkinHogConfig> own[] = {y::Optional("min_score", &SkinHogConfig::min_score, -10.0, 10.0),
                                       y::Optional("max_search_px", &SkinHogConfig::max_search_px, 0.0, 1e9)};
  ReadSkinSearch<SkinHogConfig>(s, "face.skin_hog", own, h);
}

// face.detector and face.camera_detector
y::Key<FaceConfig> DetectorKind(std::string_view key, FaceDetectorKind FaceConfig::*member) {
  return y::Optional<FaceConfig>(key, [member](const y::Slot& s, FaceConfig* f) {
    const std::optional<FaceDetectorKind> named = FaceDetectorKindNamed(y::String(s.file, s.value, s.what));
    if (!named) {
      std::vector<std::string_view> names;
      for (const FaceFinderRegistration& r : FaceFinderRegistry()) names.push_back(r.name);
      y::Fail(s.file, s.value, std::string(s.key) + " must be " + OneOf(names));
    }
    f->*member = *named;
  });
}

void ReadDistanceFrom(const y::Slot& s, FaceConfig* f) {
  const std::string source = y::String(s.file, s.value, s.what);
  if (source != "skin" && source != "window" && source != "skin_within_window") {
    y::Fail(s.file, s.value, "distance_from must be 'window', 'skin' or 'skin_within_window'");
  }
  f->distance_from = source == "skin"     ? DistanceSource::kSkin
                     : source == "window" ? DistanceSource::kWindow
                                          : DistanceSource::kSkinWithinWindow;
}

// the given member read by `read` (a nested mapping of the face)
template <typename M>
y::Key<FaceConfig> Nested(std::string_view key, M FaceConfig::*member, void (*read)(const y::Slot&, M*)) {
  return y::Optional<FaceConfig>(key, [member, read](const y::Slot& s, FaceConfig* f) { read(s, &(f->*member)); });
}

void ReadFace(const y::Slot& s, FaceConfig* face) {
  using K = FaceConfig;
  const y::Key<K> keys[] = {
      Nested("candidate", &K::candidate, ReadCandidate),
      Nested("template", &K::ratio_template, ReadRatioTemplate),
      y::Optional("width_m", &K::width_m, 1e-3, 10.0),
      y::Optional("window_fraction", &K::window_fraction, 1e-3, 2.0),
      StrengthKey(&K::strength),
      y::Optional("max_faces", &K::max_faces, 1, 1000),
      y::Optional("max_distance_m", &K::max_distance_m, 1e-3, 1000.0),
      y::Optional<K>("distance_from", ReadDistanceFrom),
      y::Optional("skin_fraction", &K::skin_fraction, 1e-3, 2.0),
      y::Optional("window_fraction_min", &K::window_fraction_min, 1e-3, 2.0),
      ThenCheck<K>(y::Optional("window_fraction_max", &K::window_fraction_max, 1e-3, 2.0),
                   [](const y::Slot& w, const K& f) {
                     if (!(f.window_fraction_min <= f.window_fraction_max)) {
                       y::Fail(w.file, w.value.IsDefined() ? w.value : w.map,
                               "face window fractions need window_fraction_min <= window_fraction_max");
                     }
                   }),
      y::Optional("off_axis_correction", &K::off_axis_correction),
      Nested("verifier", &K::verifier, ReadVerifier)};
  // which detector finds faces, and the settings of those that are no ratio template
  const y::Key<K> detector_keys[] = {DetectorKind("detector", &K::detector),
                                     DetectorKind("camera_detector", &K::camera_detector),
                                     Nested("skin_haar", &K::skin_haar, ReadSkinHaar),
                                     Nested("skin_hog", &K::skin_hog, ReadSkinHog),
                                     y::Optional("blazeface_model", &K::blazeface_model),
                                     y::Optional("blazeface_min_score", &K::blazeface_min_score, 0.01, 0.99),
                                     y::Optional("blazeface_box_fraction", &K::blazeface_box_fraction, 0.1, 5.0)};
  y::CheckKeys(s.file, s.value, "face", y::Names(keys), y::Names(detector_keys));
  const y::Map map{s.file, s.value, "face"};
  y::ReadKeys(map, detector_keys, face);
  y::ReadKeys(map, keys, face);
}

void ReadTracking(const y::Slot& s, TrackingConfig* tracking) {
  using K = TrackingConfig;
  const y::Key<K> keys[] = {y::Optional("enabled", &K::enabled),
                            y::Optional("tick_s", &K::tick_s, 1e-4, 10.0),
                            y::Optional("gate_deg", &K::gate_deg, 1e-3, 180.0),
                            y::Optional("max_distance_ratio", &K::max_distance_ratio, 1.0, 100.0),
                            y::Optional("max_missed_ticks", &K::max_missed_ticks, 0, 1000),
                            y::Optional("miss_decay", &K::miss_decay, 0.0, 1.0),
                            y::Optional("strength_alpha", &K::strength_alpha, 1e-3, 1.0),
                            y::Optional("measurement_noise_deg", &K::measurement_noise_deg, 1e-4, 90.0),
                            y::Optional("acceleration_noise_deg_s2", &K::acceleration_noise_deg_s2, 1e-4, 1e6),
                            y::Optional("coast_velocity_decay", &K::coast_velocity_decay, 0.0, 1.0),
                            y::Optional("smooth_direction", &K::smooth_direction),
                            y::Optional("max_tracks", &K::max_tracks, 1, 256)};
  ReadMap<K>(s, keys, tracking);
}

void ReadToy(const y::Slot& s, ToyConfig* toy) {
  using K = ToyConfig;
  const y::Key<K> keys[] = {y::Optional("ball_diameter_m", &K::ball_diameter_m, 1e-3, 10.0),
                            y::Optional("min_roundness", &K::min_roundness, 0.0, 1.0),
                            y::Optional("max_area_ratio", &K::max_area_ratio, 1.0, 1000.0),
                            y::Optional("touch_tolerance", &K::touch_tolerance, 0.0, 0.999),
                            y::Optional("min_area_px", &K::min_area_px, 0, kMaxPx),
                            StrengthKey(&K::strength)};
  ReadMap<K>(s, keys, toy);
}

void ReadTux(const y::Slot& s, TuxConfig* tux) {
  using K = TuxConfig;
  const y::Key<K> keys[] = {y::Optional("height_m", &K::height_m, 1e-3, 10.0),
                            y::Optional("min_black_area_px", &K::min_black_area_px, 0, kMaxPx),
                            y::Optional("min_white_fraction", &K::min_white_fraction, 0.0, 1000.0),
                            ThenCheck<K>(y::Optional("max_white_fraction", &K::max_white_fraction, 0.0, 1000.0),
                                         [](const y::Slot& w, const K& t) {
                                           if (!(t.max_white_fraction >= t.min_white_fraction)) {
                                             y::Fail(w.file, w.map, "white fractions: min > max");
                                           }
                                         }),
                            y::Optional("max_white_offset", &K::max_white_offset, 0.0, 1000.0),
                            y::Optional("yellow_margin", &K::yellow_margin, 0.0, 1000.0),
                            y::Optional("min_yellow_area_px", &K::min_yellow_area_px, 0, kMaxPx),
                            y::Optional("min_yellow_fraction", &K::min_yellow_fraction, 0.0, 1.0),
                            y::Optional("min_belly_inside", &K::min_belly_inside, 0.0, 1.0),
                            y::Optional("min_belly_height", &K::min_belly_height, 0.0, 1.0),
                            y::Optional("min_belly_width", &K::min_belly_width, 0.0, 1.0),
                            y::Optional("min_belly_fill", &K::min_belly_fill, 0.0, 1.0),
                            y::Optional("min_distance_m", &K::min_distance_m, 0.0, 100.0),
                            // its faults after those of its siblings, as before
                            y::Last(StrengthKey(&K::strength)),
                            y::Optional("max_tilt_deg", &K::max_tilt_deg, 0.0, 90.0),
                            y::Optional("round_axis_ratio", &K::round_axis_ratio, 1.0, 100.0)};
  ReadMap<K>(s, keys, tux);
}

void ReadSound(const y::Slot& s, SoundConfig* sound) {
  const y::Key<MicPositions> mics[] = {
      y::Optional("left_mic_m", &MicPositions::left_m, -10.0, 10.0),
      ThenCheck<MicPositions>(y::Optional("right_mic_m", &MicPositions::right_m, -10.0, 10.0),
                              [](const y::Slot& r, const MicPositions& m) {
                                if (!(m.left_m[1] > m.right_m[1])) {
                                  y::Fail(r.file, r.map, "the left mic must be at larger y than the right");
                                }
                              })};
  using K = SoundConfig;
  const y::Key<K> keys[] = {y::Optional("min_distance_m", &K::min_distance_m, 1e-3, 100.0),
                            y::Optional("head_shadow", &K::head_shadow, 0.0, 1.0),
                            y::Optional("full_scale", &K::full_scale, 1e-9, 1e9),
                            y::Optional("min_strength", &K::min_strength, 0.0, 1.0)};
  y::CheckKeys(s.file, s.value, "sound", y::Names(mics), y::Names(keys));
  const y::Map map{s.file, s.value, "sound"};
  y::ReadKeys(map, mics, &sound->mics);
  y::ReadKeys(map, keys, sound);
}

void ReadCamera(const y::Slot& s, CameraIntrinsics* camera) {
  using K = CameraIntrinsics;
  const y::Key<K> keys[] = {y::Optional("width_px", &K::width_px, 1, 16384),
                            y::Optional("height_px", &K::height_px, 1, 16384),
                            y::Optional("fovy_deg", &K::fovy_deg, 1.0, 179.0)};
  ReadMap<K>(s, keys, camera);
}

void ReadConnectivity(const y::Slot& s, SegmentationConfig* g) {
  g->connectivity = static_cast<int>(y::Integer(s.file, s.value, s.what, 4, 8));
  if (g->connectivity != 4 && g->connectivity != 8) y::Fail(s.file, s.value, "connectivity must be 4 or 8");
}

void ReadSegmentation(const y::Slot& s, SegmentationConfig* segmentation) {
  using K = SegmentationConfig;
  const y::Key<K> keys[] = {y::Optional("min_area_px", &K::min_area_px, 1, kMaxPx),
                            y::Optional<K>("connectivity", ReadConnectivity),
                            y::Optional("max_regions", &K::max_regions, 1, 1 << 20)};
  ReadMap<K>(s, keys, segmentation);
}

void ReadFusion(const y::Slot& s, FusionConfig* fusion) {
  const y::Key<FusionConfig> keys[] = {y::Optional("max_angle_deg", &FusionConfig::max_angle_deg, 1e-3, 180.0)};
  ReadMap<FusionConfig>(s, keys, fusion);
}

// a part of the config read by `read`
template <typename M>
y::Key<PerceptionConfig> Part(std::string_view key, M PerceptionConfig::*member, void (*read)(const y::Slot&, M*)) {
  return y::Optional<PerceptionConfig>(
      key, [member, read](const y::Slot& s, PerceptionConfig* c) { read(s, &(c->*member)); });
}

void Parse(const std::string& file, const YAML::Node& root, PerceptionConfig* c) {
  using K = PerceptionConfig;
  const y::Key<K> keys[] = {Part("camera", &K::camera, ReadCamera),
                            y::Optional<K>("color_classes", ReadColorClasses),
                            Part("segmentation", &K::segmentation, ReadSegmentation),
                            Part("face", &K::face, ReadFace),
                            Part("toy", &K::toy, ReadToy),
                            Part("tux", &K::tux, ReadTux),
                            Part("sound", &K::sound, ReadSound),
                            Part("fusion", &K::fusion, ReadFusion),
                            Part("tracking", &K::tracking, ReadTracking)};
  y::Read({file, root, "the perception config"}, keys, c);
}

}  // namespace

PerceptionConfig ParsePerceptionConfig(const std::string& yaml_text, const std::string& file) {
  PerceptionConfig c = DefaultPerceptionConfig();
  Parse(file, y::LoadText(yaml_text, file), &c);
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
