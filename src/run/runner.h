#pragma once
// Runs a scenario: the closed loop tick by tick in simulated time, recording the trace, the
// video and the plot, then judging the expectations (SPEC §8). It only wires the parts: the
// assembly (rig/assembly.h), the loop (loop/loop.h), the observers of each tick, and the
// summary at the end (run/run_summary.h).

#include <string>

#include "outputs/output_folder.h"
#include "rig/run_config.h"
#include "run/run_options.h"
#include "run/run_result.h"
#include "scenario/scenario.h"

namespace mexi {

/// The run's output folder: options.out_dir, or out/<scenario name>.
std::string RunOutDir(const Scenario& scenario, const RunOptions& options);

/// Runs a scenario (headless, or in the live viewer) and writes trace.csv, summary.json,
/// state.png (and video.mp4, speech.wav) into `folder`'s staging folder; the caller swaps it into
/// place (OutputFolder::Commit) once it has added its own files (report.html). result.out_dir is
/// the folder's final place, and the messages name files there.
/// @throws InputError on bad input (exit 2 at the CLI), WriteError when an output could not be
/// written (exit 3; the outputs written are in the staging folder, the summary says why).
RunResult RunScenario(const Scenario& scenario, const RunConfig& config, const RunOptions& options,
                      OutputFolder& folder);

/// The same into a folder of its own (RunOutDir), swapped into place when the run ends.
RunResult RunScenario(const Scenario& scenario, const RunConfig& config, const RunOptions& options);

}  // namespace mexi
