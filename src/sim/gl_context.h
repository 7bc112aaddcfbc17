#pragma once
// A headless OpenGL context for MuJoCo's renderer. OSMesa (software, no display, no GPU) is the
// default; the loader never links libEGL, since glad in libmujoco 2.2.2 would pick EGL over
// OSMesa and fail (notes/mujoco-2.2.2.md §1).

#include <memory>
#include <string>

namespace mexi {

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual void MakeCurrent() = 0;
  virtual std::string backend() const = 0;  // "osmesa"
};

/// One context per process, made current on creation. @throws std::runtime_error.
std::unique_ptr<GlContext> MakeOsMesaContext();

/// The GL_RENDERER and GL_VERSION strings of the current context.
std::string CurrentGlRenderer();

}  // namespace mexi
