#pragma once
// The end of a run: the verdict (the scenario's expectations and every run's own checks), what
// MEXI said (speech.wav, said/, the video's sound track), the plot and summary.json.

#include <string>

#include <nlohmann/json.hpp>

#include "app/assembly.h"
#include "app/plot.h"
#include "app/runner.h"
#include "app/trace.h"

namespace mexi {

/// The Figure 6 panels of state.png (the paper's figure: face strength, the two weights,
/// FollowFace's gain and influence, the communication drive, joy and Smile's gain).
std::vector<PlotPanel> Figure6Panels();

/// Judges the run: the expectations on the trace, no MuJoCo warning, the servo limits (when
/// the sim backend checked them); sets result->expectations, checks and passed.
void JudgeRun(const Scenario& scenario, const Trace& trace, const LimitCheck* limits, RunResult* result);

/// speech.wav beside the trace, and as the video's sound track when there is a video. Returns
/// the list of utterances for the summary (empty without speech).
nlohmann::json WriteSpeechOutputs(const SpeechDirector* speech, const std::string& out_dir, bool video);

/// Everything summary.json needs that RunResult does not hold.
struct SummaryContext {
  const Scenario& scenario;
  const RunOptions& options;
  const Rig& rig;
  const Trace& trace;
  int planned_ticks = 0;
  nlohmann::json said;
};
/// Writes summary.json (through a .part file, renamed when complete).
void WriteSummary(const SummaryContext& context, const RunResult& result);

}  // namespace mexi
