// mexi: the command line of the MEXI twin.
//   mexi run SCENARIO [--out DIR] [--record] [--seed N] [--config FILE]
// Exit codes: 0 every expectation held, 1 an expectation failed, 2 bad input.

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>

#include "app/run_config.h"
#include "app/runner.h"
#include "common/input_error.h"
#include "scenario/scenario.h"

namespace {

constexpr int kExitFailed = 1;
constexpr int kExitBadInput = 2;

int Run(const std::string& scenario_path, const std::string& config_path, const mexi::RunOptions& options) {
  const mexi::Scenario scenario = mexi::LoadScenario(scenario_path);
  const mexi::RunConfig config = config_path.empty() ? mexi::DefaultRunConfig() : mexi::LoadRunConfig(config_path);
  const mexi::RunResult r = mexi::RunScenario(scenario, config, options);
  for (const auto& e : r.expectations) {
    std::printf("  %s  %-6s %s: %s\n", e.passed ? "ok  " : "FAIL", e.kind.c_str(), e.name.c_str(), e.detail.c_str());
  }
  std::printf("%s: %d ticks, %.1f s simulated in %.1f s wall (%.1fx real time); outputs in %s\n",
              scenario.name.c_str(), r.ticks, scenario.duration_s, r.wall_s,
              r.wall_s > 0 ? scenario.duration_s / r.wall_s : 0.0, r.out_dir.c_str());
  return r.passed ? 0 : kExitFailed;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"MEXI twin: a physics-simulated digital twin of the MEXI robot head"};
  app.require_subcommand(1);
  spdlog::set_pattern("%^%l%$: %v");

  std::string scenario_path, config_path;
  mexi::RunOptions options;
  std::uint64_t seed = 0;
  bool quiet = false;
  auto* run = app.add_subcommand("run", "run a scenario headless and write trace.csv, summary.json, state.png");
  run->add_option("scenario", scenario_path, "scenario file (YAML, docs/scenario-format.md)")->required();
  run->add_option("--out", options.out_dir, "output folder (default out/<scenario name>)");
  run->add_flag("--record", options.record, "also write video.mp4");
  auto* seed_opt = run->add_option("--seed", seed, "seed, overriding the scenario's");
  run->add_option("--config", config_path, "run settings (YAML, config/run.yaml)");
  run->add_option("--model", options.model_path, "head model (default models/mexi.xml)");
  run->add_option("--data", options.data_dir, "folder of the extracted photographs (default data/)");
  run->add_flag("--quiet", quiet, "no progress bar");
  run->add_option("--backend", options.bus.backend, "servo backend: sim (firmware emulated), serial, mock")
      ->check(CLI::IsMember({"sim", "serial", "mock"}));
  run->add_option("--port", options.bus.port, "serial device, e.g. /dev/ttyACM0 or a pty from 'mexi firmware --pty'");
  run->add_option("--baud", options.bus.baud, "serial baud rate (also the emulated wire's)")->check(CLI::Range(1200, 4000000));
  run->add_flag("--realtime", options.realtime, "pace the loop to the wall clock (implied by --backend serial)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }

  try {
    if (run->parsed()) {
      if (*seed_opt) options.seed = seed;
      options.progress = !quiet;
      // a real device lives in real time: the simulation must not run ahead of it
      if (options.bus.backend == "serial") options.realtime = true;
      return Run(scenario_path, config_path, options);
    }
  } catch (const mexi::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  }
  return 0;
}
