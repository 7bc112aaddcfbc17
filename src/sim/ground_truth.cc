#include "sim/ground_truth.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace mexi {

double CameraModel::focal_px() const { return 0.5 * height_px / std::tan(0.5 * fovy_rad); }

namespace {

// camera frame of a MuJoCo camera: x right, y up, looking along -z
struct CameraPose {
  Eigen::Vector3d pos;
  Eigen::Matrix3d rot;  // columns: camera axes in world
};

CameraPose PoseOf(const mjData* d, int cam) {
  CameraPose p;
  p.pos = Eigen::Map<const Eigen::Vector3d>(d->cam_xpos + 3 * cam);
  p.rot = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->cam_xmat + 9 * cam);
  return p;
}

// returns false when the point is behind the camera
bool Project(const CameraPose& cam, const CameraModel& model, const Eigen::Vector3d& world, double* u, double* v) {
  const Eigen::Vector3d c = cam.rot.transpose() * (world - cam.pos);
  if (c.z() > -1e-6) return false;
  const double f = model.focal_px();
  *u = 0.5 * model.width_px + f * c.x() / -c.z();
  *v = 0.5 * model.height_px - f * c.y() / -c.z();
  return true;
}

// where one eye sees the actor: its centre, its front face's box, and whether it is in sight
EyeTruth EyeTruthOf(const mjModel* m, const mjData* d, const CameraPose& eye, const CameraModel& camera,
                    const BuiltActor& a, int body, const Eigen::Vector3d& pos, const Eigen::Matrix3d& rot) {
  EyeTruth et;
  double u = 0, v = 0;
  if (!Project(eye, camera, pos, &u, &v)) return et;
  et.u_px = u;
  et.v_px = v;
  // the front face: the actor's local y-z rectangle (width x height)
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  bool all_in_front = true;
  for (int corner = 0; corner < 4; ++corner) {
    const Eigen::Vector3d local(0.0, (corner & 1 ? 0.5 : -0.5) * a.width_m, (corner & 2 ? 0.5 : -0.5) * a.height_m);
    double cu = 0, cv = 0;
    if (!Project(eye, camera, pos + rot * local, &cu, &cv)) {
      all_in_front = false;
      break;
    }
    x0 = std::min(x0, cu);
    x1 = std::max(x1, cu);
    y0 = std::min(y0, cv);
    y1 = std::max(y1, cv);
  }
  if (all_in_front) {
    et.box_x0_px = x0;
    et.box_y0_px = y0;
    et.box_x1_px = x1;
    et.box_y1_px = y1;
  }
  const bool in_image = u >= 0 && u < camera.width_px && v >= 0 && v < camera.height_px;
  if (!in_image) return et;
  // occlusion: the first geom on the ray from the eye to the actor must be the actor's own
  mjtNum from[3] = {eye.pos.x(), eye.pos.y(), eye.pos.z()};
  const Eigen::Vector3d dir_v = pos - eye.pos;
  mjtNum dir[3] = {dir_v.x(), dir_v.y(), dir_v.z()};
  int geom = -1;
  const mjtNum hit = mj_ray(m, d, from, dir, nullptr, 1, -1, &geom);
  et.visible = hit < 0 || hit >= 1.0 || (geom >= 0 && m->geom_bodyid[geom] == body);
  return et;
}

}  // namespace

void ComputeGroundTruth(const MujocoWorld& world, const std::vector<BuiltActor>& actors, const CameraModel& camera,
                        std::vector<ActorTruth>* out) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  out->resize(actors.size());
  const Eigen::Vector3d head = world.HeadCentre();
  // the head's frame: the head body's orientation (x forward, y left, z up)
  const int head_body = mj_name2id(m, mjOBJ_BODY, "head");
  const Eigen::Matrix3d head_rot =
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * head_body);
  const std::array<CameraPose, 2> eyes = {PoseOf(d, world.eye_camera_id(0)), PoseOf(d, world.eye_camera_id(1))};

  for (std::size_t i = 0; i < actors.size(); ++i) {
    const BuiltActor& a = actors[i];
    ActorTruth& t = (*out)[i];
    const int body = mj_name2id(m, mjOBJ_BODY, a.body.c_str());
    const Eigen::Vector3d pos = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body);
    const Eigen::Matrix3d rot = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * body);
    const Eigen::Vector3d rel = head_rot.transpose() * (pos - head);
    t.distance_m = rel.norm();
    t.azimuth_rad = std::atan2(rel.y(), rel.x());
    t.elevation_rad = std::atan2(rel.z(), std::hypot(rel.x(), rel.y()));

    for (int e = 0; e < 2; ++e) t.eye[e] = EyeTruthOf(m, d, eyes[e], camera, a, body, pos, rot);
  }
}

}  // namespace mexi
