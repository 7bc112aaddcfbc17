#pragma once
// The live viewer (`mexi run SCENARIO --viewer`): a GLFW window that shows the head through
// MuJoCo's renderer, the two eye images in the top corners, and a text panel of emotions and
// drives. It only draws and reports keys: the loop owner paces, steps and pauses.
//
// GL: the window's GLX context is the only GL platform of a viewer process (gl_context.h).
// OffscreenRenderer must then render the eyes in that context (SharedGlContext()); Show()
// leaves the framebuffer bindings as it found them, so the renderer's FBO stays bound.

#include <mujoco/mujoco.h>

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "sim/gl_context.h"
#include "viewer/viewer_options.h"

struct GLFWwindow;

namespace mexi {

/// What the keys asked for. Keys: space pause/resume, `.` or `s` one step while paused,
/// `-`/`+` slower/faster (0.125x .. 4x, by factors of 2), `c` next camera, `o` overlays on/off,
/// `q` or Esc quit.
struct ViewerControls {
  bool paused = false;
  bool step_requested = false;  // see Viewer::ConsumeStepRequest
  double speed = 1.0;           // simulated seconds per wall-clock second
  bool overlays = true;         // eye images and panel shown (also a hint to draw percept overlays)
  bool quit = false;
};

class Viewer {
 public:
  /// Opens the window on $DISPLAY and sets up MuJoCo's renderer for `model` (which must
  /// outlive the viewer). @throws std::runtime_error without a display, when GLFW fails, or when
  /// this process already uses another GL platform (OSMesa, EGL).
  Viewer(mjModel* model, const ViewerOptions& options = {});
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  /// Draws one frame: the scene of `data`, `left`/`right` (BGR eye images, any size, may be
  /// empty) and `panel` (one line each), then swaps and polls events. Returns false once the
  /// user quit or closed the window.
  bool Show(const mjData* data, const cv::Mat& left, const cv::Mat& right, const std::vector<std::string>& panel);
  /// Handles window events without drawing (e.g. while the loop waits).
  void PollEvents();
  /// The key handler the GLFW callback uses (GLFW key codes, e.g. GLFW_KEY_Q); tests call it.
  void HandleKey(int key);

  ViewerControls controls() const { return controls_; }
  /// True once per `.`/`s` press while paused; clears the request.
  bool ConsumeStepRequest();
  bool ShouldClose() const;

  /// A non-owning handle on the window's context, for OffscreenRenderer; the renderer must be
  /// destroyed before the viewer.
  std::unique_ptr<GlContext> SharedGlContext();
  /// Re-uploads a texture whose pixels changed in the model (as OffscreenRenderer::UploadTexture).
  void UploadTexture(int texture_id);

  /// The next Show also reads the window back; last_frame() then holds it (BGR, upright).
  void CaptureNextFrame() { capture_next_ = true; }
  const cv::Mat& last_frame() const { return last_frame_; }

  /// The camera shown: -1 for the free camera, else a model camera id.
  int camera_id() const { return camera_id_; }

 private:
  void SelectCamera(int id);
  void DrawImage(const cv::Mat& bgr, int left_px, int top_px, int max_width_px, int window_height_px);
  static void KeyCallback(GLFWwindow* w, int key, int scancode, int action, int mods);
  static void MouseButtonCallback(GLFWwindow* w, int button, int action, int mods);
  static void CursorCallback(GLFWwindow* w, double x, double y);
  static void ScrollCallback(GLFWwindow* w, double dx, double dy);

  mjModel* model_;
  ViewerOptions options_;
  GLFWwindow* window_ = nullptr;
  mjvScene scene_;
  mjrContext context_;
  mjvOption option_;
  mjvCamera camera_;
  int camera_id_ = -1;
  ViewerControls controls_;
  bool capture_next_ = false;
  cv::Mat last_frame_;
  cv::Mat rgb_;  // scratch for drawing and reading pixels
  // mouse state for the free camera
  bool button_left_ = false, button_right_ = false;
  double last_x_ = 0.0, last_y_ = 0.0;
};

}  // namespace mexi
