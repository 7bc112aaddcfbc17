#pragma once
// The assembly of one run (as Drake's DiagramBuilder is kept apart from its Simulator): loads
// the configs, builds the scene and the towers, resolves the head's geometry from the model,
// and chooses the seams' implementations. Nothing here runs a tick; Loop does (loop/loop.h).
//
//   scenario + run config ----> SceneWorld (MuJoCo + actors + sounds)
//                          |--> HeadSensors (eye intrinsics, microphones: from the model)
//                          |--> Perception (its config + the geometry, as values)
//                          |--> ModelTower (+ SpeechDirector)  --> TowerCommands | ScriptCommands
//                          |--> eyes: RenderedEyes | CameraEyes
//                          '--> servo bus: sim -> FirmwarePlant | serial, mock -> ReadBackPlant

#include <array>
#include <functional>
#include <memory>
#include <string>

#include "rig/command_sources.h"
#include "rig/eye_sources.h"
#include "loop/loop.h"
#include "rig/run_config.h"
#include "loop/scene_world.h"
#include "rig/servo_plants.h"
#include "emotion/model_tower.h"
#include "hardware/servo_bus.h"
#include "hardware/servo_calibration.h"
#include "perception/perception.h"
#include "scenario/scenario.h"
#include "sim/renderer.h"

namespace mexi {

class SpeechDirector;
class StartupTimer;

/// What a run is assembled from.
struct RigSpec {
  const Scenario* scenario = nullptr;  // must outlive the rig
  RunConfig config;
  ServoBusOptions bus;
  std::string model_path;  // models/mexi.xml
  std::string data_dir;    // the photographs (data/)
  std::string out_dir;     // scene.xml and its assets are written here
  std::string camera;      // a camera or video file for the eyes; empty: rendered eyes
  GlContextFactory make_gl;
  std::function<void(double t_s)> wait_until;  // real-time runs: the wall clock's owner
  StartupTimer* startup = nullptr;             // marks the assembly's stages, when given
};

/// The head's sensors as the model has them: both eye cameras, the microphone sites in the
/// head frame (+x forward, +y left, +z up).
HeadSensors ResolveHeadSensors(const MujocoWorld& world, const RenderSettings& render);

enum class CommandsFrom { kModelTower, kServoScript };

/// The assembled parts of one run; owns them all. Declared in the order they are built, so
/// that each dies before what it points to.
struct Rig {
  ~Rig();
  RunConfig config;
  CommandsFrom commands_from = CommandsFrom::kModelTower;
  ServoCalibration calibration;
  std::unique_ptr<SceneWorld> world;
  std::unique_ptr<OffscreenRenderer> renderer;
  HeadSensors head;
  std::unique_ptr<Perception> perception;
  std::unique_ptr<ModelTower> tower;
  std::unique_ptr<SpeechDirector> speech;  // null when the run does not speak
  std::unique_ptr<ServoBus> bus;
  std::unique_ptr<EyeSource> eyes;
  std::unique_ptr<CommandSource> commands;
  std::unique_ptr<ServoPlant> plant;
  const LimitCheck* limit_check = nullptr;  // the sim backend's, else null

  double tick_s() const { return 1.0 / config.tick_rate_hz; }
  /// Every part: the loop of a run.
  LoopParts FullLoop() { return {world.get(), eyes.get(), perception.get(), commands.get(), plant.get()}; }
};

/// Builds the scene into spec.out_dir and every part. @throws InputError on bad input.
std::unique_ptr<Rig> AssembleRig(const RigSpec& spec);

}  // namespace mexi
