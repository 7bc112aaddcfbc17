#pragma once
// The closed loop of one run (SPEC §1), owned by one object that calls every tower in a fixed
// order with the simulated time:
//   scene script -> MuJoCo world -> render both eyes -> Perception -> percepts
//   -> Behavior System + Emotion Engine (ModelTower) -> servo commands
//   -> servo bus (sim: Maestro bytes over an emulated UART to the firmware) -> PWM frames
//   -> MuJoCo servos, physics stepped in between.
// No component reads the clock; the loop owner passes t to each.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/videoio.hpp>

#include "app/run_config.h"
#include "emotion/model_tower.h"
#include "hardware/servo_bus.h"
#include "hardware/servo_calibration.h"
#include "perception/perception.h"
#include "scenario/scenario.h"
#include "sim/ground_truth.h"
#include "sim/mujoco_world.h"
#include "sim/renderer.h"
#include "sim/scene_builder.h"

namespace mexi {

class SimServoBus;
class SpeechDirector;

/// Where the commands come from: the model tower, or the scenario's servo script.
enum class CommandSource { kModelTower, kScript };

/// What a tick does: everything, or (for `mexi bench`) only the scene, rendering and physics,
/// or only the scene and physics.
enum class TickMode { kFull, kRenderOnly, kPhysicsOnly };

/// Every PWM frame the firmware sends is checked against the calibrated pulse range of its
/// channel (0, no pulse, is allowed: the servo holds).
struct LimitCheck {
  long frames_checked = 0;
  long violations = 0;  // pulses outside [min_us, max_us], over all frames and channels
};

struct LoopTimes {
  double render_s = 0, perception_s = 0, model_s = 0, speech_s = 0, firmware_s = 0, physics_s = 0;
};

/// Makes the GL context the eyes are rendered in, once the model is loaded (the live viewer
/// opens its window here and shares its context); none: a headless OSMesa context.
using GlContextFactory = std::function<std::unique_ptr<GlContext>(mjModel* model)>;

class ClosedLoop {
 public:
  /// Builds the scene into out_dir and wires every tower. @throws InputError on bad input.
  /// `camera`: a video file or camera device whose frames replace the rendered eyes (hardware
  /// mode: both eyes see the one real camera); empty: the eyes are rendered.
  /// `make_gl`: where the eyes are rendered (see GlContextFactory).
  ClosedLoop(const Scenario& scenario, const RunConfig& config, const ServoBusOptions& bus_options,
             const std::string& model_path, const std::string& data_dir, const std::string& out_dir,
             const std::string& camera = "", const GlContextFactory& make_gl = {});
  ~ClosedLoop();

  /// Tick k: sense, decide and act for [k * tick, (k + 1) * tick). Afterwards the accessors show
  /// the state at the tick's start (what the eyes saw and what was decided on it).
  void Tick(int k, TickMode mode = TickMode::kFull);

  /// Real-time runs: called with a simulated time the loop must not run ahead of (the wall
  /// clock's owner sleeps until then). Headless runs have none and go as fast as they can.
  void set_pacer(std::function<void(double t_s)> pacer) { pacer_ = std::move(pacer); }

  double tick_s() const { return tick_s_; }
  CommandSource command_source() const { return source_; }

  // what the loop saw and decided in the last tick
  const cv::Mat& left_eye() const { return left_; }
  const cv::Mat& right_eye() const { return right_; }
  const PerceptFrame& percepts() const { return percepts_; }
  const std::vector<ActorTruth>& truth() const { return truth_; }
  const ServoCommands& commands() const { return commands_; }
  const ServoStates& states() const { return states_; }       // as the bus reported them
  const std::array<double, kServoCount>& positions() const { return positions_; }  // joint angles at t
  const std::array<double, kServoCount>& pulses_us() const { return pulses_us_; }    // PWM at t
  BusStatus bus_status() const { return bus_status_; }
  bool camera_ended() const { return camera_ended_; }  // a camera file ran out of frames

  const BuiltScene& scene() const { return scene_; }
  MujocoWorld& world() { return *world_; }
  const MujocoWorld& world() const { return *world_; }
  OffscreenRenderer& renderer() { return *renderer_; }
  const Perception& perception() const { return *perception_; }
  const ModelTower& tower() const { return *tower_; }
  const ServoBus& bus() const { return *bus_; }
  const SpeechDirector* speech() const { return speech_.get(); }  // null when speech is off
  const LoopTimes& times() const { return times_; }
  const LimitCheck& limit_check() const { return limit_check_; }  // sim backend only

 private:
  void PlaceActors(double t_s);
  void Hear(double t_s);
  void ApplyPwmFrame();

  const Scenario& scenario_;
  RunConfig config_;
  double tick_s_;
  int steps_per_tick_;
  int frames_per_tick_;
  std::function<void(double)> pacer_;
  CommandSource source_;
  BuiltScene scene_;
  std::unique_ptr<MujocoWorld> world_;
  std::unique_ptr<OffscreenRenderer> renderer_;
  std::unique_ptr<Perception> perception_;
  std::unique_ptr<ModelTower> tower_;
  ServoCalibration calibration_;
  std::unique_ptr<ServoBus> bus_;
  SimServoBus* sim_bus_ = nullptr;  // the bus when it is the sim backend
  std::unique_ptr<SpeechDirector> speech_;
  std::unique_ptr<cv::VideoCapture> camera_capture_;
  cv::Mat camera_frame_, camera_eye_;
  bool camera_ended_ = false;
  std::uint32_t last_frame_ = ~0u;
  std::vector<int> mocap_;
  CameraModel camera_;
  int head_body_ = -1;

  std::size_t next_script_ = 0;
  SoundInput sound_;
  cv::Mat left_, right_;
  PerceptFrame percepts_;
  std::vector<ActorTruth> truth_;
  ServoCommands commands_;
  ServoStates states_;
  std::array<double, kServoCount> positions_{}, pulses_us_{};
  BusStatus bus_status_ = BusStatus::kOk;
  LoopTimes times_;
  LimitCheck limit_check_;
};

}  // namespace mexi
