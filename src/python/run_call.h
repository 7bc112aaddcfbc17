#pragma once
// `mexi.run(...)` (docs/python.md): a scenario run as `mexi run SCENARIO --quiet` runs it, into
// the same files (trace.csv, summary.json, state.png, report.html, video.mp4 with record).

#include <cstdint>
#include <optional>
#include <string>

#include "run/run_result.h"

namespace mexi::python {

struct RunCall {
  std::string scenario;  // the scenario file
  std::string out_dir;   // empty: out/<scenario name>
  std::optional<std::uint64_t> seed;
  std::string config;  // a run config file, or empty
  bool record = false;
};

/// Runs it and commits its folder. Takes no Python lock. @throws InputError (bad input),
/// WriteError (an output could not be written), as the CLI's exit codes 2 and 3.
RunResult RunLikeCli(const RunCall& call);

}  // namespace mexi::python
