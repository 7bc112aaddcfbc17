#pragma once
// Renders a red sphere with MuJoCo in the current GL context and returns the centre pixel (RGB):
// proof that glad found the platform's functions.

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <array>
#include <cstring>
#include <vector>

namespace mexi::testing {

inline std::array<int, 3> RenderRedSphereCentre() {
  char err[512] = "";
  const char* xml = R"(<mujoco><visual><global offwidth="64" offheight="48"/><quality offsamples="0"/></visual>
    <worldbody><light pos="0 0 2"/><geom type="sphere" size="0.3" rgba="1 0 0 1"/>
    <camera name="c" pos="0 -1.5 0" xyaxes="1 0 0 0 0 1"/></worldbody></mujoco>)";
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  mj_makeEmptyFileVFS(&vfs, "s.xml", static_cast<int>(std::strlen(xml)));
  std::memcpy(vfs.filedata[0], xml, std::strlen(xml));
  mjModel* m = mj_loadXML("s.xml", &vfs, err, sizeof err);
  mj_deleteVFS(&vfs);
  if (m == nullptr) {
    ADD_FAILURE() << err;
    return {-1, -1, -1};
  }
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  mjvScene scn;
  mjrContext con;
  mjvOption opt;
  mjvCamera cam;
  mjv_defaultScene(&scn);
  mjr_defaultContext(&con);
  mjv_defaultOption(&opt);
  mjv_defaultCamera(&cam);
  mjv_makeScene(m, &scn, 100);
  mjr_makeContext(m, &con, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &con);
  cam.type = mjCAMERA_FIXED;
  cam.fixedcamid = 0;
  mjv_updateScene(m, d, &opt, nullptr, &cam, mjCAT_ALL, &scn);
  const mjrRect rect{0, 0, 64, 48};
  mjr_render(rect, &scn, &con);
  std::vector<unsigned char> rgb(64 * 48 * 3);
  mjr_readPixels(rgb.data(), nullptr, rect, &con);
  const std::size_t centre = (24 * 64 + 32) * 3;
  const std::array<int, 3> px = {rgb[centre], rgb[centre + 1], rgb[centre + 2]};
  mjr_freeContext(&con);
  mjv_freeScene(&scn);
  mj_deleteData(d);
  mj_deleteModel(m);
  return px;
}

}  // namespace mexi::testing
