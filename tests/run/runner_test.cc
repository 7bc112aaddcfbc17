// A whole run: the files SPEC §8 promises, the video's frame count, determinism.

#include "run/runner.h"

#include <algorithm>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "rig/run_config.h"
#include "common/input_error.h"
#include "sim/media_io.h"

namespace mexi {
namespace {

namespace fs = std::filesystem;

constexpr char kScenario[] = R"(
name: short_walk
duration: 2
actors:
  - name: visitor
    type: face
    texture: "drawn:bob"
    path:
      - {t: 0, pos: [2.0, 0.3, 0.47]}
      - {t: 2, pos: [0.9, 0.0, 0.47]}
  - {name: tux, type: tux, path: [{t: 0, pos: [1.5, -0.8, 0.42]}]}
servo_script:
  - {t: 0, targets: {neck_pan: 0.3, ear_left_tilt: 0.5}, velocity: 2.0}
expect:
  - {event: "truth.visitor.distance < 1.2", name: near}
  - {event: "servo.neck_pan.position > 0.25", name: turned}
)";

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

RunResult RunInto(const std::string& dir, bool record, const RunConfig& config = DefaultRunConfig()) {
  fs::remove_all(dir);
  RunOptions options;
  options.out_dir = dir;
  options.record = record;
  options.progress = false;
  return RunScenario(ParseScenario(kScenario, "short_walk.yaml"), config, options);
}

TEST(RunnerTest, WritesTraceSummaryPlotAndVideo) {
  const fs::path dir = fs::temp_directory_path() / "mexi_run_test";
  const RunResult r = RunInto(dir.string(), true);
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.ticks, 50);
  for (const char* f : {"trace.csv", "summary.json", "state.png", "video.mp4", "scene.xml"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  EXPECT_FALSE(fs::exists(dir / "trace.csv.part"));

  // the trace: a header with the SPEC's columns and one row per tick
  std::ifstream trace(dir / "trace.csv");
  std::string header;
  std::getline(trace, header);
  for (const char* col : {"t,", "servo.neck_pan.target", "servo.mouth_lower_right.position", "truth.visitor.visible",
                          "truth.visitor.distance", "truth.tux.visible"}) {
    EXPECT_NE(header.find(col), std::string::npos) << col;
  }
  int rows = 0;
  for (std::string line; std::getline(trace, line);) ++rows;
  EXPECT_EQ(rows, 50);

  const auto summary = nlohmann::json::parse(ReadAll(dir / "summary.json"));
  EXPECT_EQ(summary["scenario"], "short_walk");
  EXPECT_EQ(summary["passed"], true);
  EXPECT_EQ(summary["ended"], "completed");
  ASSERT_EQ(summary["expectations"].size(), 2u);
  EXPECT_GT(summary["expectations"][1]["t"].get<double>(), 0.0);

  // the video: H.264, duration x 25 frames
  cv::VideoCapture video((dir / "video.mp4").string());
  ASSERT_TRUE(video.isOpened());
  int frames = 0;
  for (cv::Mat f; video.read(f);) ++frames;
  EXPECT_NEAR(frames, 50, 1);
  EXPECT_EQ(r.video_frames, 50);
}

TEST(RunnerTest, SameScenarioSameTraceBitForBit) {
  const fs::path a = fs::temp_directory_path() / "mexi_run_det_a", b = fs::temp_directory_path() / "mexi_run_det_b";
  RunInto(a.string(), false);
  RunInto(b.string(), false);
  const std::string ta = ReadAll(a / "trace.csv"), tb = ReadAll(b / "trace.csv");
  EXPECT_GT(ta.size(), 1000u);
  EXPECT_EQ(ta, tb);
}

TEST(RunnerTest, ARunWithoutAVideoLoadsNoImageCodecs) {
  // drawn faces, no video: the textures and state.png are written with libpng, and OpenCV's
  // codecs (a plugin that brings ~240 libraries) are never loaded
  const fs::path dir = fs::temp_directory_path() / "mexi_run_no_codecs";
  ASSERT_FALSE(media::Loaded());
  const RunResult r = RunInto(dir.string(), false);
  EXPECT_EQ(r.ticks, 50);
  EXPECT_FALSE(media::Loaded());
  const cv::Mat plot = cv::imread((dir / "state.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(plot.empty());
  EXPECT_EQ(plot.channels(), 3);
  EXPECT_GT(plot.cols, 200);
  EXPECT_FALSE(cv::imread((dir / "assets" / "visitor.png").string()).empty());
}

TEST(RunnerTest, EyesPerceivedInParallelGiveTheSameTrace) {
  // the two eyes on two threads (the default) or one after the other: the same percepts
  RunConfig serial = DefaultRunConfig();
  serial.parallel_eyes = false;
  ASSERT_TRUE(DefaultRunConfig().parallel_eyes);
  const fs::path a = fs::temp_directory_path() / "mexi_run_eyes_parallel",
                 b = fs::temp_directory_path() / "mexi_run_eyes_serial";
  RunInto(a.string(), false);
  RunInto(b.string(), false, serial);
  const std::string ta = ReadAll(a / "trace.csv"), tb = ReadAll(b / "trace.csv");
  EXPECT_EQ(ta, tb);
  // and the comparison means something: the walking face was seen, by both eyes at once
  std::istringstream rows(ta);
  std::string header, row;
  std::getline(rows, header);
  const std::string column = "percept.face.strength";
  const auto at = header.find(column);
  ASSERT_NE(at, std::string::npos);
  const auto index = std::count(header.begin(), header.begin() + static_cast<std::ptrdiff_t>(at), ',');
  int seen = 0;
  while (std::getline(rows, row)) {
    std::istringstream cells(row);
    std::string cell;
    for (long c = 0; c <= index; ++c) std::getline(cells, cell, ',');
    if (!cell.empty() && std::stod(cell) > 0) ++seen;
  }
  EXPECT_GT(seen, 10) << "ticks with a face percept, of 50";
}

TEST(RunConfigTest, ShippedRunYamlHoldsTheDefaults) {
  // config/run.yaml documents the defaults: loading it changes nothing
  const RunConfig shipped = LoadRunConfig(ProjectRoot() + "/config/run.yaml"), d = DefaultRunConfig();
  const RenderSettings &a = shipped.render, &b = d.render;
  EXPECT_EQ(shipped.tick_rate_hz, d.tick_rate_hz);
  EXPECT_EQ(shipped.pwm_frame_s, d.pwm_frame_s);
  EXPECT_EQ(shipped.video_camera, d.video_camera);
  EXPECT_EQ(shipped.parallel_eyes, d.parallel_eyes);
  EXPECT_EQ(shipped.gl, d.gl);
  EXPECT_EQ(a.eye_width_px, b.eye_width_px);
  EXPECT_EQ(a.eye_height_px, b.eye_height_px);
  EXPECT_EQ(a.view_width_px, b.view_width_px);
  EXPECT_EQ(a.view_height_px, b.view_height_px);
  EXPECT_EQ(a.shadows, b.shadows);
  EXPECT_EQ(a.reflections, b.reflections);
  EXPECT_EQ(a.multisamples, b.multisamples);
  EXPECT_EQ(a.frustum_culling, b.frustum_culling);
  EXPECT_EQ(a.plane_grid_m, b.plane_grid_m);
  EXPECT_EQ(a.plane_textures_trilinear, b.plane_textures_trilinear);
  EXPECT_EQ(a.eye_geom_slices, b.eye_geom_slices);
  EXPECT_EQ(a.eye_geom_stacks, b.eye_geom_stacks);
}

TEST(RunConfigTest, RenderSettingsAreReadAndCheckedWithTheirLine) {
  const fs::path path = fs::temp_directory_path() / "mexi_run_config_render.yaml";
  const auto write = [&](const std::string& text) { std::ofstream(path) << text; };
  write("parallel_eyes: false\nrender:\n  frustum_culling: false\n  plane_grid_m: 0\n  eye_geom_slices: 0\n");
  const RunConfig c = LoadRunConfig(path.string());
  EXPECT_FALSE(c.parallel_eyes);
  EXPECT_FALSE(c.render.frustum_culling);
  EXPECT_EQ(c.render.plane_grid_m, 0.0);
  EXPECT_EQ(c.render.eye_geom_slices, 0);
  EXPECT_EQ(c.render.eye_geom_stacks, 8);
  write("render:\n  eye_width_px: 320\n  eye_geom_stacks: 1\n");
  try {
    LoadRunConfig(path.string());
    FAIL() << "a sphere of one stack was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + ":3: eye_geom_stacks: 0 (the model's) or at least 2"),
              std::string::npos)
        << e.what();
  }
  write("render:\n  plane_grid_m: .nan\n");
  EXPECT_THROW(LoadRunConfig(path.string()), InputError);
}

TEST(RunConfigTest, UnknownKeysListTheTablesKeysInOrder) {
  const fs::path path = fs::temp_directory_path() / "mexi_run_config_keys.yaml";
  const auto message = [&](const std::string& text) -> std::string {
    std::ofstream(path) << text;
    try {
      LoadRunConfig(path.string());
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message("speech: false\nnope: 1\n")
                .find(path.string() +
                      ":2: run config: unknown field 'nope' (expected one of: tick_rate_hz, pwm_frame_s, render, "
                      "video_camera, servo_config, perception_config, behavior_config, emotion_config, "
                      "speech_config, speech, parallel_eyes, gl)"),
            std::string::npos);
  EXPECT_NE(message("render:\n  eyes: 2\n")
                .find(path.string() +
                      ":2: render: unknown field 'eyes' (expected one of: eye_width_px, eye_height_px, view_width_px, "
                      "view_height_px, shadows, reflections, multisamples, frustum_culling, plane_grid_m, "
                      "plane_textures_trilinear, eye_geom_slices, eye_geom_stacks)"),
            std::string::npos);
  std::ofstream(path) << "tick_rate_hz: 50\npwm_frame_s: 0.01\nvideo_camera: front\nspeech: false\n"
                         "render: {eye_width_px: 64, shadows: true, multisamples: 4, eye_geom_slices: 3}\n";
  const RunConfig c = LoadRunConfig(path.string());
  EXPECT_EQ(c.tick_rate_hz, 50.0);
  EXPECT_EQ(c.pwm_frame_s, 0.01);
  EXPECT_EQ(c.video_camera, "front");
  EXPECT_FALSE(c.speech);
  EXPECT_EQ(c.render.eye_width_px, 64);
  EXPECT_TRUE(c.render.shadows);
  EXPECT_EQ(c.render.multisamples, 4);
  EXPECT_EQ(c.render.eye_geom_slices, 3);
  EXPECT_EQ(c.servo_config, DefaultRunConfig().servo_config) << "made absolute as the defaults";
  EXPECT_NE(message("tick_rate_hz: 30\n").find("a tick must hold a whole number of PWM frames"), std::string::npos);
}

TEST(RunConfigTest, GlPlatformIsOsMesaOrEgl) {
  const fs::path path = fs::temp_directory_path() / "mexi_run_config_gl.yaml";
  const auto write = [&](const std::string& text) { std::ofstream(path) << text; };
  EXPECT_EQ(DefaultRunConfig().gl, GlPlatform::kOsMesa);
  write("gl: egl\n");
  EXPECT_EQ(LoadRunConfig(path.string()).gl, GlPlatform::kEgl);
  write("speech: false\ngl: vulkan\n");
  try {
    LoadRunConfig(path.string());
    FAIL() << "an unknown GL platform was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + ":2: gl must be 'osmesa' or 'egl'"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace mexi

namespace mexi {
namespace {

TEST(RunnerTest, MexiGreetsAFaceAndTheMouthMovesWithTheAudio) {
  // a face right in front from the start: FollowFace dominates, MEXI greets it
  const fs::path dir = fs::temp_directory_path() / "mexi_run_speech";
  fs::remove_all(dir);
  RunOptions options;
  options.out_dir = dir.string();
  options.record = true;
  options.progress = false;
  const Scenario s = ParseScenario(R"(
duration: 3
actors:
  - {name: visitor, type: face, texture: "drawn:bob", path: [{t: 0, pos: [0.8, 0.0, 0.47]}]}
)",
                                   "greeting.yaml");
  const RunResult r = RunScenario(s, DefaultRunConfig(), options);
  const auto summary = nlohmann::json::parse(ReadAll(dir / "summary.json"));
  ASSERT_GE(summary["said"].size(), 1u);
  EXPECT_EQ(summary["said"][0]["trigger"], "greet_face");
  EXPECT_TRUE(fs::exists(dir / "speech.wav"));
  EXPECT_GT(fs::file_size(dir / "speech.wav"), 3 * 22050u) << "3 s of 16-bit mono audio";
  // the mouth opened while MEXI spoke
  std::ifstream trace(dir / "trace.csv");
  std::string header, line;
  std::getline(trace, header);
  int col = 0, opening_col = -1;
  for (std::size_t p = 0, q; (q = header.find(',', p)) != std::string::npos || p < header.size(); p = q + 1, ++col) {
    if (header.substr(p, (q == std::string::npos ? header.size() : q) - p) == "speech.opening") opening_col = col;
    if (q == std::string::npos) break;
  }
  ASSERT_GE(opening_col, 0);
  double max_opening = 0;
  while (std::getline(trace, line)) {
    std::size_t p = 0;
    for (int c = 0; c < opening_col; ++c) p = line.find(',', p) + 1;
    const std::string cell = line.substr(p, line.find(',', p) - p);
    if (!cell.empty()) max_opening = std::max(max_opening, std::stod(cell));
  }
  EXPECT_GT(max_opening, 0.3);
  // the video carries the sound
  FILE* probe =
      popen(("ffprobe -v error -show_entries stream=codec_type -of csv " + (dir / "video.mp4").string()).c_str(), "r");
  std::string streams;
  char buf[256];
  while (fgets(buf, sizeof buf, probe) != nullptr) streams += buf;
  pclose(probe);
  EXPECT_NE(streams.find("audio"), std::string::npos) << streams;
  EXPECT_EQ(r.video_frames, 75);
}

}  // namespace
}  // namespace mexi
