#pragma once
// What a run gives back: how it ended, its verdicts, its timings. Plain data, written into
// summary.json by run/run_summary.h; RunScenario (run/runner.h) fills it.

#include <cstdint>
#include <string>
#include <vector>

#include "loop/startup_timer.h"
#include "run/expectations.h"

namespace mexi {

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
  StartupTimes startup;                         // to the end of the first tick (loop/startup_timer.h)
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

}  // namespace mexi
