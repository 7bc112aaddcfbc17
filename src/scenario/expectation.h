#pragma once
// Expectations on a run's trace (docs/scenario-format.md#expect):
//   event:  the first time a condition becomes true (optionally within a window, after another
//           event, or its n-th occurrence); fails when it never happens
//   range:  a signal stays within [min, max] over a window (absolute, or between two events),
//           optionally with its shape: no tick-to-tick step larger than max_step, and a trend
//           (rising or falling by at least min_change, never stepping back more than slack)
//   order:  named events happened in this order (strictly increasing times)
// Conditions are "<signal> <op> <signal or number>" with op one of > >= < <=.

#include <optional>
#include <string>
#include <vector>

namespace mexi {

struct Condition {
  std::string lhs;                 // a trace column
  std::string op;                  // > >= < <=
  std::optional<std::string> rhs_signal;
  double rhs_value = 0.0;          // used when rhs_signal is unset
};

struct Expectation {
  enum class Kind { kEvent, kRange, kOrder };
  Kind kind = Kind::kEvent;
  std::string name;  // events: referenced by order/after; others: for the report
  int line = 0;
  // event
  Condition condition;
  std::optional<std::string> after_event;  // only look after this event's time
  double within_from_s = 0.0;
  double within_to_s = 1e300;
  int occurrence = 1;                      // the n-th rising edge
  // range
  std::string signal;
  double min = -1e300, max = 1e300;
  std::optional<std::string> from_event, to_event;  // between: [from, to] (both inclusive)
  double max_step = 1e300;                          // |x[k] - x[k-1]| inside the window
  enum class Trend { kNone, kRising, kFalling };
  Trend trend = Trend::kNone;
  double min_change = 0.0;  // trend: net change in its direction, > this
  double slack = 0.0;       // trend: largest single step against it
  // order
  std::vector<std::string> order;
};

/// Parses "<signal> <op> <signal|number>"; returns nullopt with `error` set on bad syntax.
std::optional<Condition> ParseCondition(const std::string& text, std::string* error);

}  // namespace mexi
