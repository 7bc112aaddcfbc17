#pragma once
// The simulated world of one scenario: the head model in MuJoCo, the scenario's actors on their
// keyframed paths and its sound sources. What the loop asks of the simulator at each tick:
// move the actors to t, tell the truth about them (ground truth for the trace) and what the
// head's microphones hear, and step the physics.

#include <memory>
#include <vector>

#include "perception/sound.h"
#include "scenario/scenario.h"
#include "sim/ground_truth.h"
#include "sim/mujoco_world.h"
#include "sim/scene_builder.h"

namespace mexi {

class SceneWorld {
 public:
  /// `scene`: the actors BuildScene placed into the model (scenario order); `eye_camera`: the
  /// eye cameras as the truth projects into them. The scenario must outlive this object.
  SceneWorld(const Scenario& scenario, BuiltScene scene, std::unique_ptr<MujocoWorld> world,
             const CameraModel& eye_camera);

  /// The actors at their pose at t_s (faces turn towards the head unless their path sets a
  /// heading), positions recomputed; time does not advance.
  void MoveTo(double t_s);
  /// The truth about every actor and the sound sources in the head frame, at t_s.
  void Sense(double t_s, std::vector<ActorTruth>* truth, SoundInput* sound) const;

  MujocoWorld& world() { return *world_; }
  const MujocoWorld& world() const { return *world_; }
  const BuiltScene& scene() const { return scene_; }
  const Scenario& scenario() const { return scenario_; }

 private:
  const Scenario& scenario_;
  BuiltScene scene_;
  std::unique_ptr<MujocoWorld> world_;
  CameraModel eye_camera_;
  std::vector<int> mocap_;
  int head_body_ = -1;
};

/// The head body's pose in the world frame: where head-frame geometry is resolved from.
struct HeadPose {
  Eigen::Matrix3d rotation;
  Eigen::Vector3d position_m;
  Eigen::Vector3d ToHead(const Eigen::Vector3d& world_m) const { return rotation.transpose() * (world_m - position_m); }
};
HeadPose HeadPoseOf(const MujocoWorld& world);

}  // namespace mexi
