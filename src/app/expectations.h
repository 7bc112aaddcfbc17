#pragma once
// Evaluates a scenario's expectations on a finished trace (docs/scenario-format.md#expect).

#include <optional>
#include <string>
#include <vector>

#include "app/trace.h"
#include "scenario/scenario.h"

namespace mexi {

struct ExpectationResult {
  std::string name;
  std::string kind;        // event | range | order
  bool passed = false;
  std::optional<double> time_s;  // events: when it happened
  std::string detail;      // what was found, in words
};

/// The trace columns the scenario's expectations read.
std::vector<std::string> ExpectationSignals(const Scenario& scenario);

/// @throws InputError (scenario file, the expectation's line) for a signal the trace lacks.
void CheckExpectationSignals(const Scenario& scenario, const Trace& trace);

std::vector<ExpectationResult> EvaluateExpectations(const Scenario& scenario, const Trace& trace);

}  // namespace mexi
