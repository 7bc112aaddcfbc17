#include "rig/assembly.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <utility>

#include "rig/speech_director.h"
#include "loop/startup_timer.h"
#include "common/input_error.h"
#include "hardware/sim_servo_bus.h"

namespace mexi {

namespace {

void Mark(const RigSpec& spec, std::string_view stage,
          std::initializer_list<std::pair<std::string_view, double>> within = {}) {
  if (spec.startup != nullptr) spec.startup->Mark(stage, within);
}

std::unique_ptr<SceneWorld> BuildWorld(const RigSpec& spec) {
  BuiltScene scene = BuildScene(*spec.scenario, {spec.model_path, spec.data_dir, spec.out_dir});
  Mark(spec, "scene", {{"textures", scene.textures_s}});
  auto world = std::make_unique<MujocoWorld>(LoadModel(scene.xml_path));
  const RenderSettings& r = spec.config.render;
  const double fovy_deg = world->model()->cam_fovy[world->eye_camera_id(0)];
  const CameraModel eye_camera{r.eye_width_px, r.eye_height_px, fovy_deg * std::numbers::pi / 180.0};
  return std::make_unique<SceneWorld>(*spec.scenario, std::move(scene), std::move(world), eye_camera);
}

// the Action Control: the firmware behind an emulated wire driving the simulated servos, or a
// bus (a real device, or a mirror) whose read-back they follow
void BuildServoPlant(const RigSpec& spec, Rig* rig) {
  MujocoWorld& world = rig->world->world();
  if (spec.bus.backend == ServoBackend::kSim) {
    auto sim = std::make_unique<SimServoBus>(rig->calibration, spec.bus);
    SimServoBus& bus = *sim;
    rig->bus = std::move(sim);
    if (const BusStatus s = bus.Configure(); s != BusStatus::kOk) {
      throw InputError("sim", 0, fmt::format("cannot configure the sim servo bus: {}", ToString(s)));
    }
    bus.Activate(0.0);
    auto plant = std::make_unique<FirmwarePlant>(bus, rig->calibration, world);
    rig->limit_check = &plant->limit_check();
    rig->plant = std::move(plant);
    return;
  }
  rig->bus = MakeServoBus(rig->calibration, spec.bus);
  if (const BusStatus s = rig->bus->Configure(); s != BusStatus::kOk) {
    const std::string name(ToString(spec.bus.backend));
    throw InputError(spec.bus.backend == ServoBackend::kSerial ? spec.bus.port : name, 0,
                     fmt::format("cannot configure the {} servo bus: {}", name, ToString(s)));
  }
  rig->bus->Activate(0.0);
  const int steps_per_tick = static_cast<int>(std::lround(rig->tick_s() / world.timestep_s()));
  const int frames_per_tick = static_cast<int>(std::lround(rig->tick_s() / spec.config.pwm_frame_s));
  rig->plant = std::make_unique<ReadBackPlant>(*rig->bus, rig->calibration, world, steps_per_tick / frames_per_tick,
                                               spec.wait_until);
}

}  // namespace

HeadSensors ResolveHeadSensors(const MujocoWorld& world, const RenderSettings& render) {
  HeadSensors g;
  g.eye = {render.eye_width_px, render.eye_height_px, world.model()->cam_fovy[world.eye_camera_id(0)]};
  const HeadPose head = HeadPoseOf(world);
  for (int side = 0; side < 2; ++side) {
    const Eigen::Vector3d mic = head.ToHead(world.SitePosition(world.mic_site_id(side)));
    (side == 0 ? g.mics.left_m : g.mics.right_m) = {mic.x(), mic.y(), mic.z()};
  }
  // the eyes' rotation centres from their midpoint (the truth's, SensorPoses' reference)
  const mjModel* m = world.model();
  const Eigen::Vector3d midpoint = head.ToHead(world.HeadCentre());
  for (int side = 0; side < 2; ++side) {
    const int camera = world.eye_camera_id(side);
    const int body = m->cam_bodyid[camera];
    const Eigen::Vector3d centre = head.ToHead(Eigen::Map<const Eigen::Vector3d>(world.data()->xpos + 3 * body));
    const Eigen::Vector3d lens = head.ToHead(Eigen::Map<const Eigen::Vector3d>(world.data()->cam_xpos + 3 * camera));
    EyePlacement& e = side == 0 ? g.left_eye : g.right_eye;
    e.centre_m = {centre.x() - midpoint.x(), centre.y() - midpoint.y(), centre.z() - midpoint.z()};
    e.camera_offset_m = (lens - centre).norm();
  }
  return g;
}

Rig::~Rig() = default;

std::unique_ptr<Rig> AssembleRig(const RigSpec& spec) {
  auto rig = std::make_unique<Rig>();
  const RunConfig& config = spec.config;
  rig->config = config;
  rig->commands_from = spec.scenario->servo_script.empty() ? CommandsFrom::kModelTower : CommandsFrom::kServoScript;
  rig->calibration = ServoCalibration::LoadFile(config.servo_config);
  Mark(spec, "servo_calibration");
  rig->world = BuildWorld(spec);
  Mark(spec, "model_load");
  MujocoWorld& world = rig->world->world();
  std::unique_ptr<GlContext> gl = spec.make_gl                    ? spec.make_gl(world.model())
                                  : config.gl == GlPlatform::kEgl ? MakeEglContext()
                                                                  : MakeOsMesaContext();
  Mark(spec, "gl_context");
  rig->renderer = std::make_unique<OffscreenRenderer>(world.model(), config.render, std::move(gl));
  Mark(spec, "renderer");

  // perception sees through the model's eye cameras (or a real camera: its own face detector)
  // and hears through its microphones
  rig->head = ResolveHeadSensors(world, config.render);
  PerceptionConfig perception_config = LoadPerceptionConfig(config.perception_config);
  if (!spec.camera.empty()) perception_config = ForCameraImages(std::move(perception_config));
  rig->perception =
      std::make_unique<Perception>(perception_config, rig->head, PerceptionExecution{config.parallel_eyes});
  Mark(spec, "perception");

  rig->tower = ModelTower::FromFiles(config.behavior_config, config.emotion_config);
  Mark(spec, "model_tower");
  // scripted runs show poses as scripted; the model tower's runs speak
  if (rig->commands_from == CommandsFrom::kModelTower) {
    if (config.speech) {
      rig->speech = std::make_unique<SpeechDirector>(config.speech_config, spec.scenario->duration_s, *rig->tower);
    }
    rig->commands = std::make_unique<TowerCommands>(*rig->tower, rig->speech.get());
  } else {
    rig->commands = std::make_unique<ScriptCommands>(spec.scenario->servo_script, *rig->tower);
  }
  Mark(spec, "speech");

  BuildServoPlant(spec, rig.get());
  Mark(spec, "servo_plant");
  if (spec.camera.empty()) {
    rig->eyes = std::make_unique<RenderedEyes>(world, *rig->renderer);
  } else {
    rig->eyes =
        std::make_unique<CameraEyes>(spec.camera, cv::Size(config.render.eye_width_px, config.render.eye_height_px));
  }
  Mark(spec, "eyes");
  return rig;
}

}  // namespace mexi
