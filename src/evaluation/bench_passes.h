#pragma once
// `mexi bench`'s passes over one scene (docs/performance.md): physics only; rendering and physics
// only beside the complete loop (they take turns a simulated second at a time, so that a load
// that comes and goes weighs on both alike); the complete loop again with OpenCV's Haar detector
// on every left-eye frame. Each pass is a choice of the loop's parts, with its own rig.

#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "loop/loop.h"
#include "loop/startup_timer.h"
#include "rig/run_config.h"

namespace mexi {

/// What `mexi bench` was asked for.
struct BenchSpec {
  std::string scenario;             // empty: scenarios/example_session.yaml
  std::string config;               // empty: the default run config
  std::vector<std::string> render;  // KEY=VALUE overrides of the config's render section
  std::vector<std::string> passes = {"physics", "render", "full", "haar"};
  double seconds = 20.0;  // simulated seconds per pass (at most the scenario's)
  bool haar = true;       // false: no Haar pass even when `passes` names it
};

/// One pass's times.
struct Pass {
  double wall_s = 0;
  double cpu_s = 0;  // process CPU time, Haar's included
  int ticks = 0;
  LoopTimes times;
  // each stage's time in every tick, for medians: a mean of a 10 us stage is at the mercy of
  // the few ticks in which another process took the core
  std::vector<LoopTimes> per_tick;
  double haar_s = 0;  // Haar's time, not in wall_s
  double rtf(double tick_s) const { return wall_s > 0 ? ticks * tick_s / wall_s : 0.0; }
  double ms(double s) const { return ticks ? 1000.0 * s / ticks : 0.0; }
};

// everything one `mexi bench` measured, before it is printed or written as JSON
struct BenchResults {
  std::string scenario, date, renderer;
  std::size_t actors = 0;
  int ticks = 0;
  double tick_s = 0.04;
  double load_before = 0, load_after = 0, peak_rss_mb = 0;
  Pass physics, render, full, beside_haar;
  StartupTimes startup;  // the process's, to the first pass's first tick
  RunConfig config;      // the run settings the passes ran with
};

/// `--render frustum_culling=false`: one render setting changed for this run, so that two
/// settings can be compared on one machine state without editing a config file.
/// @throws InputError for an unknown key or a bad value.
void ApplyRenderOverride(const std::string& kv, RenderSettings* r);
/// The passes as `--passes` names them. @throws InputError for another name.
std::set<std::string> ParsePasses(const std::vector<std::string>& names);
/// Runs the passes. `startup` (or null) is marked up to the first pass's first tick.
/// @throws InputError on bad input (scenario, config, a render key, a pass, no Haar cascade).
BenchResults RunBench(const BenchSpec& spec, StartupTimer* startup);

/// Haar's time over ours on the same frames (0 when either is missing).
double HaarSpeedup(const Pass& p);
/// The complete loop's real-time factor over render-only's (0 when render-only did not run).
double FullOverRender(const BenchResults& r);
nlohmann::json BenchJson(const BenchResults& r);
/// The table `mexi bench` prints.
void PrintBench(std::FILE* out, const BenchResults& r);

}  // namespace mexi
