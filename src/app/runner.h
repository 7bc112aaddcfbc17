#pragma once
// Runs a scenario: the closed loop tick by tick in simulated time, recording the trace, the
// video and the plot, then judging the expectations (SPEC §8). It only wires the parts: the
// assembly (app/assembly.h), the loop (app/loop.h), the observers of each tick, and the
// summary at the end (app/run_summary.h).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/expectations.h"
#include "app/run_config.h"
#include "app/startup_timer.h"
#include "hardware/servo_bus.h"
#include "scenario/scenario.h"
#include "viewer/viewer.h"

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

struct StageTimes {
  // mean milliseconds per tick
  double render_ms = 0, perception_ms = 0, behavior_emotion_ms = 0, speech_ms = 0, firmware_ms = 0, physics_ms = 0,
         record_ms = 0;
};

/// How a run ended. Completed and camera ended are normal ends; the others cut it short.
/// kWriteFailed: an output could not be written (a full disk): exit code 3.
enum class RunEnd : std::uint8_t { kCompleted, kCameraEnded, kViewerClosed, kInterrupted, kError, kWriteFailed };

/// The ticks with the servo bus down (`bus.ok` 0): how many, the longest run of them, and how
/// often the device came back.
struct BusOutages {
  int ticks = 0;       // ticks in the trace
  int down_ticks = 0;  // with bus.ok 0
  int outages = 0;     // runs of such ticks
  double longest_s = 0;
  int reconnects = 0;  // the bus's own count (serial: the device came back)
  double down_share() const { return ticks > 0 ? static_cast<double>(down_ticks) / ticks : 0.0; }
  /// "down 70.4% of ticks (352 of 500), longest outage 14.08 s, 1 outage, 0 reconnects", or
  /// "never down (300 ticks), 0 reconnects"
  std::string Describe() const;
};

struct RunResult {
  std::string out_dir;
  int ticks = 0;
  double wall_s = 0;
  StageTimes stage;
  StartupTimes startup;                         // to the end of the first tick (app/startup_timer.h)
  std::vector<ExpectationResult> expectations;  // the scenario's
  std::vector<ExpectationResult> checks;        // every run's own: no MuJoCo warning, servo limits
  bool passed = true;                           // completed, and every expectation and check held
  int video_frames = 0;
  std::string gl_renderer;
  int mujoco_warnings = 0;  // MuJoCo warnings during this run (each fails it)
  RunEnd end = RunEnd::kCompleted;
  std::string end_detail;  // kInterrupted: the signal's name (SIGINT); kError, kWriteFailed: the message
  int stop_signal = 0;     // the signal that interrupted the run, or 0
  /// As summary.json has it: completed | camera ended | viewer closed | interrupted by SIGINT
  /// | error: <message> | could not be completed: <message>.
  std::string ended() const;
  int viewer_frames = 0;
  std::vector<double> rss_mb;  // resident memory after each simulated minute, and at the end
  double peak_rss_mb = 0;
  BusOutages bus;
};

/// Runs a scenario (headless, or in the live viewer) and writes trace.csv, summary.json, state.png (and video.mp4).
/// @throws InputError on bad input (exit 2 at the CLI).
RunResult RunScenario(const Scenario& scenario, const RunConfig& config, const RunOptions& options);

}  // namespace mexi
