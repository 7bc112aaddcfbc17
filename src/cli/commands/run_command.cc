// mexi run SCENARIO [--out DIR] [--record] [--seed N] [--config FILE] [--backend ...] [--viewer]

#include <cstdlib>
#include <filesystem>
#include <memory>

#include "cli/commands/command.h"
#include "common/input_error.h"
#include "common/whole_file.h"
#include "outputs/output_folder.h"
#include "reports/junit_xml.h"
#include "rig/run_config.h"
#include "run/run_reports.h"
#include "run/runner.h"
#include "scenario/scenario.h"

namespace mexi::cli {

namespace {
struct RunArgs {
  std::string scenario, config;
  RunOptions options;
  std::uint64_t seed = 0;
  std::string junit;  // JUnit XML file, or ""
  bool quiet = false;
  bool no_speech = false;
  bool serial_eyes = false;
  bool viewer = false;
  ViewerOptions viewer_options;
  double speed = 1.0;
  CLI::Option* seed_opt = nullptr;
};

int RunAndReport(RunArgs& a);
int RunInto(RunArgs& a, const Scenario& scenario, const RunConfig& config, OutputFolder& folder);

int Run(RunArgs& a) {
  try {
    return RunAndReport(a);
  } catch (const WriteError& e) {
    // a full disk: the run says so and ends with its own code (summary.json, if it could be
    // written, says why)
    std::fprintf(stderr, "error: the run could not be completed: %s\n", e.what());
    return kExitIncomplete;
  } catch (const InputError& e) {
    // the CI system still gets its case: an error, with the message the terminal shows
    if (!a.junit.empty()) {
      WriteWholeFile(a.junit, JUnitXml({ReportOfBadInput(a.scenario, e.what())}));
    }
    throw;
  }
}

int RunAndReport(RunArgs& a) {
  if (*a.seed_opt) a.options.seed = a.seed;
  a.options.progress = !a.quiet;
  // a real device lives in real time: the simulation must not run ahead of it, and it speaks
  if (a.options.bus.backend == ServoBackend::kSerial) a.options.realtime = a.options.sound = true;
  const Scenario scenario = LoadScenario(a.scenario);
  RunConfig config = a.config.empty() ? DefaultRunConfig() : LoadRunConfig(a.config);
  if (a.no_speech) config.speech = false;
  if (a.serial_eyes) config.parallel_eyes = false;
  if (a.viewer) {
    // checked before the scene is built: a headless machine gets a clear answer at once
    const char* display = std::getenv("DISPLAY");
    if (display == nullptr || *display == '\0') {
      throw InputError("--viewer", 0, "no X display (DISPLAY is unset): run under X or xvfb-run, or drop --viewer");
    }
    a.options.viewer = a.viewer_options;
    a.options.viewer->speed = a.speed;
  }
  // a second run into the folder is refused here, before anything is built
  OutputFolder folder(RunOutDir(scenario, a.options), RunOutputNames());
  try {
    return RunInto(a, scenario, config, folder);
  } catch (const WriteError& e) {
    throw WriteError(e.code().value(), folder.InFinalTerms(e.what()));  // the folder is swapped in on the way out
  }
}

int RunInto(RunArgs& a, const Scenario& scenario, const RunConfig& config, OutputFolder& folder) {
  const RunResult r = RunScenario(scenario, config, a.options, folder);
  for (const auto* list : {&r.expectations, &r.checks}) {
    for (const auto& e : *list) {
      std::printf("  %s  %-6s %s: %s\n", e.passed ? "ok  " : "FAIL", std::string(Name(e.kind)).c_str(), e.name.c_str(),
                  e.detail.c_str());
    }
  }
  const double simulated_s = r.ticks / config.tick_rate_hz;
  std::printf("%s: %s, %d ticks, %.1f s simulated in %.1f s wall (%.1fx real time); servo bus %s; outputs in %s\n",
              scenario.name.c_str(), r.ended().c_str(), r.ticks, simulated_s, r.wall_s,
              r.wall_s > 0 ? simulated_s / r.wall_s : 0.0, r.bus.Describe().c_str(), r.out_dir.c_str());
  const RunReport report = WriteRunReport(a.scenario, scenario.name, r, folder.staging());
  folder.Commit();
  if (!a.junit.empty()) WriteWholeFile(a.junit, JUnitXml({report}));
  // interrupted: the shell's convention, 128 + the signal
  if (r.stop_signal != 0) return 128 + r.stop_signal;
  return r.passed ? kExitOk : kExitFailed;
}
}  // namespace

Command AddRunCommand(CLI::App& mexi) {
  auto args = std::make_shared<RunArgs>();
  auto* run = mexi.add_subcommand("run", "run a scenario headless and write trace.csv, summary.json, state.png");
  run->add_option("scenario", args->scenario, "scenario file (YAML, docs/scenario-format.md)")->required();
  run->add_option("--out", args->options.out_dir, "output folder (default out/<scenario name>)");
  run->add_flag("--record", args->options.record, "also write video.mp4");
  args->seed_opt = run->add_option("--seed", args->seed, "seed, overriding the scenario's (0..4294967295)")
                       ->check(CLI::Range(std::int64_t{0}, static_cast<std::int64_t>(kMaxSeed)));
  run->add_option("--config", args->config, "run settings (YAML, config/run.yaml)");
  run->add_option("--model", args->options.model_path, "head model (default models/mexi.xml)");
  run->add_option("--data", args->options.data_dir, "folder of the extracted photographs (default data/)");
  run->add_flag("--quiet", args->quiet, "no progress bar");
  run->add_option("--junit", args->junit, "also write the result as JUnit XML (one case per expectation and check)");
  run->add_flag("--no-speech", args->no_speech, "MEXI stays silent (no espeak-ng)");
  run->add_flag(
      "--serial-eyes", args->serial_eyes,
      "perceive both eyes on the loop's thread (same percepts; mexi batch passes it when its jobs fill the cores)");
  run->add_option_function<std::string>(
         "--backend", [args](const std::string& name) { args->options.bus.backend = *ParseServoBackend(name); },
         "servo backend: sim (firmware emulated), serial, mock")
      ->check(CLI::IsMember({"sim", "serial", "mock"}));
  run->add_option("--port", args->options.bus.port,
                  "serial device, e.g. /dev/ttyACM0 or a pty from 'mexi firmware --pty'");
  run->add_option("--baud", args->options.bus.baud, "serial baud rate (also the emulated wire's)")
      ->check(CLI::Range(1200, 4000000));
  run->add_option("--max-bus-outage", args->options.bus.max_outage_s,
                  "seconds the servo bus may be down at a stretch before the run fails (default 1)")
      ->check(CLI::Range(0.0, 86400.0));
  run->add_flag("--realtime", args->options.realtime, "pace the loop to the wall clock (implied by --backend serial)");
  run->add_flag("--sound", args->options.sound,
                "play each utterance on the sound card as it starts (aplay; implied by --backend serial)");
  run->add_flag("--viewer", args->viewer,
                "live window (needs an X display): space pause, s step, -/+ speed, c camera, o overlays, q quit");
  run->add_option("--viewer-camera", args->viewer_options.camera, "the viewer's first camera (default three_quarter)");
  run->add_option("--speed", args->speed, "the viewer's starting speed, simulated seconds per wall second")
      ->check(CLI::Range(0.125, 4.0));
  return {run, [args] { return Run(*args); }};
}

}  // namespace mexi::cli
