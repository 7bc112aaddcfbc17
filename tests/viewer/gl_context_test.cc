// Headless GL without a link to any GL platform library: OSMesa is loaded only when a context
// is made, GLFW never, and a second platform is refused.

#include "sim/gl_context.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "loaded_libraries.h"
#include "render_check.h"

namespace mexi {
namespace {

using testing::Loaded;

TEST(GlContextTest, OsMesaIsLoadedOnDemandAndRendersMujoco) {
  EXPECT_FALSE(Loaded("libOSMesa")) << "libOSMesa is linked: drop it from mexi_sim's DEPS";
  EXPECT_EQ(ClaimedGlPlatform(), std::nullopt);
  auto gl = MakeOsMesaContext();
  EXPECT_TRUE(Loaded("libOSMesa"));
  EXPECT_FALSE(Loaded("libglfw"));
  EXPECT_FALSE(Loaded("libEGL")) << "EGL would take precedence in glad";
  EXPECT_EQ(gl->platform(), GlPlatform::kOsMesa);
  EXPECT_EQ(ClaimedGlPlatform(), GlPlatform::kOsMesa);
  const std::string renderer = CurrentGlRenderer();
  EXPECT_NE(renderer.find("OpenGL"), std::string::npos) << renderer;
  EXPECT_EQ(renderer.find('?'), std::string::npos) << renderer;

  // MuJoCo's glad finds OSMesa's functions: an off-screen render of a red sphere
  const auto px = testing::RenderRedSphereCentre();
  EXPECT_GT(px[0], 100) << "the red sphere is in the middle";
  EXPECT_LT(px[2], 80);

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
