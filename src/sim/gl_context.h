#pragma once
// An OpenGL context for MuJoCo's renderer. OSMesa (software, no display, no GPU) is the default;
// EGL (surfaceless or a GPU device) is optional; the viewer brings its own GLX window context.
//
// MuJoCo 2.2.2's glad resolves GL functions through dlopen(NULL), trying eglGetProcAddress,
// then OSMesaGetProcAddress, then glXGetProcAddressARB (docs/architecture.md, "GL: one platform
// per process"). One process must therefore hold only one GL platform library: nothing here is
// linked, each backend
// dlopens its library (RTLD_GLOBAL, so glad finds it) when it is first used, and a process that
// claimed one platform refuses the others with a clear error instead of rendering garbage.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace mexi {

/// The GL platforms a process can render through; it holds one of them. GLX is the viewer's
/// (GLFW's window contexts); the eyes render through OSMesa or EGL.
enum class GlPlatform : std::uint8_t { kOsMesa, kEgl, kGlx };
/// "osmesa", "egl", "glx": as the run config and the messages write them.
std::string_view Name(GlPlatform platform);

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual void MakeCurrent() = 0;
  virtual GlPlatform platform() const = 0;
};

/// Software context through libOSMesa.so.8 (loaded at first use); made current on creation.
/// @throws std::runtime_error when OSMesa is missing, or another GL platform is in use.
std::unique_ptr<GlContext> MakeOsMesaContext();

/// Headless context through libEGL.so.1 (loaded at first use): a GPU device when the driver
/// offers EGL_EXT_platform_device, else Mesa's surfaceless platform; no surface
/// (EGL_NO_SURFACE), MuJoCo renders into its own framebuffer. Made current on creation.
/// @throws std::runtime_error when EGL is missing or fails, or another GL platform is in use.
std::unique_ptr<GlContext> MakeEglContext();

/// A non-owning handle on a context owned elsewhere (the viewer's window): MakeCurrent calls
/// `make_current`. Lets OffscreenRenderer share the viewer's context.
std::unique_ptr<GlContext> WrapGlContext(GlPlatform platform, std::function<void()> make_current);

/// Records that this process uses GL platform `platform`.
/// @throws std::runtime_error when another platform was claimed before.
void ClaimGlPlatform(GlPlatform platform);
/// The platform claimed so far, if any.
std::optional<GlPlatform> ClaimedGlPlatform();

/// The GL_RENDERER and GL_VERSION strings of the current context.
std::string CurrentGlRenderer();

/// A GL function of whichever platform this process uses (OSMesa, EGL, or a libGL/libOpenGL
/// already loaded by a window toolkit), for the few GL calls MuJoCo does not make itself;
/// nullptr when none is found.
void* FindGlFunction(const char* name);

/// The few GL functions the project calls itself (MuJoCo makes all the others): the one table
/// the renderer and the viewer share. GL's types spelled out, so that no GL header is needed.
struct GlFunctions {
  const unsigned char* (*get_string)(unsigned name) = nullptr;
  void (*get_integerv)(unsigned pname, int* data) = nullptr;
  void (*bind_texture)(unsigned target, unsigned texture) = nullptr;
  void (*tex_parameteri)(unsigned target, unsigned pname, int param) = nullptr;
  void (*bind_framebuffer)(unsigned target, unsigned framebuffer) = nullptr;
  void (*draw_buffer)(unsigned buffer) = nullptr;
  void (*read_buffer)(unsigned buffer) = nullptr;
  void (*pixel_storei)(unsigned pname, int param) = nullptr;
  void (*tex_image_2d)(unsigned target, int level, int internal_format, int width, int height, int border,
                       unsigned format, unsigned type, const void* pixels) = nullptr;
  /// Whether every function was found.
  bool complete() const;
};

/// The table, looked up through FindGlFunction the first time (a context must be current, and
/// the process's one GL platform claimed); members not found stay null.
const GlFunctions& Gl();

}  // namespace mexi
