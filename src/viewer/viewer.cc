#include "viewer/viewer.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace mexi {

namespace {

std::string g_glfw_error;  // the last GLFW error, for exception messages

void OnGlfwError(int code, const char* text) { g_glfw_error = std::to_string(code) + ": " + (text ? text : "?"); }

// the GL functions the viewer calls itself: sim's one table (GLFW loaded libGL, which
// FindGlFunction finds); checked once, when the first window opens
const GlFunctions& FramebufferGl() {
  const GlFunctions& gl = Gl();
  if (!gl.get_integerv || !gl.bind_framebuffer || !gl.draw_buffer || !gl.read_buffer) {
    throw std::runtime_error("viewer: the GL context lacks framebuffer functions");
  }
  return gl;
}

// the framebuffer state of whoever else renders in this context (OffscreenRenderer's FBO)
struct FramebufferState {
  GLint draw_fbo = 0, read_fbo = 0, draw_buffer = GL_BACK, read_buffer = GL_BACK;
  static FramebufferState Save() {
    FramebufferState s;
    const GlFunctions& gl = FramebufferGl();
    gl.get_integerv(GL_DRAW_FRAMEBUFFER_BINDING, &s.draw_fbo);
    gl.get_integerv(GL_READ_FRAMEBUFFER_BINDING, &s.read_fbo);
    gl.get_integerv(GL_DRAW_BUFFER, &s.draw_buffer);
    gl.get_integerv(GL_READ_BUFFER, &s.read_buffer);
    return s;
  }
  void Restore() const {
    const GlFunctions& gl = FramebufferGl();
    gl.bind_framebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw_fbo));
    gl.bind_framebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_fbo));
    gl.draw_buffer(static_cast<GLenum>(draw_buffer));
    gl.read_buffer(static_cast<GLenum>(read_buffer));
  }
};

Viewer* Self(GLFWwindow* w) { return static_cast<Viewer*>(glfwGetWindowUserPointer(w)); }

}  // namespace

Viewer::Viewer(mjModel* model, const ViewerOptions& options) : model_(model), options_(options) {
  if (model == nullptr) throw std::invalid_argument("viewer: no model");
  controls_.speed = std::clamp(options.speed, 0.125, 4.0);
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0') {
    throw std::runtime_error("viewer: no X display (DISPLAY is unset); run under X or xvfb-run, or drop --viewer");
  }
  // GLX from here on: OSMesa or EGL in this process would hand glad the wrong functions
  ClaimGlPlatform(GlPlatform::kGlx);
  glfwSetErrorCallback(&OnGlfwError);
  if (!glfwInit()) throw std::runtime_error("viewer: glfwInit failed (" + g_glfw_error + ")");
  glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
  window_ = glfwCreateWindow(options.width_px, options.height_px, options.title.c_str(), nullptr, nullptr);
  if (window_ == nullptr) {
    glfwTerminate();
    throw std::runtime_error("viewer: cannot open a window (" + g_glfw_error + ")");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(options.vsync ? 1 : 0);

  mjv_defaultScene(&scene_);
  mjv_defaultOption(&option_);
  mjv_defaultCamera(&camera_);
  mjr_defaultContext(&context_);
  mjv_makeScene(model, &scene_, 2000);
  mjr_makeContext(model, &context_, mjFONTSCALE_150);
  if (!context_.windowAvailable) {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    glfwDestroyWindow(window_);
    glfwTerminate();
    throw std::runtime_error("viewer: MuJoCo sees no window framebuffer");
  }
  SelectCamera(options.camera.empty() ? -1 : mj_name2id(model, mjOBJ_CAMERA, options.camera.c_str()));

  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, &Viewer::KeyCallback);
  glfwSetMouseButtonCallback(window_, &Viewer::MouseButtonCallback);
  glfwSetCursorPosCallback(window_, &Viewer::CursorCallback);
  glfwSetScrollCallback(window_, &Viewer::ScrollCallback);
}

Viewer::~Viewer() {
  glfwMakeContextCurrent(window_);
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
  glfwDestroyWindow(window_);
  glfwTerminate();
}

void Viewer::SelectCamera(int id) {
  if (id >= 0 && id < model_->ncam) {
    camera_id_ = id;
    camera_.type = mjCAMERA_FIXED;
    camera_.fixedcamid = id;
  } else {
    camera_id_ = -1;
    mjv_defaultFreeCamera(model_, &camera_);
  }
}

void Viewer::HandleKey(int key) {
  switch (key) {
    case GLFW_KEY_SPACE:
      controls_.paused = !controls_.paused;
      controls_.step_requested = false;
      break;
    case GLFW_KEY_PERIOD:
    case GLFW_KEY_S:
      if (controls_.paused) controls_.step_requested = true;
      break;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT: controls_.speed = std::max(0.125, controls_.speed / 2.0); break;
    case GLFW_KEY_EQUAL:  // '+' is shift + '=' on most layouts
    case GLFW_KEY_KP_ADD: controls_.speed = std::min(4.0, controls_.speed * 2.0); break;
    case GLFW_KEY_C:
      // free camera, then every model camera in turn
      SelectCamera(camera_id_ + 1 < model_->ncam ? camera_id_ + 1 : -1);
      break;
    case GLFW_KEY_O: controls_.overlays = !controls_.overlays; break;
    case GLFW_KEY_Q:
    case GLFW_KEY_ESCAPE: controls_.quit = true; break;
    default: break;
  }
}

bool Viewer::ConsumeStepRequest() {
  const bool step = controls_.step_requested;
  controls_.step_requested = false;
  return step;
}

bool Viewer::ShouldClose() const { return controls_.quit || glfwWindowShouldClose(window_); }

void Viewer::PollEvents() { glfwPollEvents(); }

std::unique_ptr<GlContext> Viewer::SharedGlContext() {
  GLFWwindow* w = window_;
  return WrapGlContext(GlPlatform::kGlx, [w] { glfwMakeContextCurrent(w); });
}

void Viewer::UploadTexture(int texture_id) {
  glfwMakeContextCurrent(window_);
  mjr_uploadTexture(model_, &context_, texture_id);
}

void Viewer::DrawImage(const cv::Mat& bgr, int left_px, int top_px, int max_width_px, int window_height_px) {
  if (bgr.empty() || bgr.type() != CV_8UC3 || max_width_px < 8) return;
  cv::Mat img = bgr;
  if (img.cols > max_width_px) {
    const double f = static_cast<double>(max_width_px) / img.cols;
    cv::resize(bgr, img, cv::Size(), f, f, cv::INTER_AREA);
  }
  // GL wants RGB with rows bottom-up
  cv::cvtColor(img, rgb_, cv::COLOR_BGR2RGB);
  cv::flip(rgb_, rgb_, 0);
  if (!rgb_.isContinuous()) rgb_ = rgb_.clone();
  const mjrRect rect{left_px, window_height_px - top_px - rgb_.rows, rgb_.cols, rgb_.rows};
  mjr_drawPixels(rgb_.data, nullptr, rect, &context_);
}

bool Viewer::Show(const mjData* data, const cv::Mat& left, const cv::Mat& right,
                  const std::vector<std::string>& panel) {
  if (ShouldClose()) return false;
  glfwMakeContextCurrent(window_);
  const FramebufferState saved = FramebufferState::Save();

  mjrRect viewport{0, 0, 0, 0};
  glfwGetFramebufferSize(window_, &viewport.width, &viewport.height);
  mjv_updateScene(model_, const_cast<mjData*>(data), &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  mjr_setBuffer(mjFB_WINDOW, &context_);
  mjr_render(viewport, &scene_, &context_);

  if (controls_.overlays) {
    const int max_w = static_cast<int>(options_.eye_width_fraction * viewport.width);
    DrawImage(left, 0, 0, max_w, viewport.height);
    if (!right.empty()) {
      const int w = std::min(right.cols, max_w);
      DrawImage(right, viewport.width - w, 0, max_w, viewport.height);
    }
    std::string text;
    for (const auto& line : panel) text += (text.empty() ? "" : "\n") + line;
    if (!text.empty()) mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, viewport, text.c_str(), nullptr, &context_);
  }
  // what the keys did, always visible
  const std::string camera = camera_id_ < 0 ? "free" : mj_id2name(model_, mjOBJ_CAMERA, camera_id_);
  char values[160];
  std::snprintf(values, sizeof values, "%.1f s\n%s\n%gx\n%s", data->time, controls_.paused ? "paused" : "running",
                controls_.speed, camera.c_str());
  mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMRIGHT, viewport, "time\nstate\nspeed\ncamera", values, &context_);

  if (capture_next_) {
    rgb_.create(viewport.height, viewport.width, CV_8UC3);
    mjr_readPixels(rgb_.data, nullptr, viewport, &context_);
    cv::flip(rgb_, rgb_, 0);
    cv::cvtColor(rgb_, last_frame_, cv::COLOR_RGB2BGR);
    capture_next_ = false;
  }
  glfwSwapBuffers(window_);
  saved.Restore();
  glfwPollEvents();
  return !ShouldClose();
}

void Viewer::KeyCallback(GLFWwindow* w, int key, int /*scancode*/, int action, int /*mods*/) {
  if (action == GLFW_PRESS || action == GLFW_REPEAT) Self(w)->HandleKey(key);
}

void Viewer::MouseButtonCallback(GLFWwindow* w, int /*button*/, int /*action*/, int /*mods*/) {
  Viewer* v = Self(w);
  v->button_left_ = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  v->button_right_ = glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  glfwGetCursorPos(w, &v->last_x_, &v->last_y_);
}

void Viewer::CursorCallback(GLFWwindow* w, double x, double y) {
  Viewer* v = Self(w);
  const double dx = x - v->last_x_, dy = y - v->last_y_;
  v->last_x_ = x;
  v->last_y_ = y;
  // dragging moves the free camera (a fixed camera cannot move)
  if ((!v->button_left_ && !v->button_right_) || v->camera_id_ >= 0) return;
  int width = 1, height = 1;
  glfwGetWindowSize(w, &width, &height);
  const int action = v->button_right_ ? mjMOUSE_MOVE_V : mjMOUSE_ROTATE_V;
  mjv_moveCamera(v->model_, action, dx / height, dy / height, &v->scene_, &v->camera_);
}

void Viewer::ScrollCallback(GLFWwindow* w, double /*dx*/, double dy) {
  Viewer* v = Self(w);
  if (v->camera_id_ < 0) mjv_moveCamera(v->model_, mjMOUSE_ZOOM, 0, -0.05 * dy, &v->scene_, &v->camera_);
}

}  // namespace mexi
