// The EGL backend in a process of its own: surfaceless Mesa (CPU) or a GPU device. Skips where
// EGL cannot make a context; never loads OSMesa.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "render_check.h"
#include "loaded_libraries.h"
#include "sim/gl_context.h"

namespace mexi {
namespace {

using testing::Loaded;

TEST(EglContextTest, RendersMujocoWithoutOsMesa) {
  std::unique_ptr<GlContext> gl;
  try {
    gl = MakeEglContext();
  } catch (const std::runtime_error& e) {
    GTEST_SKIP() << e.what();
  }
  EXPECT_EQ(gl->platform(), GlPlatform::kEgl);
  const std::string renderer = CurrentGlRenderer();
  EXPECT_NE(renderer.find("OpenGL"), std::string::npos) << renderer;
  std::cout << "EGL renderer: " << renderer << "\n";
  const auto px = testing::RenderRedSphereCentre();
  EXPECT_GT(px[0], 100) << "the red sphere is in the middle";
  EXPECT_LT(px[2], 80);
  EXPECT_FALSE(Loaded("libOSMesa"));
  EXPECT_THROW(MakeOsMesaContext(), std::runtime_error);
}

TEST(EglContextTest, AContextOutlivesAnotherOnTheSameDisplay) {
  // mexi bench holds several rigs: closing one context must not end the display for the rest
  std::unique_ptr<GlContext> first, second;
  try {
    first = MakeEglContext();
    second = MakeEglContext();
  } catch (const std::runtime_error& e) {
    GTEST_SKIP() << e.what();
  }
  first.reset();
  EXPECT_NO_THROW(second->MakeCurrent());
  const auto px = testing::RenderRedSphereCentre();
  EXPECT_GT(px[0], 100) << "the second context still draws";
  second.reset();
  std::unique_ptr<GlContext> third;
  EXPECT_NO_THROW(third = MakeEglContext()) << "the display opens again after the last one closed";
}

}  // namespace
}  // namespace mexi
