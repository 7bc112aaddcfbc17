#include "run/runner.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>

#include "common/input_error.h"
#include "common/whole_file.h"
#include "loop/loop.h"
#include "loop/wall_clock_pacer.h"
#include "outputs/kill_point.h"
#include "outputs/live_view.h"
#include "outputs/plot.h"
#include "outputs/run_video.h"
#include "outputs/trace_recorder.h"
#include "rig/assembly.h"
#include "run/run_monitors.h"
#include "run/run_summary.h"
#include "run/stop_signals.h"
#include "sim/mujoco_world.h"

namespace mexi {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

// in memory only what the expectations and the plot read; the file gets every column
std::vector<std::string> KeptSignals(const Scenario& scenario) {
  std::vector<std::string> kept = ExpectationSignals(scenario);
  kept.push_back("t");
  kept.push_back("bus.ok");  // the servo bus check
  for (const auto& panel : Figure6Panels()) {
    for (const auto& series : panel.series) kept.push_back(series.column);
  }
  return kept;
}

// the observers of one run, in the order they see each tick; the live viewer, when there is
// one, is the last (its window may end the run)
struct Observers {
  std::unique_ptr<TraceRecorder> trace;
  std::unique_ptr<RunVideo> video;
  std::unique_ptr<MemorySampler> memory;
  std::unique_ptr<ProgressBar> progress;
  std::unique_ptr<SoundCard> sound;
  std::vector<TickObserver*> timed, untimed;  // timed: the run's "record" stage
};

// the files (the trace's, the video) are opened by OpenRecordings, where a failed write ends the
// run with a summary that says why
Observers MakeObservers(const Scenario& scenario, const RunConfig& config, const RunOptions& options, Rig& rig,
                        const TickSignals& signals, const fs::path& out, LiveView* live) {
  Observers o;
  // room for the scenario's ticks, up to two hours' (a longer or open-ended live run grows)
  const auto rows = static_cast<std::size_t>(std::clamp(std::lround(scenario.duration_s * config.tick_rate_hz) + 1, 1L,
                                                        std::lround(7200 * config.tick_rate_hz)));
  o.trace = std::make_unique<TraceRecorder>(signals, KeptSignals(scenario), rows);
  o.timed.push_back(o.trace.get());
  o.memory = std::make_unique<MemorySampler>(static_cast<int>(std::lround(60.0 * config.tick_rate_hz)));
  const int ticks = static_cast<int>(std::lround(scenario.duration_s * config.tick_rate_hz));
  o.progress = std::make_unique<ProgressBar>(
      options.progress && live == nullptr && scenario.duration_s >= config.progress_after_s, ticks, rig.tick_s());
  o.untimed = {o.memory.get(), o.progress.get()};
  if (options.sound && rig.speech) {
    o.sound = std::make_unique<SoundCard>(*rig.speech, out);
    o.untimed.push_back(o.sound.get());
  }
  if (live != nullptr) o.untimed.push_back(live);
  return o;
}

// the trace's file and the video, opened once the run has started. @throws WriteError
void OpenRecordings(const Scenario& scenario, const RunConfig& config, const RunOptions& options, Rig& rig,
                    const TickSignals& signals, const fs::path& out, Observers* o) {
  o->trace->Open((out / "trace.csv").string());
  if (!options.record) return;
  MujocoWorld& world = rig.world->world();
  const int view_camera = world.camera_id(config.video_camera);
  o->video = std::make_unique<RunVideo>((out / "video.mp4").string(), scenario.name, signals, world, *rig.renderer,
                                        view_camera, config.render, config.tick_rate_hz);
  o->timed.push_back(o->video.get());
}

// true when an observer ended the run (the viewer's window closed)
bool AnyEndedRun(const std::vector<TickObserver*>& observers) {
  return std::any_of(observers.begin(), observers.end(), [](const TickObserver* o) { return o->ended_run(); });
}

// the ticks of one run until it completes or something ends it; returns how it ended. The gate
// (the viewer, or the wall clock of a real-time run) holds each tick until it is due
RunEnd RunTicks(Loop& loop, Observers& observers, TickGate* gate, int ticks, Clock::duration* record_time,
                const std::function<void()>& after_first_tick, RunResult* result) {
  for (int k = 0; k < ticks; ++k) {
    if (StopSignals::received() != 0) {
      result->end_detail = StopSignals::received_name();
      result->stop_signal = StopSignals::received();
      return RunEnd::kInterrupted;
    }
    if (gate && !gate->AwaitTick(loop.record(), k * loop.tick_s())) return RunEnd::kViewerClosed;
    // a camera file that ran out ends the run with its last frame
    if (loop.Tick(k) == TickOutcome::kEyesEnded) return RunEnd::kCameraEnded;
    const auto r0 = Clock::now();
    for (TickObserver* o : observers.timed) o->OnTick(loop.record());
    *record_time += Clock::now() - r0;
    result->ticks = k + 1;
    for (TickObserver* o : observers.untimed) o->OnTick(loop.record());
    if (k == 0) after_first_tick();
    KillAfterTick(k);
    if (AnyEndedRun(observers.untimed)) return RunEnd::kViewerClosed;
  }
  return RunEnd::kCompleted;
}

StageTimes MeanStageTimes(const LoopTimes& lt, Clock::duration record_time, int ticks) {
  const double per_tick_ms = 1000.0 / std::max(1, ticks);
  return {lt.render_s * per_tick_ms,
          lt.perception_s * per_tick_ms,
          lt.model_s * per_tick_ms,
          lt.speech_s * per_tick_ms,
          lt.firmware_s * per_tick_ms,
          lt.physics_s * per_tick_ms,
          std::chrono::duration<double>(record_time).count() * per_tick_ms};
}

RigSpec SpecFor(const Scenario& scenario, const RunConfig& config, const RunOptions& options, const fs::path& staging,
                LiveView* live, const WallClockPacer* clock, StartupTimer* startup) {
  RigSpec spec;
  spec.startup = startup;
  spec.scenario = &scenario;
  spec.config = config;
  spec.bus = options.bus;
  spec.model_path = options.model_path.empty() ? ProjectRoot() + "/models/mexi.xml" : options.model_path;
  spec.data_dir = options.data_dir.empty() ? ProjectRoot() + "/data" : options.data_dir;
  spec.out_dir = staging.string();
  spec.camera = options.camera;
  if (live) spec.make_gl = live->GlFactory();
  if (clock) spec.wait_until = [clock](double t_s) { clock->WaitUntil(t_s); };
  return spec;
}

// everything a run writes after its last tick into `out`, its staging folder; called once, also
// when the loop threw
void FinishRun(const Scenario& scenario, const RunOptions& options, const Rig& rig, Observers& observers,
               int planned_ticks, int warnings_before, const fs::path& out, RunResult* result) {
  result->rss_mb = observers.memory->Finish();
  result->peak_rss_mb = PeakResidentMb();
  Trace& trace = observers.trace->trace();
  trace.Close();
  VideoRecorder* video = observers.video ? &observers.video->recorder() : nullptr;
  if (video) result->video_frames = video->frames();
  // a run cut short has a sound track as long as its ticks, not as planned
  const bool whole_length = result->end == RunEnd::kCompleted;
  const double length_s = whole_length ? std::numeric_limits<double>::infinity() : result->ticks * rig.tick_s();
  KillPoint("speech");
  nlohmann::json said = WriteSpeechOutputs(rig.speech.get(), out.string(), video, length_s);
  result->mujoco_warnings = MujocoWarningCount() - warnings_before;
  JudgeRun(scenario, trace, rig, options.bus.max_outage_s, result);
  KillPoint("plot");
  WritePlot(trace, Figure6Panels(),
            fmt::format("MEXI twin - {} (seed {})", scenario.name, options.seed.value_or(scenario.seed)),
            (out / "state.png").string());
  KillPoint("summary");
  WriteSummary({scenario, options, rig, trace, planned_ticks, std::move(said), out}, *result);
}

// An output could not be written: the run ends at once. The outputs already finished stay, the
// trace keeps its whole rows (every tick finished), the unfinished ones are removed, and
// summary.json says why if it can still be written.
void FinishAfterWriteError(const Scenario& scenario, const RunOptions& options, const Rig& rig, Observers& observers,
                           int planned_ticks, const std::string& error, const fs::path& out, RunResult* result) {
  result->end = RunEnd::kWriteFailed;
  result->end_detail = error;  // the command line prints it
  Trace& trace = observers.trace->trace();
  try {
    trace.Close();
  } catch (const WriteError& e) {
    spdlog::error("{}", e.what());
  }
  if (observers.video) observers.video->recorder().Discard();
  std::error_code ec;
  for (const char* temp : {"video.sound.mp4", "speech.wav.part", "state.part.png", "mux.log"})
    fs::remove(out / temp, ec);
  try {
    JudgeRun(scenario, trace, rig, options.bus.max_outage_s, result);
    WriteSummary({scenario, options, rig, trace, planned_ticks, nlohmann::json::array(), out}, *result);
  } catch (const WriteError& e) {
    spdlog::error("{}", e.what());
  }
}

// the signals of the trace, once the model's camera and the expectations' signals are known
// to be there (the last inputs checked before the output folder is touched)
TickSignals CheckedSignals(const Scenario& scenario, const RunConfig& config, const Rig& rig) {
  if (rig.world->world().camera_id(config.video_camera) < 0) {
    throw InputError("run config", 0, fmt::format("no camera '{}' in the model", config.video_camera));
  }
  std::vector<std::string> actor_names;
  for (const auto& a : rig.world->scene().actors) actor_names.push_back(a.name);
  TickSignals signals(actor_names, rig.tower->signal_names());
  CheckExpectationSignals(scenario, signals.names());
  return signals;
}

// the ticks, then the outputs. An error mid-run still saves what was recorded (the summary says
// what went wrong) and is thrown on; a failed write is thrown to the caller at once
void RunThenFinish(const std::function<void()>& run, const std::function<void()>& finish, const OutputFolder& folder,
                   RunResult* result) {
  try {
    run();
  } catch (const WriteError&) {
    throw;
  } catch (const std::exception& e) {
    result->end = RunEnd::kError;
    result->end_detail = folder.InFinalTerms(e.what());
    try {
      finish();
    } catch (const std::exception& nested) {
      spdlog::error("while saving the outputs after an error: {}", nested.what());
    }
    throw;
  }
  finish();
}

}  // namespace

std::string RunOutDir(const Scenario& scenario, const RunOptions& options) {
  return options.out_dir.empty() ? (fs::path("out") / scenario.name).string() : options.out_dir;
}

RunResult RunScenario(const Scenario& scenario, const RunConfig& config, const RunOptions& options) {
  OutputFolder folder(RunOutDir(scenario, options), RunOutputNames());
  RunResult result = RunScenario(scenario, config, options, folder);
  folder.Commit();
  return result;
}

// the one place that wires a run, in the order of its start-up stages (long on purpose: each step
// is a line or two, and the order is what matters)
RunResult RunScenario(const Scenario& scenario, const RunConfig& config, const RunOptions& options,
                      OutputFolder& folder) {
  StartupTimer startup = StartupTimer::ForThisRun();
  RunResult result;
  result.out_dir = folder.dir();
  const fs::path out = folder.staging();
  // Ctrl-C and SIGTERM end the run at the next tick, with every output written
  const StopSignals stop_signals;
  const int warnings_before = MujocoWarningCount();
  // the viewer outlives the rig: the eyes are rendered in its window's context
  std::unique_ptr<LiveView> live;
  if (options.viewer) live = std::make_unique<LiveView>(*options.viewer);
  // real time: the simulated time must not run ahead of the wall clock (the viewer's at its speed)
  WallClockPacer pacer;
  const WallClockPacer* clock = live ? &live->pacer() : options.realtime ? &pacer : nullptr;
  TickGate* gate = live ? static_cast<TickGate*>(live.get()) : options.realtime ? &pacer : nullptr;
  startup.Mark("output_folder");
  // every input (scenario, configs, model, textures, port, camera) is checked before the output
  // folder is touched: the scene is built in its staging folder
  std::unique_ptr<Rig> rig = AssembleRig(SpecFor(scenario, config, options, out, live.get(), clock, &startup));
  result.gl_renderer = rig->renderer->gl_renderer();
  const TickSignals signals = CheckedSignals(scenario, config, *rig);
  KillPoint("assembled");
  // from here on the run's end, however it comes, is swapped into place (outputs/output_folder.h);
  // where it writes until then is said, so that one can watch its trace grow
  folder.Open();
  spdlog::info("writing in {}, which takes the place of {} when the run ends", out.string(), folder.dir());
  Observers observers = MakeObservers(scenario, config, options, *rig, signals, out, live.get());
  if (live) live->Attach(rig->world->world(), signals);

  Loop loop(rig->FullLoop(), rig->tick_s());
  const int ticks = static_cast<int>(std::lround(scenario.duration_s * config.tick_rate_hz));
  // a write that fails ends the run: the summary says why, the message names the final place
  const auto failed_write = [&](const WriteError& e) {
    FinishAfterWriteError(scenario, options, *rig, observers, ticks, folder.InFinalTerms(e.what()), out, &result);
    return WriteError(e.code().value(), result.end_detail);
  };
  try {
    OpenRecordings(scenario, config, options, *rig, signals, out, &observers);
  } catch (const WriteError& e) {
    throw failed_write(e);
  }
  startup.Mark("observers");
  // the wall clock starts with the first tick: the assembly's time must not be made up
  if (clock == &pacer) pacer.Restart(0.0);
  const auto wall_start = Clock::now();
  Clock::duration record_time{};
  const auto after_first_tick = [&] {
    // the first tick pays what is set up at first use (shaders, the first frame's buffers)
    startup.Mark("first_tick");
    result.startup = startup.times();
    KillPoint("first_tick");
  };
  const auto run = [&] {
    result.end = RunTicks(loop, observers, gate, ticks, &record_time, after_first_tick, &result);
  };
  const auto finish = [&] {
    result.wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
    result.stage = MeanStageTimes(loop.times(), record_time, result.ticks);
    if (live) result.viewer_frames = live->frames_shown();
    FinishRun(scenario, options, *rig, observers, ticks, warnings_before, out, &result);
  };
  try {
    RunThenFinish(run, finish, folder, &result);
  } catch (const WriteError& e) {
    throw failed_write(e);
  }
  return result;
}

}  // namespace mexi
