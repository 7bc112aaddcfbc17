#include "sim/gl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdio>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

namespace mexi {

namespace {

std::mutex g_platform_mutex;
std::optional<GlPlatform> g_platform;  // the GL platform this process uses, once claimed

// loads a library once, globally, so that glad's dlopen(NULL) lookup finds its symbols
void* LoadGlobal(const char* soname) {
  void* handle = dlopen(soname, RTLD_NOW | RTLD_GLOBAL);
  if (handle == nullptr) {
    const char* err = dlerror();
    throw std::runtime_error(std::string("cannot load ") + soname + ": " + (err ? err : "unknown error"));
  }
  return handle;
}

template <typename Fn>
Fn Symbol(void* handle, const char* name) {
  void* p = dlsym(handle, name);
  if (p == nullptr) throw std::runtime_error(std::string("GL platform library lacks ") + name);
  return reinterpret_cast<Fn>(p);
}

// the few OSMesa functions, typed from the header's declarations (the library is not linked)
struct OsMesaApi {
  decltype(&OSMesaCreateContextExt) create_context_ext;
  decltype(&OSMesaMakeCurrent) make_current;
  decltype(&OSMesaDestroyContext) destroy_context;
};

const OsMesaApi& OsMesa() {
  static const OsMesaApi api = [] {
    void* lib = LoadGlobal("libOSMesa.so.8");
    return OsMesaApi{Symbol<decltype(&OSMesaCreateContextExt)>(lib, "OSMesaCreateContextExt"),
                     Symbol<decltype(&OSMesaMakeCurrent)>(lib, "OSMesaMakeCurrent"),
                     Symbol<decltype(&OSMesaDestroyContext)>(lib, "OSMesaDestroyContext")};
  }();
  return api;
}

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() {
    // compatibility profile: MuJoCo 2.2.2 renders with fixed-function GL
    context_ = OsMesa().create_context_ext(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (context_ == nullptr) throw std::runtime_error("OSMesa: cannot create a context");
    MakeCurrent();
  }
  ~OsMesaContext() override { OsMesa().destroy_context(context_); }
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  void MakeCurrent() override {
    // MuJoCo renders into its own framebuffer object; this buffer only makes the context current
    if (!OsMesa().make_current(context_, buffer_, GL_UNSIGNED_BYTE, kSize, kSize)) {
      throw std::runtime_error("OSMesa: cannot make the context current");
    }
  }
  GlPlatform platform() const override { return GlPlatform::kOsMesa; }

 private:
  static constexpr int kSize = 16;
  OSMesaContext context_ = nullptr;
  unsigned char buffer_[4 * kSize * kSize] = {};
};

struct EglApi {
  PFNEGLGETPROCADDRESSPROC get_proc_address;
  PFNEGLGETDISPLAYPROC get_display;
  PFNEGLINITIALIZEPROC initialize;
  PFNEGLTERMINATEPROC terminate;
  PFNEGLCHOOSECONFIGPROC choose_config;
  PFNEGLBINDAPIPROC bind_api;
  PFNEGLCREATECONTEXTPROC create_context;
  PFNEGLDESTROYCONTEXTPROC destroy_context;
  PFNEGLMAKECURRENTPROC make_current;
  PFNEGLGETERRORPROC get_error;
  PFNEGLQUERYDEVICESEXTPROC query_devices = nullptr;               // EGL_EXT_device_enumeration
  PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display = nullptr;  // EGL_EXT_platform_base
};

const EglApi& Egl() {
  static const EglApi api = [] {
    void* lib = LoadGlobal("libEGL.so.1");
    EglApi a{Symbol<PFNEGLGETPROCADDRESSPROC>(lib, "eglGetProcAddress"),
             Symbol<PFNEGLGETDISPLAYPROC>(lib, "eglGetDisplay"),
             Symbol<PFNEGLINITIALIZEPROC>(lib, "eglInitialize"),
             Symbol<PFNEGLTERMINATEPROC>(lib, "eglTerminate"),
             Symbol<PFNEGLCHOOSECONFIGPROC>(lib, "eglChooseConfig"),
             Symbol<PFNEGLBINDAPIPROC>(lib, "eglBindAPI"),
             Symbol<PFNEGLCREATECONTEXTPROC>(lib, "eglCreateContext"),
             Symbol<PFNEGLDESTROYCONTEXTPROC>(lib, "eglDestroyContext"),
             Symbol<PFNEGLMAKECURRENTPROC>(lib, "eglMakeCurrent"),
             Symbol<PFNEGLGETERRORPROC>(lib, "eglGetError")};
    a.query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(a.get_proc_address("eglQueryDevicesEXT"));
    a.get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(a.get_proc_address("eglGetPlatformDisplayEXT"));
    return a;
  }();
  return api;
}

std::string EglError(const char* what) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(Egl().get_error()));
  return std::string("EGL: ") + what + " failed (error " + code + ")";
}

class EglContext final : public GlContext {
 public:
  EglContext() {
    const EglApi& egl = Egl();
    display_ = OpenDisplay();
    Users(display_, +1);
    const EGLint config_attribs[] = {EGL_SURFACE_TYPE,
                                     EGL_PBUFFER_BIT,
                                     EGL_RED_SIZE,
                                     8,
                                     EGL_GREEN_SIZE,
                                     8,
                                     EGL_BLUE_SIZE,
                                     8,
                                     EGL_ALPHA_SIZE,
                                     8,
                                     EGL_DEPTH_SIZE,
                                     24,
                                     EGL_STENCIL_SIZE,
                                     8,
                                     EGL_RENDERABLE_TYPE,
                                     EGL_OPENGL_BIT,
                                     EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!egl.choose_config(display_, config_attribs, &config, 1, &count) || count < 1) {
      Close();
      throw std::runtime_error(EglError("eglChooseConfig (RGBA8, depth 24, stencil 8, OpenGL)"));
    }
    // desktop OpenGL, compatibility: MuJoCo 2.2.2 renders with fixed-function GL
    if (!egl.bind_api(EGL_OPENGL_API)) {
      Close();
      throw std::runtime_error(EglError("eglBindAPI(EGL_OPENGL_API)"));
    }
    context_ = egl.create_context(display_, config, EGL_NO_CONTEXT, nullptr);
    if (context_ == EGL_NO_CONTEXT) {
      Close();
      throw std::runtime_error(EglError("eglCreateContext"));
    }
    MakeCurrent();
  }
  ~EglContext() override { Close(); }
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  void MakeCurrent() override {
    // no surface: a pbuffer would make MuJoCo treat it as a window (notes §2.5)
    if (!Egl().make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      throw std::runtime_error(EglError("eglMakeCurrent"));
    }
  }
  GlPlatform platform() const override { return GlPlatform::kEgl; }

 private:
  static EGLDisplay OpenDisplay() {
    const EglApi& egl = Egl();
    // a GPU first (NVIDIA and Mesa drivers offer devices), then Mesa's surfaceless platform
    if (egl.query_devices != nullptr && egl.get_platform_display != nullptr) {
      EGLDeviceEXT devices[8];
      EGLint n = 0;
      if (egl.query_devices(8, devices, &n)) {
        for (EGLint i = 0; i < n; ++i) {
          EGLDisplay d = egl.get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
          if (d != EGL_NO_DISPLAY && egl.initialize(d, nullptr, nullptr)) return d;
        }
      }
    }
    if (egl.get_platform_display != nullptr) {
      EGLDisplay d = egl.get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      if (d != EGL_NO_DISPLAY && egl.initialize(d, nullptr, nullptr)) return d;
    }
    EGLDisplay d = egl.get_display(EGL_DEFAULT_DISPLAY);
    if (d != EGL_NO_DISPLAY && egl.initialize(d, nullptr, nullptr)) return d;
    throw std::runtime_error(EglError("eglInitialize (no GPU device, no surfaceless platform)"));
  }

  void Close() {
    const EglApi& egl = Egl();
    if (context_ != EGL_NO_CONTEXT) {
      egl.make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      egl.destroy_context(display_, context_);
      context_ = EGL_NO_CONTEXT;
    }
    if (display_ != EGL_NO_DISPLAY) {
      // a display is one per process and platform: terminated with its last context, for
      // eglTerminate would end the others' too (mexi bench holds several rigs at once)
      if (Users(display_, -1) == 0) egl.terminate(display_);
      display_ = EGL_NO_DISPLAY;
    }
  }

  // the contexts open on `display` after adding `change`
  static int Users(EGLDisplay display, int change) {
    static std::mutex mutex;
    static std::map<EGLDisplay, int> users;
    const std::lock_guard<std::mutex> lock(mutex);
    return users[display] += change;
  }

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

class WrappedContext final : public GlContext {
 public:
  WrappedContext(GlPlatform platform, std::function<void()> make_current)
      : platform_(platform), make_current_(std::move(make_current)) {}
  void MakeCurrent() override { make_current_(); }
  GlPlatform platform() const override { return platform_; }

 private:
  GlPlatform platform_;
  std::function<void()> make_current_;
};

}  // namespace

void* FindGlFunction(const char* name) {
  void* p = dlsym(RTLD_DEFAULT, name);
  if (p == nullptr && ClaimedGlPlatform() == GlPlatform::kEgl)
    p = reinterpret_cast<void*>(Egl().get_proc_address(name));
  for (const char* lib : {"libGL.so.1", "libOpenGL.so.0"}) {
    if (p != nullptr) break;
    if (void* h = dlopen(lib, RTLD_LAZY | RTLD_NOLOAD)) p = dlsym(h, name);
  }
  return p;
}

std::string_view Name(GlPlatform platform) {
  switch (platform) {
    case GlPlatform::kOsMesa: return "osmesa";
    case GlPlatform::kEgl: return "egl";
    case GlPlatform::kGlx: return "glx";
  }
  return "?";
}

void ClaimGlPlatform(GlPlatform platform) {
  std::lock_guard lock(g_platform_mutex);
  if (g_platform && *g_platform != platform) {
    throw std::runtime_error(
        fmt::format("GL platform '{}' requested, but this process already uses '{}': MuJoCo "
                    "2.2.2 can resolve GL functions of only one platform per process",
                    Name(platform), Name(*g_platform)));
  }
  g_platform = platform;
}

std::optional<GlPlatform> ClaimedGlPlatform() {
  std::lock_guard lock(g_platform_mutex);
  return g_platform;
}

std::unique_ptr<GlContext> MakeOsMesaContext() {
  ClaimGlPlatform(GlPlatform::kOsMesa);
  return std::make_unique<OsMesaContext>();
}

std::unique_ptr<GlContext> MakeEglContext() {
  ClaimGlPlatform(GlPlatform::kEgl);
  return std::make_unique<EglContext>();
}

std::unique_ptr<GlContext> WrapGlContext(GlPlatform platform, std::function<void()> make_current) {
  return std::make_unique<WrappedContext>(platform, std::move(make_current));
}

bool GlFunctions::complete() const {
  return get_string && get_integerv && bind_texture && tex_parameteri && bind_framebuffer && draw_buffer &&
         read_buffer && pixel_storei && tex_image_2d;
}

const GlFunctions& Gl() {
  static const GlFunctions gl = [] {
    GlFunctions f;
    const auto find = [](auto* fn, const char* name) {
      *fn = reinterpret_cast<std::remove_pointer_t<decltype(fn)>>(FindGlFunction(name));
    };
    find(&f.get_string, "glGetString");
    find(&f.get_integerv, "glGetIntegerv");
    find(&f.bind_texture, "glBindTexture");
    find(&f.tex_parameteri, "glTexParameteri");
    find(&f.bind_framebuffer, "glBindFramebuffer");
    find(&f.draw_buffer, "glDrawBuffer");
    find(&f.read_buffer, "glReadBuffer");
    find(&f.pixel_storei, "glPixelStorei");
    find(&f.tex_image_2d, "glTexImage2D");
    return f;
  }();
  return gl;
}

std::string CurrentGlRenderer() {
  const auto get_string = Gl().get_string;
  if (get_string == nullptr) return "?, OpenGL ?";
  const auto* renderer = reinterpret_cast<const char*>(get_string(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(get_string(GL_VERSION));
  return std::string(renderer ? renderer : "?") + ", OpenGL " + (version ? version : "?");
}

}  // namespace mexi
