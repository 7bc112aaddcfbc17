#pragma once
// The live viewer's settings, apart from the window (viewer.h): what a run's options name
// without pulling GLFW, MuJoCo or OpenCV into their headers.

#include <string>

namespace mexi {

struct ViewerOptions {
  int width_px = 1280;
  int height_px = 800;
  std::string title = "MEXI twin";
  std::string camera = "three_quarter";  // model camera to start with; "" or unknown: free camera
  bool vsync = false;                    // on: Show waits for the display's refresh in glfwSwapBuffers
  bool visible = true;
  double speed = 1.0;                // starting speed (the keys' range: 0.125x .. 4x)
  double eye_width_fraction = 0.25;  // the eye images are scaled down to at most this window width
};

}  // namespace mexi
