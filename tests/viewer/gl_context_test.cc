// Headless GL without a link to any GL platform library: OSMesa is loaded only when a context
// is made, GLFW never, and a second platform is refused.

#include "sim/gl_context.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstring>
#include <fstream>
#include <sstream>

namespace mexi {
namespace {

bool Loaded(const std::string& library) {
  std::ifstream maps("/proc/self/maps");
  std::stringstream text;
  text << maps.rdbuf();
  return text.str().find(library) != std::string::npos;
}

TEST(GlContextTest, OsMesaIsLoadedOnDemandAndRendersMujoco) {
  EXPECT_FALSE(Loaded("libOSMesa")) << "libOSMesa is linked: drop it from mexi_sim's DEPS";
  EXPECT_EQ(ClaimedGlPlatform(), "");
  auto gl = MakeOsMesaContext();
  EXPECT_TRUE(Loaded("libOSMesa"));
  EXPECT_FALSE(Loaded("libglfw"));
  EXPECT_FALSE(Loaded("libEGL")) << "EGL would take precedence in glad";
  EXPECT_EQ(gl->backend(), "osmesa");
  EXPECT_EQ(ClaimedGlPlatform(), "osmesa");
  const std::string renderer = CurrentGlRenderer();
  EXPECT_NE(renderer.find("OpenGL"), std::string::npos) << renderer;
  EXPECT_EQ(renderer.find('?'), std::string::npos) << renderer;

  // MuJoCo's glad finds OSMesa's functions: an off-screen render of a tiny scene
  char err[512] = "";
  const char* xml = R"(<mujoco><visual><global offwidth="64" offheight="48"/><quality offsamples="0"/></visual>
    <worldbody><light pos="0 0 2"/><geom type="sphere" size="0.3" rgba="1 0 0 1"/>
    <camera name="c" pos="0 -1.5 0" xyaxes="1 0 0 0 0 1"/></worldbody></mujoco>)";
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  mj_makeEmptyFileVFS(&vfs, "s.xml", static_cast<int>(std::strlen(xml)));
  std::memcpy(vfs.filedata[0], xml, std::strlen(xml));
  mjModel* m = mj_loadXML("s.xml", &vfs, err, sizeof err);
  ASSERT_NE(m, nullptr) << err;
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
  EXPECT_GT(rgb[centre], 100) << "the red sphere is in the middle";
  EXPECT_LT(rgb[centre + 2], 80);
  mjr_freeContext(&con);
  mjv_freeScene(&scn);
  mj_deleteData(d);
  mj_deleteModel(m);
  mj_deleteVFS(&vfs);

  // a second platform in the same process is refused with a clear message
  try {
    MakeEglContext();
    FAIL() << "EGL accepted in an OSMesa process";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("osmesa"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(Loaded("libEGL"));
}

}  // namespace
}  // namespace mexi
