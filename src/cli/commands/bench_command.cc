// mexi bench [--json] [--seconds S] [--scenario F] [--config F] [--render KEY=VALUE]...
//            [--passes physics,render,full,haar] [--no-haar]:
// the standard scene (the example session's) headless, in passes of one run: physics only;
// rendering and physics only beside the complete loop (the real-time factors and the per-tick
// cost of every stage; the two take turns a simulated second at a time); and the complete loop
// again with OpenCV's Haar detector on every left-eye frame (our perception beside Haar on the
// same frames, in the same pass; Haar is kept out of the complete-loop pass because its 6-15 ms
// a tick evict the loop's caches and inflate the other stages' times). Peak memory; the load
// average before and after (the machine is shared: figures are comparable only within one
// run); the process's start-up to the first pass's first tick, by stage (loop/startup_timer.h).
// The passes are evaluation/bench_passes.h's; docs/performance.md.

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands/command.h"
#include "evaluation/bench_passes.h"
#include "loop/startup_timer.h"

namespace mexi::cli {

namespace {
struct BenchArgs {
  bool json = false;
  bool no_haar = false;
  BenchSpec spec;
};

int Bench(BenchArgs a) {
  StartupTimer startup = StartupTimer::ForThisRun();
  a.spec.haar = !a.no_haar;
  const BenchResults r = RunBench(a.spec, &startup);
  if (a.json) {
    std::printf("%s\n", BenchJson(r).dump(2).c_str());
  } else {
    PrintBench(stdout, r);
  }
  return kExitOk;
}
}  // namespace

Command AddBenchCommand(CLI::App& mexi) {
  auto args = std::make_shared<BenchArgs>();
  auto* c = mexi.add_subcommand("bench", "measure the whole loop and every stage on the standard scene");
  c->add_flag("--json", args->json, "print one JSON object");
  c->add_option("--seconds", args->spec.seconds, "simulated seconds per pass (default 20)")
      ->check(CLI::Range(0.2, 3600.0));
  c->add_option("--scenario", args->spec.scenario, "another scene (default scenarios/example_session.yaml)");
  c->add_option("--config", args->spec.config, "run settings, e.g. another eye resolution");
  c->add_option("--render", args->spec.render,
                "KEY=VALUE: change one render setting for this run (repeatable), e.g. frustum_culling=false");
  c->add_option("--passes", args->spec.passes, "which passes: physics, render, full, haar (default all four)")
      ->delimiter(',');
  c->add_flag("--no-haar", args->no_haar, "skip the Haar pass (long runs)");
  return {c, [args] { return Bench(*args); }};
}

}  // namespace mexi::cli
