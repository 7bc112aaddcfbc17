#pragma once
// Evaluates a scenario's expectations on a finished trace (docs/scenario-format.md#expect).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "outputs/trace.h"
#include "scenario/scenario.h"

namespace mexi {

/// What a verdict is about: one of the scenario's expectations (an event, a range, an order) or
/// one of every run's own checks (no MuJoCo warning, the servo limits, the servo bus).
enum class VerdictKind : std::uint8_t { kEvent, kRange, kOrder, kPhysics, kLimits, kBus };
/// event, range, order, physics, limits, bus: as summary.json writes it.
std::string_view Name(VerdictKind kind);

struct ExpectationResult {
  std::string name;
  VerdictKind kind = VerdictKind::kEvent;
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
