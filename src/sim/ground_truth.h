#pragma once
// What the simulator knows: where each actor is in each eye image, whether the eye can see it,
// and how far it is from the head (SPEC §3). Written beside the percepts so that perception
// is measured, not guessed.

#include <array>
#include <vector>

#include "sim/mujoco_world.h"
#include "sim/scene_builder.h"

namespace mexi {

struct EyeTruth {
  bool visible = false;           // centre in the image, in front, not hidden behind another body
  double u_px = 0.0, v_px = 0.0;  // centre in the image (x right, y down)
  // the actor's front face projected into the image (x0, y0, x1, y1), for hit tests
  double box_x0_px = 0.0, box_y0_px = 0.0, box_x1_px = 0.0, box_y1_px = 0.0;
};

struct ActorTruth {
  double distance_m = 0.0;      // from the head centre (between the eyes) to the actor
  double azimuth_rad = 0.0;     // head-relative: > 0 to the head's left
  double elevation_rad = 0.0;   // > 0 up
  std::array<EyeTruth, 2> eye;  // left, right
  bool visible() const { return eye[0].visible || eye[1].visible; }
};

struct CameraModel {
  int width_px = 320, height_px = 240;
  double fovy_rad = 1.0472;
  double focal_px() const;  // pinhole focal length from the vertical field of view
};

/// Computes the truth for every actor at the world's current state (after mj_forward/mj_step).
void ComputeGroundTruth(const MujocoWorld& world, const std::vector<BuiltActor>& actors, const CameraModel& camera,
                        std::vector<ActorTruth>* out);

}  // namespace mexi
