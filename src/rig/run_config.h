#pragma once
// Settings of a run that are not part of the scenario (config/run.yaml, `--config FILE`).

#include <cstdint>
#include <string>

#include "sim/renderer.h"

namespace mexi {

struct RunConfig {
  double tick_rate_hz = 25.0;                  // the paper's frame rate: perception, behaviour, emotion
  double pwm_frame_s = 0.02;                   // servo PWM frames (50 Hz); physics steps in between
  RenderSettings render;                       // eye and outside-camera sizes, render quality
  std::string video_camera = "three_quarter";  // the model camera that films the head
  double progress_after_s = 3.0;               // show a progress bar on a terminal for longer runs
  // the towers' parameters (relative paths: to the project root)
  std::string servo_config = "config/servos.yaml";
  std::string perception_config = "config/perception.yaml";
  std::string behavior_config = "config/behavior.yaml";
  std::string emotion_config = "config/emotion.yaml";
  std::string speech_config = "config/speech.yaml";
  bool speech = true;         // MEXI speaks (espeak-ng); the mouth moves with the audio
  bool parallel_eyes = true;  // the two eyes' perception on two threads (same percepts)
  // the eyes' GL platform: OSMesa in software (no display, no GPU), or EGL (a GPU device where
  // the driver offers one, else Mesa's surfaceless platform); never GLX, the viewer's
  GlPlatform gl = GlPlatform::kOsMesa;
};

/// The project root (models/, config/, data/): $MEXI_ROOT, else the source tree it was built from.
std::string ProjectRoot();

/// The defaults, with the config paths made absolute under the project root.
RunConfig DefaultRunConfig();

/// Loads a run config; paths in it are relative to the project root. @throws InputError (file, line, what) on bad
/// input.
RunConfig LoadRunConfig(const std::string& path);

}  // namespace mexi
