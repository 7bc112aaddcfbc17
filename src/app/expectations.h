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
  std::string kind;  // as summary.json names it: event | range | order (a run's checks: physics | limits)
  bool passed = false;
  std::optional<double> time_s;  // events: when it happened
  std::string detail;            // what was found, in words
};

/// The signals the scenario's expectations read.
std::vector<std::string> ExpectationSignals(const Scenario& scenario);

/// @throws InputError (scenario file, the expectation's line) for a signal not among `signals`
/// (the run's TickSignals::names(), which are the trace's columns).
void CheckExpectationSignals(const Scenario& scenario, const std::vector<std::string>& signals);
inline void CheckExpectationSignals(const Scenario& scenario, const Trace& trace) {
  CheckExpectationSignals(scenario, trace.columns());
}

std::vector<ExpectationResult> EvaluateExpectations(const Scenario& scenario, const Trace& trace);

}  // namespace mexi
