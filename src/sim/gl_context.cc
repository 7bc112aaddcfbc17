#include "sim/gl_context.h"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

namespace mexi {

namespace {

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() {
    // compatibility profile: MuJoCo 2.2.2 renders with fixed-function GL
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (context_ == nullptr) throw std::runtime_error("OSMesa: cannot create a context");
    MakeCurrent();
  }
  ~OsMesaContext() override { OSMesaDestroyContext(context_); }
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  void MakeCurrent() override {
    // MuJoCo renders into its own framebuffer object; this buffer only makes the context current
    if (!OSMesaMakeCurrent(context_, buffer_, GL_UNSIGNED_BYTE, kSize, kSize)) {
      throw std::runtime_error("OSMesa: cannot make the context current");
    }
  }
  std::string backend() const override { return "osmesa"; }

 private:
  static constexpr int kSize = 16;
  OSMesaContext context_ = nullptr;
  unsigned char buffer_[4 * kSize * kSize] = {};
};

}  // namespace

std::unique_ptr<GlContext> MakeOsMesaContext() { return std::make_unique<OsMesaContext>(); }

std::string CurrentGlRenderer() {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(renderer ? renderer : "?") + ", OpenGL " + (version ? version : "?");
}

}  // namespace mexi
