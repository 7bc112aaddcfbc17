#pragma once
// Builds the MJCF of a scenario's scene: the head model included unchanged, plus one mocap
// body per actor, and writes the actors' face textures beside it.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace mexi {

// a face picture is shown at the width of a real face, so that apparent size means distance
inline constexpr double kFaceWidth_m = 0.15;

struct BuiltActor {
  std::string name;
  ActorType type = ActorType::kBall;
  std::string body;      // mocap body name in the model
  double width_m = 0.0;  // across, as seen from the front
  double height_m = 0.0;
  double radius_m = 0.0;  // bounding sphere, for visibility tests
};

struct BuiltScene {
  std::string xml_path;            // the scene file (loadable in mujoco-simulate too)
  std::vector<BuiltActor> actors;  // in scenario order
  double textures_s = 0;           // of the build's time, the face textures' (read, decoded, written)
};

struct SceneBuildOptions {
  std::string head_model_path;  // models/mexi.xml
  std::string data_dir;         // where setup put the photographs (data/faces, data/lfw)
  std::string out_dir;          // scene.xml and assets/ go here
};

/// @throws InputError (scenario file and the actor's line) when a texture does not exist.
BuiltScene BuildScene(const Scenario& scenario, const SceneBuildOptions& options);

/// cv::imdecode of a file's bytes without libpng's own message on stderr for a corrupt file
/// (empty Mat when it does not decode).
cv::Mat DecodeImageQuietly(const std::string& bytes, int flags);

/// Draws one of the project's own faces (deterministic per name) as a BGR image.
cv::Mat DrawFace(const std::string& name);

}  // namespace mexi
