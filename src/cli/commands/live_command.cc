// mexi live --backend serial --port DEV --camera DEV_OR_FILE: hardware mode. The same loop in
// real time on a real camera's frames (both eyes see it; no scene, no ground truth), the
// commands over a real serial line; the same trace, plot and video outputs as `mexi run`.

#include <cstdio>
#include <memory>

#include "cli/commands/command.h"
#include "common/whole_file.h"
#include "outputs/output_folder.h"
#include "rig/run_config.h"
#include "run/runner.h"
#include "scenario/scenario.h"

namespace mexi::cli {

namespace {
struct LiveArgs {
  RunOptions options;
  std::string config;
  double seconds = 3600.0;
  bool no_speech = false;
};

int Live(LiveArgs& a) {
  Scenario scenario;
  scenario.name = "live";
  scenario.file = a.options.camera;
  scenario.duration_s = a.seconds;
  a.options.realtime = true;  // the camera and the servos live in real time
  a.options.sound = true;     // and MEXI speaks through the sound card
  a.options.progress = false;
  RunConfig config = a.config.empty() ? DefaultRunConfig() : LoadRunConfig(a.config);
  if (a.no_speech) config.speech = false;
  // the recording is staged and swapped in whole, as a run's (outputs/output_folder.h)
  OutputFolder folder(RunOutDir(scenario, a.options), RunOutputNames());
  RunResult r;
  try {
    r = RunScenario(scenario, config, a.options, folder);
    folder.Commit();
  } catch (const WriteError& e) {
    std::fprintf(stderr, "error: the run could not be completed: %s\n", folder.InFinalTerms(e.what()).c_str());
    folder.Commit();
    return kExitIncomplete;
  }
  for (const auto& c : r.checks) {
    if (!c.passed)
      std::printf("  FAIL  %-6s %s: %s\n", std::string(Name(c.kind)).c_str(), c.name.c_str(), c.detail.c_str());
  }
  std::printf("live: %s, %d ticks (%.1f s) on %s; servo bus %s; outputs in %s\n", r.ended().c_str(), r.ticks,
              r.ticks / config.tick_rate_hz, a.options.camera.c_str(), r.bus.Describe().c_str(), r.out_dir.c_str());
  // the same rule as mexi run: a robot that lost its controller did not do what it was told
  if (r.stop_signal != 0) return 128 + r.stop_signal;
  return r.passed ? kExitOk : kExitFailed;
}
}  // namespace

Command AddLiveCommand(CLI::App& mexi) {
  auto args = std::make_shared<LiveArgs>();
  args->options.bus.backend = ServoBackend::kSerial;
  auto* c = mexi.add_subcommand("live", "hardware mode: a real camera and a real servo controller, in real time");
  c->add_option("--camera", args->options.camera, "camera device (index or /dev/videoN) or a video file")->required();
  c->add_option_function<std::string>(
       "--backend", [args](const std::string& name) { args->options.bus.backend = *ParseServoBackend(name); },
       "servo backend: serial (default), sim, mock")
      ->check(CLI::IsMember({"sim", "serial", "mock"}));
  c->add_option("--port", args->options.bus.port, "serial device (default /dev/ttyACM0)");
  c->add_option("--baud", args->options.bus.baud, "serial baud rate")->check(CLI::Range(1200, 4000000));
  c->add_option("--seconds", args->seconds, "stop after this long (a video file stops at its end)")
      ->check(CLI::Range(0.04, 86400.0));
  c->add_option("--max-bus-outage", args->options.bus.max_outage_s,
                "seconds the servo bus may be down at a stretch before the run fails (default 1)")
      ->check(CLI::Range(0.0, 86400.0));
  c->add_option("--out", args->options.out_dir, "output folder (default out/live)");
  c->add_flag("--record", args->options.record, "also write video.mp4");
  c->add_option("--config", args->config, "run settings (YAML)");
  c->add_flag("--no-speech", args->no_speech, "MEXI stays silent");
  return {c, [args] { return Live(*args); }};
}

}  // namespace mexi::cli
