#pragma once
// Runs a scenario: the closed loop tick by tick in simulated time, recording the trace, the
// video and the plot, then judging the expectations (SPEC §8). It only wires the parts: the
// assembly (rig/assembly.h), the loop (loop/loop.h), the observers of each tick, and the
// summary at the end (run/run_summary.h).

#include "rig/run_config.h"
#include "run/run_options.h"
#include "run/run_result.h"
#include "scenario/scenario.h"

namespace mexi {

/// Runs a scenario (headless, or in the live viewer) and writes trace.csv, summary.json, state.png (and video.mp4).
/// @throws InputError on bad input (exit 2 at the CLI).
RunResult RunScenario(const Scenario& scenario, const RunConfig& config, const RunOptions& options);

}  // namespace mexi
