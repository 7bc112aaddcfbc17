#pragma once
// How `mexi run` (and `mexi live`) asked for a run: where it writes, what it records, which
// backend and eyes it uses. Plain data; RunScenario (run/runner.h) reads it.

#include <cstdint>
#include <optional>
#include <string>

#include "hardware/servo_bus.h"
#include "viewer/viewer_options.h"

namespace mexi {

struct RunOptions {
  std::string out_dir;                  // empty: out/<scenario name>
  bool record = false;                  // write video.mp4
  std::optional<std::uint64_t> seed;    // overrides the scenario's
  std::string model_path;               // empty: models/mexi.xml
  std::string data_dir;                 // empty: data/ (photographs extracted by setup)
  bool progress = true;                 // progress bar when stderr is a terminal
  bool realtime = false;                // pace ticks to the wall clock (hardware backends, viewers)
  ServoBusOptions bus;                  // --backend sim|serial|mock and its settings
  std::string camera;                   // mexi live: frames from a camera or video file replace the rendered eyes
  std::optional<ViewerOptions> viewer;  // --viewer: a live window, paced to the wall clock
  bool sound = false;                   // play each utterance on the sound card as it starts (hardware mode)
};

}  // namespace mexi
