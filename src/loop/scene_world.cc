#include "loop/scene_world.h"

#include <cmath>

namespace mexi {

HeadPose HeadPoseOf(const MujocoWorld& world) {
  const int head = mj_name2id(world.model(), mjOBJ_BODY, "head");
  const mjData* d = world.data();
  return {Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * head),
          Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * head)};
}

SceneWorld::SceneWorld(const Scenario& scenario, BuiltScene scene, std::unique_ptr<MujocoWorld> world,
                       const CameraModel& eye_camera)
    : scenario_(scenario), scene_(std::move(scene)), world_(std::move(world)), eye_camera_(eye_camera) {
  for (const auto& a : scene_.actors) mocap_.push_back(world_->MocapIndex(a.body));
}

void SceneWorld::MoveTo(double t_s) {
  for (std::size_t i = 0; i < scene_.actors.size(); ++i) {
    const ActorSpec& spec = scenario_.actors[i];
    const Eigen::Vector3d pos = PositionAt(spec, t_s);
    world_->SetMocapPose(mocap_[i], pos, YawAt(spec, t_s).value_or(std::atan2(-pos.y(), -pos.x())));
  }
  world_->Forward();
}

void SceneWorld::Sense(double t_s, std::vector<ActorTruth>* truth, SoundInput* sound) const {
  ComputeGroundTruth(*world_, scene_.actors, eye_camera_, truth);
  const HeadPose head = HeadPoseOf(*world_);
  sound->sources.resize(scenario_.sounds.size());
  for (std::size_t i = 0; i < scenario_.sounds.size(); ++i) {
    const SoundSpec& s = scenario_.sounds[i];
    const Eigen::Vector3d p = head.ToHead(s.pos_m);
    sound->sources[i] = {{p.x(), p.y(), p.z()}, s.loudness, t_s >= s.t_s && t_s < s.t_s + s.duration_s};
  }
}

}  // namespace mexi
