#pragma once
// Builds a scene from inline scenario YAML into a temporary folder, loads it and (optionally)
// renders it, so that sim tests run the real model, scene builder and renderer.

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>

#include "scenario/scenario.h"
#include "sim/mujoco_world.h"
#include "sim/renderer.h"
#include "sim/scene_builder.h"

namespace mexi::testing {

inline std::string ModelPath() { return std::string(MEXI_SOURCE_DIR) + "/models/mexi.xml"; }

struct SceneFixture {
  explicit SceneFixture(const std::string& scenario_yaml, const std::string& tag) {
    out_dir = (std::filesystem::temp_directory_path() / ("mexi_test_" + tag)).string();
    std::filesystem::remove_all(out_dir);
    scenario = ParseScenario(scenario_yaml, tag + ".yaml");
    scene = BuildScene(scenario, {ModelPath(), std::string(MEXI_SOURCE_DIR) + "/data", out_dir});
    world = std::make_unique<MujocoWorld>(LoadModel(scene.xml_path));
    for (std::size_t i = 0; i < scenario.actors.size(); ++i) {
      const auto& a = scenario.actors[i];
      const Eigen::Vector3d p = PositionAt(a, 0.0);
      world->SetMocapPose(world->MocapIndex(scene.actors[i].body), p, std::atan2(-p.y(), -p.x()));
    }
    world->Forward();
  }
  std::string out_dir;
  Scenario scenario;
  BuiltScene scene;
  std::unique_ptr<MujocoWorld> world;
};

}  // namespace mexi::testing
