#pragma once
// The end of a run: the verdict (the scenario's expectations and every run's own checks), what
// MEXI said (speech.wav, said/, the video's sound track), the plot and summary.json.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "rig/assembly.h"
#include "outputs/plot.h"
#include "run/run_options.h"
#include "run/run_result.h"
#include "scenario/scenario.h"
#include "outputs/trace.h"
#include "outputs/video_recorder.h"

namespace mexi {

/// The Figure 6 panels of state.png (the paper's figure: face strength, the two weights,
/// FollowFace's gain and influence, the communication drive, joy and Smile's gain).
std::vector<PlotPanel> Figure6Panels();

/// The ticks with the servo bus down (`bus.ok` 0 in the trace) and the bus's reconnects.
BusOutages MeasureBusOutages(const Trace& trace, double tick_s, int reconnects);

/// Judges the run: the expectations on the trace, no MuJoCo warning, the servo limits (when
/// the sim backend checked them), the servo bus (no outage longer than max_outage_s); sets
/// result->expectations, checks, bus and passed.
void JudgeRun(const Scenario& scenario, const Trace& trace, const Rig& rig, double max_outage_s, RunResult* result);

/// speech.wav beside the trace, `length_s` long (the run's: an interrupted run's is shorter
/// than planned), and the video (`video`, or null) with it as its sound track, committed under
/// its final name. Returns the list of utterances for the summary (empty without speech).
/// @throws WriteError when an output cannot be written (a partial one is removed).
nlohmann::json WriteSpeechOutputs(const SpeechDirector* speech, const std::string& out_dir, VideoRecorder* video,
                                  double length_s);

/// Everything summary.json needs that RunResult does not hold.
struct SummaryContext {
  const Scenario& scenario;
  const RunOptions& options;
  const Rig& rig;
  const Trace& trace;
  int planned_ticks = 0;
  nlohmann::json said;
  std::filesystem::path dir;  // where the run writes (its staging folder)
};
/// Writes summary.json into context.dir (through a .part file, flushed, renamed when complete).
/// @throws WriteError.
void WriteSummary(const SummaryContext& context, const RunResult& result);

}  // namespace mexi
