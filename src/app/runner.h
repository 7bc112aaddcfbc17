#pragma once
// The loop owner (SPEC §1): one periodic loop at the tick rate in simulated time. Each tick:
//   scene script -> world -> off-screen render of both eyes -> (perception, behaviour, emotion)
//   -> servo commands -> servos, physics stepped PWM frame by PWM frame -> trace row.
// Components never read the clock; the wall clock is read here only to report timings.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/expectations.h"
#include "app/run_config.h"
#include "scenario/scenario.h"

namespace mexi {

struct RunOptions {
  std::string out_dir;          // empty: out/<scenario name>
  bool record = false;          // write video.mp4
  std::optional<std::uint64_t> seed;  // overrides the scenario's
  std::string model_path;       // models/mexi.xml
  std::string data_dir;         // photographs extracted by setup
  bool progress = true;         // progress bar when stderr is a terminal
};

struct StageTimes {
  double render_ms = 0, physics_ms = 0, control_ms = 0, record_ms = 0;  // per tick, mean
};

struct RunResult {
  std::string out_dir;
  int ticks = 0;
  double wall_s = 0;
  StageTimes stage;
  std::vector<ExpectationResult> expectations;
  bool passed = true;           // every expectation held
  int video_frames = 0;
  std::string gl_renderer;
  int mujoco_warnings = 0;
};

/// Runs a scenario headless and writes trace.csv, summary.json, state.png (and video.mp4).
/// @throws InputError on bad input (exit 2 at the CLI).
RunResult RunScenario(const Scenario& scenario, const RunConfig& config, const RunOptions& options);

/// The project root (models/, config/, data/): $MEXI_ROOT, else the source tree it was built from.
std::string ProjectRoot();

}  // namespace mexi
