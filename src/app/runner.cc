#include "app/runner.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "app/plot.h"
#include "app/trace.h"
#include "app/video_recorder.h"
#include "common/input_error.h"
#include "sim/ground_truth.h"
#include "sim/mujoco_world.h"
#include "sim/renderer.h"
#include "sim/scene_builder.h"

namespace mexi {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string ProjectRoot() {
  if (const char* root = std::getenv("MEXI_ROOT"); root != nullptr && *root != '\0') return root;
  return MEXI_SOURCE_DIR;
}

namespace {

double Ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

// the servo script's commands at time t: each servo holds its latest scripted target
class ServoScript {
 public:
  explicit ServoScript(const std::vector<ServoKeyframe>& keys) : keys_(keys) {}
  void Advance(double t_s, ServoCommands* cmd) {
    while (next_ < keys_.size() && keys_[next_].t_s <= t_s + 1e-9) {
      const ServoKeyframe& k = keys_[next_++];
      for (std::size_t s = 0; s < kServoCount; ++s) {
        if (!k.target_rad[s]) continue;
        cmd->target_rad[s] = *k.target_rad[s];
        cmd->velocity_rad_s[s] = k.velocity_rad_s;
      }
      if (k.led_level) cmd->led_level = *k.led_level;
    }
  }

 private:
  const std::vector<ServoKeyframe>& keys_;
  std::size_t next_ = 0;
};

// stand-in for the Action Control until the firmware drives the servos: ramps each servo's
// set point towards its target at the commanded speed, once per PWM frame
class DirectServoDriver {
 public:
  void Frame(const ServoCommands& cmd, double frame_s, MujocoWorld* world) {
    for (std::size_t s = 0; s < kServoCount; ++s) {
      const double v = cmd.velocity_rad_s[s];
      const double target = cmd.target_rad[s];
      if (v <= 0) { set_point_[s] = target; }
      else {
        const double step = v * frame_s;
        set_point_[s] += std::clamp(target - set_point_[s], -step, step);
      }
      world->SetServoTarget(s, set_point_[s]);
    }
    world->SetLedLevels(cmd.led_level);
  }

 private:
  std::array<double, kServoCount> set_point_{};
};

class ProgressBar {
 public:
  ProgressBar(bool enabled, int total) : enabled_(enabled && isatty(STDERR_FILENO)), total_(total) {}
  void Update(int done, double t_s) {
    if (!enabled_ || (done % 5 != 0 && done != total_)) return;
    const int width = 40, filled = static_cast<int>(width * static_cast<double>(done) / total_);
    std::fprintf(stderr, "\r[%s%s] %5.1f s simulated", std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), t_s);
    if (done == total_) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }

 private:
  bool enabled_;
  int total_;
};

struct TruthColumns {
  int visible, distance, azimuth, left_visible, left_u, left_v, right_visible, right_u, right_v;
};

}  // namespace

RunResult RunScenario(const Scenario& scenario, const RunConfig& config, const RunOptions& options) {
  RunResult result;
  result.out_dir = options.out_dir.empty() ? (fs::path("out") / scenario.name).string() : options.out_dir;
  std::error_code ec;
  fs::create_directories(result.out_dir, ec);
  if (ec || !fs::is_directory(result.out_dir)) {
    throw InputError(result.out_dir, 0, "cannot create the output folder: " + ec.message());
  }
  if (access(result.out_dir.c_str(), W_OK) != 0) throw InputError(result.out_dir, 0, "the output folder is not writable");
  const fs::path out(result.out_dir);

  // the world: the head model plus the scenario's actors
  SceneBuildOptions scene_options{options.model_path.empty() ? ProjectRoot() + "/models/mexi.xml" : options.model_path,
                                  options.data_dir.empty() ? ProjectRoot() + "/data" : options.data_dir,
                                  result.out_dir};
  const BuiltScene scene = BuildScene(scenario, scene_options);
  MujocoWorld world(LoadModel(scene.xml_path));
  OffscreenRenderer renderer(world.model(), config.render);
  result.gl_renderer = renderer.gl_renderer();
  const int view_camera = world.camera_id(config.video_camera);
  if (view_camera < 0) throw InputError("run config", 0, fmt::format("no camera '{}' in the model", config.video_camera));
  std::vector<int> mocap;
  for (const auto& a : scene.actors) mocap.push_back(world.MocapIndex(a.body));
  CameraModel camera{config.render.eye_width_px, config.render.eye_height_px,
                     world.model()->cam_fovy[world.eye_camera_id(0)] * std::numbers::pi / 180.0};

  // the trace's columns (SPEC §8)
  Trace trace;
  const int col_t = trace.AddColumn("t");
  std::vector<TruthColumns> truth_cols;
  for (const auto& a : scene.actors) {
    const auto c = [&](const char* what) { return trace.AddColumn(fmt::format("truth.{}.{}", a.name, what)); };
    truth_cols.push_back({c("visible"), c("distance"), c("azimuth"), c("left_visible"), c("left_u"), c("left_v"),
                          c("right_visible"), c("right_u"), c("right_v")});
  }
  std::array<int, kServoCount> col_target{}, col_position{};
  for (std::size_t s = 0; s < kServoCount; ++s) {
    col_target[s] = trace.AddColumn(fmt::format("servo.{}.target", kServoNames[s]));
    col_position[s] = trace.AddColumn(fmt::format("servo.{}.position", kServoNames[s]));
  }
  std::array<int, kLedBlockCount> col_led{};
  for (std::size_t i = 0; i < kLedBlockCount; ++i) {
    col_led[i] = trace.AddColumn(fmt::format("led.brow_{}_{}.level", i < kBrowBlocks ? "left" : "right", i % kBrowBlocks));
  }
  CheckExpectationSignals(scenario, trace);
  trace.OpenFile((out / "trace.csv").string());

  std::optional<VideoRecorder> video;
  cv::Mat view, frame, left, right;
  if (options.record) {
    video.emplace((out / "video.mp4").string(),
                  ComposedFrameSize({config.render.view_width_px, config.render.view_height_px},
                                    {config.render.eye_width_px, config.render.eye_height_px}),
                  config.tick_rate_hz);
  }

  const double tick_s = 1.0 / config.tick_rate_hz;
  const int ticks = static_cast<int>(std::lround(scenario.duration_s * config.tick_rate_hz));
  const int frames_per_tick = static_cast<int>(std::lround(tick_s / config.pwm_frame_s));
  const int steps_per_frame = std::max(1, static_cast<int>(std::lround(config.pwm_frame_s / world.timestep_s())));
  ServoScript script(scenario.servo_script);
  DirectServoDriver driver;
  ServoCommands commands;
  std::vector<ActorTruth> truth;
  ProgressBar progress(options.progress && scenario.duration_s >= config.progress_after_s, ticks);
  Clock::duration render_time{}, physics_time{}, control_time{}, record_time{};
  const auto wall_start = Clock::now();

  for (int k = 0; k < ticks; ++k) {
    const double t = k * tick_s;
    // scene script: every actor where its path puts it; faces turn towards the head
    for (std::size_t i = 0; i < scene.actors.size(); ++i) {
      const ActorSpec& spec = scenario.actors[i];
      const Eigen::Vector3d pos = PositionAt(spec, t);
      const double yaw = YawAt(spec, t).value_or(std::atan2(-pos.y(), -pos.x()));
      world.SetMocapPose(mocap[i], pos, yaw);
    }
    world.Forward();

    // sense: what the eyes see now, and the truth about it
    auto c0 = Clock::now();
    renderer.RenderEyes(world.data(), world.eye_camera_id(0), world.eye_camera_id(1), &left, &right);
    ComputeGroundTruth(world, scene.actors, camera, &truth);
    auto c1 = Clock::now();
    render_time += c1 - c0;

    // decide: scripted servo targets (perception, behaviour and emotion plug in here)
    script.Advance(t, &commands);
    auto c2 = Clock::now();
    control_time += c2 - c1;

    // record the state at t, as the eyes saw it
    trace.Set(col_t, t);
    for (std::size_t i = 0; i < truth.size(); ++i) {
      const ActorTruth& a = truth[i];
      const TruthColumns& c = truth_cols[i];
      trace.Set(c.visible, a.visible() ? 1 : 0);
      trace.Set(c.distance, a.distance_m);
      trace.Set(c.azimuth, a.azimuth_rad);
      trace.Set(c.left_visible, a.eye[0].visible ? 1 : 0);
      trace.Set(c.left_u, a.eye[0].u_px);
      trace.Set(c.left_v, a.eye[0].v_px);
      trace.Set(c.right_visible, a.eye[1].visible ? 1 : 0);
      trace.Set(c.right_u, a.eye[1].u_px);
      trace.Set(c.right_v, a.eye[1].v_px);
    }
    for (std::size_t s = 0; s < kServoCount; ++s) {
      trace.Set(col_target[s], commands.target_rad[s]);
      trace.Set(col_position[s], world.ServoPosition(s));
    }
    for (std::size_t i = 0; i < kLedBlockCount; ++i) trace.Set(col_led[i], world.led_levels()[i]);
    trace.CommitRow();
    if (video) {
      renderer.RenderView(world.data(), view_camera, &view);
      ComposeFrame(view, left, right, fmt::format("MEXI twin  {}  t = {:6.2f} s", scenario.name, t), &frame);
      video->Write(frame);
    }
    auto c3 = Clock::now();
    record_time += c3 - c2;

    // act: the servos follow, PWM frame by PWM frame
    for (int f = 0; f < frames_per_tick; ++f) {
      driver.Frame(commands, config.pwm_frame_s, &world);
      world.Step(steps_per_frame);
    }
    physics_time += Clock::now() - c3;
    progress.Update(k + 1, t + tick_s);
  }

  result.ticks = ticks;
  result.wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  const double n = std::max(1, ticks);
  result.stage = {Ms(render_time) / n, Ms(physics_time) / n, Ms(control_time) / n, Ms(record_time) / n};
  trace.Close();
  if (video) {
    result.video_frames = video->frames();
    video->Close();
  }
  result.mujoco_warnings = MujocoWarningCount();

  // expectations, plot, summary
  result.expectations = EvaluateExpectations(scenario, trace);
  for (const auto& e : result.expectations) result.passed = result.passed && e.passed;

  std::vector<PlotPanel> panels = {
      {"neck (rad)", {{"servo.neck_pan.position", "pan", {200, 80, 30}}, {"servo.neck_tilt.position", "tilt", {30, 150, 30}},
                      {"servo.neck_draw.position", "draw", {30, 30, 200}}}, 0, 0},
      {"eyes (rad)", {{"servo.eye_left_pan.position", "left pan", {200, 80, 30}}, {"servo.eye_left_tilt.position", "left tilt", {30, 150, 30}}}, 0, 0},
      {"ears (rad)", {{"servo.ear_left_tilt.position", "left tilt", {200, 80, 30}}, {"servo.ear_right_tilt.position", "right tilt", {30, 150, 30}}}, 0, 0},
      {"mouth (rad)", {{"servo.mouth_upper_left.position", "upper left", {200, 80, 30}}, {"servo.mouth_lower_left.position", "lower left", {30, 150, 30}}}, 0, 0},
  };
  PlotPanel truth_panel{"actors: distance to the head (m)", {}, 0, 0};
  const cv::Scalar palette[] = {{180, 60, 60}, {60, 140, 60}, {60, 60, 180}, {160, 120, 20}, {120, 30, 150}};
  for (std::size_t i = 0; i < scene.actors.size(); ++i) {
    truth_panel.series.push_back({fmt::format("truth.{}.distance", scene.actors[i].name), scene.actors[i].name, palette[i % 5]});
  }
  if (!truth_panel.series.empty()) panels.insert(panels.begin(), truth_panel);
  WritePlot(trace, panels, fmt::format("MEXI twin - {} (seed {})", scenario.name, options.seed.value_or(scenario.seed)),
            (out / "state.png").string());

  nlohmann::json summary;
  summary["scenario"] = scenario.name;
  summary["file"] = scenario.file;
  summary["seed"] = options.seed.value_or(scenario.seed);
  summary["duration_s"] = scenario.duration_s;
  summary["ticks"] = ticks;
  summary["ended"] = "completed";
  summary["passed"] = result.passed;
  summary["wall_s"] = result.wall_s;
  summary["realtime_factor"] = result.wall_s > 0 ? scenario.duration_s / result.wall_s : 0.0;
  summary["stage_ms"] = {{"render", result.stage.render_ms}, {"physics", result.stage.physics_ms},
                         {"control", result.stage.control_ms}, {"record", result.stage.record_ms}};
  summary["renderer"] = result.gl_renderer;
  summary["mujoco_warnings"] = result.mujoco_warnings;
  summary["outputs"] = {{"trace", "trace.csv"}, {"plot", "state.png"}, {"scene", "scene.xml"}};
  if (video) summary["outputs"]["video"] = "video.mp4", summary["video_frames"] = result.video_frames;
  auto& expectations = summary["expectations"] = nlohmann::json::array();
  for (const auto& e : result.expectations) {
    nlohmann::json j = {{"name", e.name}, {"kind", e.kind}, {"passed", e.passed}, {"detail", e.detail}};
    if (e.time_s) j["t"] = *e.time_s;
    expectations.push_back(j);
  }
  const std::string summary_path = (out / "summary.json").string();
  std::ofstream(summary_path + ".part") << summary.dump(2) << "\n";
  fs::rename(summary_path + ".part", summary_path, ec);
  return result;
}

}  // namespace mexi
