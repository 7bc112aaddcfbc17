#include "perception/perception_config.h"

#include <string>

#include <gtest/gtest.h>

#include "common/bad_number_cases.h"
#include "common/input_error.h"
#include "perception/perception.h"
#include "perception/test_util.h"

namespace mexi {
namespace {

// the line a bad config is reported at, or -1 when it loads
int ErrorLine(const std::string& yaml, std::string* message = nullptr) {
  try {
    ParsePerceptionConfig(yaml, "test.yaml");
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "test.yaml");
    if (message) *message = e.message();
    return e.line();
  }
  return -1;
}

TEST(PerceptionConfigTest, ShippedFileEqualsTheDefaults) {
  const PerceptionConfig file = LoadPerceptionConfig(test::SourcePath("config/perception.yaml"));
  const PerceptionConfig def = DefaultPerceptionConfig();
  ASSERT_EQ(file.color_classes.size(), def.color_classes.size());
  for (size_t i = 0; i < def.color_classes.size(); ++i) {
    const auto& a = file.color_classes[i];
    const auto& b = def.color_classes[i];
    EXPECT_EQ(a.name, b.name);
    const auto same_rules = [&](const std::vector<ColorRule>& x, const std::vector<ColorRule>& y) {
      ASSERT_EQ(x.size(), y.size()) << a.name;
      for (size_t k = 0; k < x.size(); ++k) {
        EXPECT_EQ(x[k].space, y[k].space) << a.name;
        EXPECT_EQ(x[k].min, y[k].min) << a.name;
        EXPECT_EQ(x[k].max, y[k].max) << a.name;
      }
    };
    same_rules(a.rules, b.rules);
    ASSERT_EQ(a.any_of.size(), b.any_of.size()) << a.name;
    for (size_t k = 0; k < a.any_of.size(); ++k) same_rules(a.any_of[k], b.any_of[k]);
    EXPECT_EQ(a.draw_bgr, b.draw_bgr);
  }
  const auto& ft = file.face.ratio_template;
  const auto& dt = def.face.ratio_template;
  EXPECT_EQ(ft.relations.size(), 23u);
  for (size_t i = 0; i < dt.relations.size(); ++i) {
    EXPECT_EQ(ft.relations[i].bright, dt.relations[i].bright);
    EXPECT_EQ(ft.relations[i].dark, dt.relations[i].dark);
    EXPECT_EQ(ft.relations[i].group, dt.relations[i].group);
  }
  EXPECT_EQ(ft.ratio_threshold, dt.ratio_threshold);
  EXPECT_EQ(ft.accept_score, dt.accept_score);
  EXPECT_EQ(ft.group_weights, dt.group_weights);
  EXPECT_EQ(ft.position_steps, dt.position_steps);
  EXPECT_EQ(file.face.width_m, def.face.width_m);
  EXPECT_EQ(file.face.window_fraction, def.face.window_fraction);
  EXPECT_EQ(file.face.distance_from, def.face.distance_from);
  EXPECT_EQ(file.face.distance_from, DistanceSource::kWindow) << "the paper's: the template's scale";
  EXPECT_EQ(file.face.window_fraction_min, def.face.window_fraction_min);
  EXPECT_EQ(file.face.window_fraction_max, def.face.window_fraction_max);
  EXPECT_EQ(file.face.max_faces, def.face.max_faces);
  EXPECT_EQ(file.face.detector, FaceDetectorKind::kRatioTemplate);
  EXPECT_EQ(file.face.camera_detector, def.face.camera_detector);
  EXPECT_EQ(file.face.camera_detector, FaceDetectorKind::kSkinHog) << "real images: dlib's detector in skin regions";
  EXPECT_EQ(file.face.skin_haar.cascade, def.face.skin_haar.cascade);
  EXPECT_EQ(file.face.skin_haar.min_region_px, def.face.skin_haar.min_region_px);
  EXPECT_EQ(file.face.skin_haar.slack, def.face.skin_haar.slack);
  EXPECT_EQ(file.face.skin_haar.min_face_fraction, def.face.skin_haar.min_face_fraction);
  EXPECT_EQ(file.face.skin_haar.min_face_px, def.face.skin_haar.min_face_px);
  EXPECT_EQ(file.face.skin_haar.min_neighbours, def.face.skin_haar.min_neighbours);
  EXPECT_EQ(file.face.skin_hog.min_region_px, def.face.skin_hog.min_region_px);
  EXPECT_EQ(file.face.skin_hog.slack, def.face.skin_hog.slack);
  EXPECT_EQ(file.face.skin_hog.min_face_fraction, def.face.skin_hog.min_face_fraction);
  EXPECT_EQ(file.face.skin_hog.min_face_px, def.face.skin_hog.min_face_px);
  EXPECT_EQ(file.face.skin_hog.min_score, def.face.skin_hog.min_score);
  EXPECT_EQ(file.face.skin_hog.max_search_px, def.face.skin_hog.max_search_px);
  EXPECT_EQ(file.face.verifier.model, "") << "the verifier is for photographs: off for the renders";
  EXPECT_EQ(file.face.verifier.min_score, def.face.verifier.min_score);
  EXPECT_EQ(file.face.verifier.relocate, def.face.verifier.relocate);
  EXPECT_EQ(file.face.verifier.relocate_min_score, def.face.verifier.relocate_min_score);
  EXPECT_EQ(file.face.verifier.min_window_px, def.face.verifier.min_window_px);
  EXPECT_EQ(file.face.verifier.search_refused_min_px, def.face.verifier.search_refused_min_px);
  EXPECT_EQ(file.face.verifier.search_refused_min_score, def.face.verifier.search_refused_min_score);
  EXPECT_EQ(file.face.candidate.part_width_ratio, def.face.candidate.part_width_ratio);
  EXPECT_EQ(file.face.candidate.border_exempt_height, def.face.candidate.border_exempt_height);
  EXPECT_EQ(file.face.candidate.close_up_accept_score, def.face.candidate.close_up_accept_score);
  EXPECT_EQ(file.tracking.enabled, def.tracking.enabled);
  EXPECT_EQ(file.tracking.tick_s, def.tracking.tick_s);
  EXPECT_EQ(file.tracking.gate_deg, def.tracking.gate_deg);
  EXPECT_EQ(file.tracking.max_distance_ratio, def.tracking.max_distance_ratio);
  EXPECT_EQ(file.tracking.max_missed_ticks, def.tracking.max_missed_ticks);
  EXPECT_EQ(file.tracking.miss_decay, def.tracking.miss_decay);
  EXPECT_EQ(file.tracking.strength_alpha, def.tracking.strength_alpha);
  EXPECT_EQ(file.tracking.measurement_noise_deg, def.tracking.measurement_noise_deg);
  EXPECT_EQ(file.tracking.acceleration_noise_deg_s2, def.tracking.acceleration_noise_deg_s2);
  EXPECT_EQ(file.tracking.coast_velocity_decay, def.tracking.coast_velocity_decay);
  EXPECT_EQ(file.tracking.max_tracks, def.tracking.max_tracks);
  EXPECT_EQ(file.tracking.smooth_direction, def.tracking.smooth_direction);
  EXPECT_EQ(file.tux.min_belly_inside, def.tux.min_belly_inside);
  EXPECT_EQ(file.tux.min_belly_width, def.tux.min_belly_width);
  EXPECT_EQ(file.tux.min_belly_height, def.tux.min_belly_height);
  EXPECT_EQ(file.tux.max_tilt_deg, def.tux.max_tilt_deg);
  EXPECT_EQ(file.tux.round_axis_ratio, def.tux.round_axis_ratio);
  EXPECT_EQ(file.tux.min_distance_m, def.tux.min_distance_m);
  EXPECT_EQ(file.tux.min_yellow_fraction, def.tux.min_yellow_fraction);
  EXPECT_EQ(file.tux.min_belly_fill, def.tux.min_belly_fill);
  EXPECT_EQ(file.face.skin_fraction, def.face.skin_fraction);
  EXPECT_EQ(file.face.off_axis_correction, def.face.off_axis_correction);
  EXPECT_EQ(file.face.candidate.border_margin_px, def.face.candidate.border_margin_px);
  EXPECT_EQ(ft.refine_top, dt.refine_top);
  EXPECT_EQ(file.face.candidate.upsample_to_px, def.face.candidate.upsample_to_px);
  EXPECT_EQ(file.face.strength.far_m, def.face.strength.far_m);
  EXPECT_EQ(file.toy.ball_diameter_m, def.toy.ball_diameter_m);
  EXPECT_EQ(file.tux.height_m, def.tux.height_m);
  EXPECT_EQ(file.sound.mics.left_m, def.sound.mics.left_m);
  EXPECT_EQ(file.sound.head_shadow, def.sound.head_shadow);
  EXPECT_EQ(file.camera.fovy_deg, 60.0);
  EXPECT_EQ(file.segmentation.connectivity, def.segmentation.connectivity);
}

TEST(PerceptionConfigTest, TheVerifiersModelIsFoundBesideTheConfigThatNamesIt) {
  const std::string text = "face:\n  verifier:\n    model: face_verifier.yaml\n";
  EXPECT_EQ(ParsePerceptionConfig(text, "/etc/mexi/perception.yaml").face.verifier.model,
            "/etc/mexi/face_verifier.yaml");
  EXPECT_EQ(ParsePerceptionConfig("face:\n  verifier:\n    model: /opt/v.yaml\n", "c/p.yaml").face.verifier.model,
            "/opt/v.yaml");
  // the shipped config with the verifier on: its model loads
  PerceptionConfig c = LoadPerceptionConfig(test::SourcePath("config/perception.yaml"));
  c.face.verifier.model = test::SourcePath("config/face_verifier.yaml");
  EXPECT_NO_THROW(Perception{c});
  c.face.verifier.model = test::SourcePath("config/no_such_verifier.yaml");
  EXPECT_THROW(Perception{c}, InputError);
}

TEST(PerceptionConfigTest, RealImagesGetTheCameraDetector) {
  const PerceptionConfig c = ParsePerceptionConfig("face:\n  camera_detector: blazeface\n", "p.yaml");
  EXPECT_EQ(c.face.detector, FaceDetectorKind::kRatioTemplate) << "the renders keep the template";
  EXPECT_EQ(ForCameraImages(c).face.detector, FaceDetectorKind::kBlazeFace);
  for (const FaceDetectorKind k : {FaceDetectorKind::kRatioTemplate, FaceDetectorKind::kSkinHaar,
                                   FaceDetectorKind::kSkinHog, FaceDetectorKind::kBlazeFace}) {
    EXPECT_EQ(FaceDetectorKindNamed(Name(k)), k);
  }
  EXPECT_FALSE(FaceDetectorKindNamed("haar").has_value());
  // a relative cascade is found beside the config, as the verifier's model is
  EXPECT_EQ(
      ParsePerceptionConfig("face:\n  skin_haar:\n    cascade: c.xml\n", "/etc/mexi/p.yaml").face.skin_haar.cascade,
      "/etc/mexi/c.xml");
  // skin_haar needs its cascade
  PerceptionConfig haar = LoadPerceptionConfig(test::SourcePath("config/perception.yaml"));
  haar.face.detector = FaceDetectorKind::kSkinHaar;
  EXPECT_NO_THROW(Perception{haar});
  haar.face.skin_haar.cascade = "/nonexistent/cascade.xml";
  EXPECT_THROW(Perception{haar}, InputError);
}

TEST(PerceptionConfigTest, BadValuesNameTheLine) {
  std::string msg;
  EXPECT_EQ(ErrorLine("camera:\n  fovy_deg: 60\n  fovx_deg: 60\n", &msg), 3);
  EXPECT_NE(msg.find("fovx_deg"), std::string::npos);
  EXPECT_EQ(ErrorLine("camera:\n  fovy_deg: wide\n"), 2);
  EXPECT_EQ(ErrorLine("camera:\n  fovy_deg: 200\n"), 2);
  EXPECT_EQ(ErrorLine("face:\n  template:\n    ratio_threshold: 0.9\n"), 3);
  EXPECT_EQ(ErrorLine("face:\n  template:\n    relations:\n      - [L_eye, nose, 2]\n", &msg), 4);
  EXPECT_NE(msg.find("nose"), std::string::npos);
  EXPECT_EQ(ErrorLine("face:\n  template:\n    relations:\n      - [L_forehead, L_eye, 5]\n"), 4);
  EXPECT_EQ(ErrorLine("segmentation:\n  connectivity: 6\n"), 2);
  EXPECT_EQ(ErrorLine("sound:\n  head_shadow: 1.5\n"), 2);
  EXPECT_EQ(ErrorLine("toy:\n  ball_diameter_m: -1\n"), 2);
  EXPECT_EQ(ErrorLine("face:\n  strength: {near_m: 3, far_m: 1}\n"), 2);
  EXPECT_EQ(ErrorLine("face:\n  distance_from: stereo\n"), 2);
  EXPECT_EQ(ErrorLine("face:\n  window_fraction_min: 0.8\n  window_fraction_max: 0.5\n"), 3);
  EXPECT_EQ(ErrorLine("face:\n  detector: haar\n"), 2);
  EXPECT_EQ(ErrorLine("face:\n  camera_detector: yunet\n", &msg), 2);
  EXPECT_NE(msg.find("skin_haar"), std::string::npos) << msg;
  EXPECT_EQ(ErrorLine("face:\n  skin_haar:\n    min_neighbors: 3\n"), 3);
  EXPECT_EQ(ErrorLine("face:\n  skin_haar:\n    slack: -1\n"), 3);
  EXPECT_EQ(ErrorLine("face:\n  skin_hog:\n    min_neighbours: 3\n", &msg), 3) << "the cascade's, not dlib's";
  EXPECT_NE(msg.find("min_score"), std::string::npos) << msg;
  EXPECT_EQ(ErrorLine("face:\n  skin_hog:\n    min_face_fraction: 2\n"), 3);
  EXPECT_EQ(ErrorLine("face:\n  skin_hog:\n    min_score: high\n"), 3);
  EXPECT_EQ(ErrorLine("face:\n  verifier:\n    min_scor: 1\n"), 3);
  EXPECT_EQ(ErrorLine("face:\n  verifier:\n    relocate: maybe\n"), 3);
  EXPECT_EQ(ErrorLine("tracking:\n  max_missed_ticks: -1\n"), 2);
  EXPECT_EQ(ErrorLine("tracking:\n  enabled: true\n  gate: 3\n"), 3);
  EXPECT_EQ(ErrorLine("face:\n  skin_fraction: 0\n"), 2);
  EXPECT_EQ(ErrorLine("face:\n  candidate:\n    border_margin_px: -1\n"), 3);
  EXPECT_EQ(ErrorLine("face:\n  template:\n    refine_top: 99\n"), 3);
  // a parse error, a key that is no scalar, a section that is no mapping
  EXPECT_EQ(ErrorLine("camera:\n  fovy_deg: [60\n"), 3);
  EXPECT_GE(ErrorLine("camera:\n  [a, b]: 1\n"), 0);
  EXPECT_EQ(ErrorLine("toy: 3\n"), 1);
  // colour classes
  const std::string skin_etc =
      "  - {name: toy_a, space: hsv, min: [200, 0.4, 0.2], max: [250, 1, 1]}\n"
      "  - {name: toy_b, space: hsv, min: [90, 0.4, 0.2], max: [150, 1, 1]}\n"
      "  - {name: tux_black, space: hsv, min: [0, 0, 0], max: [360, 1, 0.2]}\n"
      "  - {name: tux_white, space: hsv, min: [0, 0, 0.8], max: [360, 0.1, 1]}\n"
      "  - {name: tux_yellow, space: hsv, min: [40, 0.5, 0.5], max: [70, 1, 1]}\n";
  EXPECT_EQ(
      ErrorLine("color_classes:\n" + skin_etc + "  - {name: skin, space: lab, min: [0, 0, 0], max: [1, 1, 1]}\n", &msg),
      7);
  EXPECT_NE(msg.find("lab"), std::string::npos);
  EXPECT_EQ(ErrorLine("color_classes:\n" + skin_etc +
                      "  - name: skin\n    rules:\n      - {space: ycrcb, min: [0, 140, 0], "
                      "max: [255, 130, 255]}\n"),
            9);
  // any_of: a list of rule lists; an alternative that is empty or holds a bad rule names its line
  EXPECT_EQ(ErrorLine("color_classes:\n" + skin_etc + "  - name: skin\n    any_of:\n      - []\n"), 9);
  EXPECT_EQ(ErrorLine("color_classes:\n" + skin_etc +
                      "  - name: skin\n    any_of:\n      - [{space: rg, min: [0.5, 0, 0], max: [0.4, 1, 765]}]\n"),
            9);
  EXPECT_EQ(ErrorLine("color_classes:\n" + skin_etc +
                      "  - name: skin\n    any_of:\n      - [{space: rg, min: [0.3, 0, 0], max: [0.4, 1, 765]}]\n"),
            -1);
  // a missing required class has no line of its own
  EXPECT_EQ(ErrorLine("color_classes:\n" + skin_etc, &msg), 0);
  EXPECT_NE(msg.find("skin"), std::string::npos);
  // good: the same with skin
  EXPECT_EQ(ErrorLine("color_classes:\n" + skin_etc +
                      "  - {name: skin, space: ycrcb, min: [50, 133, 77], max: [240, 173, 127]}\n"),
            -1);
}

// a rule's space is read by name, ycrcb where none is given; an unknown one names the spaces
TEST(PerceptionConfigTest, ColourSpacesAreReadByName) {
  for (const ColorSpace space : {ColorSpace::kYCrCb, ColorSpace::kHsv, ColorSpace::kRg, ColorSpace::kRgb}) {
    EXPECT_EQ(ColorSpaceNamed(Name(space)), space) << Name(space);
  }
  EXPECT_FALSE(ColorSpaceNamed("YCrCb").has_value());
  const PerceptionConfig c = ParsePerceptionConfig(
      "color_classes:\n"
      "  - {name: toy_a, space: rgb, min: [0, 200, 0], max: [50, 255, 50]}\n"
      "  - {name: toy_b, space: rg, min: [0.4, 0, 0], max: [0.6, 0.2, 765]}\n"
      "  - {name: tux_black, space: hsv, min: [0, 0, 0], max: [360, 1, 0.2]}\n"
      "  - {name: tux_white, space: ycrcb, min: [200, 0, 0], max: [255, 255, 255]}\n"
      "  - {name: tux_yellow, space: hsv, min: [40, 0.5, 0.5], max: [70, 1, 1]}\n"
      "  - {name: skin, min: [50, 133, 77], max: [240, 173, 127]}\n",
      "p.yaml");
  const std::vector<ColorSpace> expected = {ColorSpace::kRgb,   ColorSpace::kRg,  ColorSpace::kHsv,
                                            ColorSpace::kYCrCb, ColorSpace::kHsv, ColorSpace::kYCrCb};
  ASSERT_EQ(c.color_classes.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(c.color_classes[i].rules[0].space, expected[i]) << i;
  std::string msg;
  EXPECT_EQ(ErrorLine("color_classes:\n  - {name: skin, space: lab, min: [0, 0, 0], max: [1, 1, 1]}\n", &msg), 2);
  EXPECT_EQ(msg, "unknown colour space 'lab' (ycrcb, hsv, rg, rgb)");
}

using testing::BadField;

class BadPerceptionNumber : public ::testing::TestWithParam<testing::BadNumberCase> {};

TEST_P(BadPerceptionNumber, IsAnInputErrorNamingFileLineAndField) {
  testing::ExpectBadNumberRejected([](const std::string& text) { ParsePerceptionConfig(text, "perception.yaml"); },
                                   "perception.yaml", GetParam());
}

// fields of every section, among them ones that were once read without a range check
INSTANTIATE_TEST_SUITE_P(
    Fields, BadPerceptionNumber,
    testing::BadNumbers({BadField{"fovy", "camera:\n  width_px: 320\n  fovy_deg: @\n", 3, "fovy_deg"},
                         BadField{"width_px", "camera:\n  width_px: @\n", 2, "width_px"},
                         BadField{"face_width", "face:\n  width_m: @\n", 2, "width_m"},
                         BadField{"near", "face:\n  strength: {near_m: @, far_m: 3}\n", 2, "near_m"},
                         BadField{"min_fill", "face:\n  candidate:\n    min_fill: @\n", 3, "min_fill"},
                         BadField{"weights", "face:\n  template:\n    group_weights: [1, 2, @, 4]\n", 3,
                                  "group_weights"},
                         BadField{"ball", "toy:\n  ball_diameter_m: @\n", 2, "ball_diameter_m"},
                         BadField{"yellow_margin", "tux:\n  yellow_margin: @\n", 2, "yellow_margin"},
                         BadField{"mic", "sound:\n  left_mic_m: [0, @, 0]\n", 2, "left_mic_m"},
                         BadField{"min_strength", "sound:\n  min_strength: @\n", 2, "min_strength"},
                         BadField{"fusion", "fusion:\n  max_angle_deg: @\n", 2, "max_angle_deg"},
                         BadField{"colour_rule",
                                  "color_classes:\n  - name: skin\n    rules:\n"
                                  "      - {space: ycrcb, min: [0, @, 0], max: [255, 255, 255]}\n",
                                  4, "min"}}),
    testing::BadNumberCaseName);

// the unknown-key lists, in the order the key tables give them (the messages before the tables)
TEST(PerceptionConfigTest, UnknownKeysListTheMappingsKeysInOrder) {
  std::string msg;
  EXPECT_EQ(ErrorLine("nope: 1\n", &msg), 1);
  EXPECT_EQ(msg,
            "the perception config: unknown field 'nope' (expected one of: camera, color_classes, segmentation, face, "
            "toy, tux, sound, fusion, tracking)");
  EXPECT_EQ(ErrorLine("face:\n  nope: 1\n", &msg), 2);
  EXPECT_EQ(msg,
            "face: unknown field 'nope' (expected one of: candidate, template, width_m, window_fraction, strength, "
            "max_faces, max_distance_m, distance_from, skin_fraction, window_fraction_min, window_fraction_max, "
            "off_axis_correction, verifier, detector, camera_detector, skin_haar, skin_hog, blazeface_model, "
            "blazeface_min_score, blazeface_box_fraction)");
  EXPECT_EQ(ErrorLine("face:\n  skin_haar:\n    nope: 1\n", &msg), 3);
  EXPECT_EQ(msg,
            "face.skin_haar: unknown field 'nope' (expected one of: min_region_px, slack, min_face_fraction, "
            "min_face_px, cascade, min_neighbours)");
  EXPECT_EQ(ErrorLine("face:\n  skin_hog:\n    nope: 1\n", &msg), 3);
  EXPECT_EQ(msg,
            "face.skin_hog: unknown field 'nope' (expected one of: min_region_px, slack, min_face_fraction, "
            "min_face_px, min_score, max_search_px)");
  EXPECT_EQ(ErrorLine("sound:\n  nope: 1\n", &msg), 2);
  EXPECT_EQ(msg,
            "sound: unknown field 'nope' (expected one of: left_mic_m, right_mic_m, min_distance_m, head_shadow, "
            "full_scale, min_strength)");
  EXPECT_EQ(ErrorLine("toy:\n  strength:\n    near: 1\n", &msg), 3);
  EXPECT_EQ(msg, "strength: unknown field 'near' (expected one of: near_m, far_m)");
  EXPECT_EQ(ErrorLine("color_classes:\n  - {name: skin, nope: 1}\n", &msg), 2);
  EXPECT_EQ(msg,
            "colour class: unknown field 'nope' (expected one of: name, rules, any_of, space, min, max, draw_bgr)");
  EXPECT_EQ(ErrorLine("color_classes:\n  - name: skin\n    rules:\n      - {space: hsv, hue: 1}\n", &msg), 4);
  EXPECT_EQ(msg, "colour rule: unknown field 'hue' (expected one of: space, min, max)");
  EXPECT_EQ(ErrorLine("color_classes:\n  - {space: hsv}\n", &msg), 2);
  EXPECT_EQ(msg, "colour class: missing field 'name'");
}

TEST(PerceptionConfigTest, TheTablesReadEveryKeyIntoItsField) {
  const PerceptionConfig c = ParsePerceptionConfig(
      "camera: {width_px: 64, height_px: 48, fovy_deg: 50}\n"
      "segmentation: {min_area_px: 5, connectivity: 4, max_regions: 7}\n"
      "face:\n"
      "  skin_hog: {min_region_px: 30, slack: 0.25, min_face_fraction: 0.5, min_face_px: 31, min_score: 0.5,"
      " max_search_px: 100}\n"
      "  candidate: {min_aspect: 0.9, max_aspect: 1.9, close_up_accept_score: 0.5}\n"
      "  template: {min_window_fraction: 0.3, max_window_fraction: 0.9, group_weights: [4, 3, 2, 1]}\n"
      "  strength: {near_m: 1, far_m: 2}\n"
      "  window_fraction_max: 0.6\n"
      "  distance_from: skin\n"
      "sound: {left_mic_m: [0, 0.1, 0], right_mic_m: [0, -0.1, 0], full_scale: 2}\n"
      "tux: {min_white_fraction: 0.1, max_white_fraction: 0.2, strength: {near_m: 0.1, far_m: 0.2}}\n"
      "toy: {min_area_px: 9, strength: {far_m: 4}}\n"
      "fusion: {max_angle_deg: 3}\n"
      "tracking: {max_tracks: 3, smooth_direction: false}\n",
      "p.yaml");
  EXPECT_EQ(c.camera.width_px, 64);
  EXPECT_EQ(c.camera.height_px, 48);
  EXPECT_EQ(c.camera.fovy_deg, 50.0);
  EXPECT_EQ(c.segmentation.connectivity, 4);
  EXPECT_EQ(c.segmentation.max_regions, 7);
  EXPECT_EQ(c.face.skin_hog.min_region_px, 30);
  EXPECT_EQ(c.face.skin_hog.slack, 0.25);
  EXPECT_EQ(c.face.skin_hog.min_face_fraction, 0.5);
  EXPECT_EQ(c.face.skin_hog.min_face_px, 31);
  EXPECT_EQ(c.face.skin_hog.min_score, 0.5);
  EXPECT_EQ(c.face.skin_hog.max_search_px, 100.0);
  EXPECT_EQ(c.face.skin_haar.min_region_px, DefaultPerceptionConfig().face.skin_haar.min_region_px);
  EXPECT_EQ(c.face.candidate.max_aspect, 1.9);
  EXPECT_EQ(c.face.candidate.close_up_accept_score, 0.5);
  EXPECT_EQ(c.face.ratio_template.max_window_fraction, 0.9);
  EXPECT_EQ(c.face.ratio_template.group_weights[0], 4.0);
  EXPECT_EQ(c.face.strength.near_m, 1.0);
  EXPECT_EQ(c.face.window_fraction_max, 0.6);
  EXPECT_EQ(c.face.distance_from, DistanceSource::kSkin);
  EXPECT_EQ(c.sound.mics.left_m[1], 0.1);
  EXPECT_EQ(c.sound.full_scale, 2.0);
  EXPECT_EQ(c.tux.max_white_fraction, 0.2);
  EXPECT_EQ(c.tux.strength.far_m, 0.2);
  EXPECT_EQ(c.toy.min_area_px, 9);
  EXPECT_EQ(c.toy.strength.far_m, 4.0);
  EXPECT_EQ(c.fusion.max_angle_deg, 3.0);
  EXPECT_EQ(c.tracking.max_tracks, 3);
  EXPECT_FALSE(c.tracking.smooth_direction);
}

// a class's own space/min/max are not read beside rules or any_of (as before the key tables)
TEST(PerceptionConfigTest, AClassesOwnRuleIsIgnoredBesideItsRules) {
  PerceptionConfig c = ParsePerceptionConfig(
      "color_classes:\n"
      "  - {name: toy_a, space: lab, min: [9, 9, 9], rules: [{space: hsv, min: [90, 0.4, 0.2], max: [150, 1, 1]}]}\n"
      "  - {name: toy_b, space: hsv, min: [270, 0.4, 0.2], max: [330, 1, 1]}\n"
      "  - {name: tux_yellow, space: hsv, min: [40, 0.5, 0.4], max: [70, 1, 1]}\n"
      "  - {name: tux_black, space: hsv, min: [0, 0, 0], max: [360, 1, 0.2]}\n"
      "  - {name: tux_white, space: hsv, min: [0, 0, 0.6], max: [360, 0.2, 1]}\n"
      "  - name: skin\n"
      "    max: [1, 1, 1]\n"
      "    any_of:\n"
      "      - [{space: rg, min: [0.3, 0.2, 90], max: [0.5, 0.4, 765]}]\n",
      "p.yaml");
  ASSERT_EQ(c.color_classes[0].rules.size(), 1u);
  EXPECT_EQ(c.color_classes[0].rules[0].space, ColorSpace::kHsv);
  EXPECT_EQ(c.color_classes[1].rules.size(), 1u);
  EXPECT_EQ(c.color_classes[1].rules[0].max[0], 330.0);
  const ColorClassConfig& skin = c.color_classes[5];
  EXPECT_TRUE(skin.rules.empty());
  ASSERT_EQ(skin.any_of.size(), 1u);
  EXPECT_EQ(skin.any_of[0][0].space, ColorSpace::kRg);
}

TEST(PerceptionConfigTest, MissingFileIsAnInputError) {
  try {
    LoadPerceptionConfig("/nonexistent/perception.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.file(), "/nonexistent/perception.yaml");
  }
}

}  // namespace
}  // namespace mexi
