#pragma once
// Expectations on a run's trace (docs/scenario-format.md#expect), one type per kind:
//   event:  the first time a condition becomes true (optionally within a window, after another
//           event, or its n-th occurrence); fails when it never happens
//   range:  a signal stays within [min, max] over a window (absolute, or between two events),
//           optionally with its shape: no tick-to-tick step larger than max_step, and a trend
//           (rising or falling by at least min_change, never stepping back more than slack)
//   order:  named events happened in this order (strictly increasing times)
// Conditions are "<signal> <op> <signal or number>" with op one of > >= < <=.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace mexi {

enum class CompareOp : std::uint8_t { kGreater, kGreaterEqual, kLess, kLessEqual };
/// ">", ">=", "<" or "<=".
std::string_view ToString(CompareOp op);
/// The operator of that text; nullopt for another.
std::optional<CompareOp> ParseCompareOp(std::string_view text);

struct Condition {
  std::string lhs;  // a trace column
  CompareOp op = CompareOp::kGreater;
  std::optional<std::string> rhs_signal;
  double rhs_value = 0.0;  // used when rhs_signal is unset

  /// Whether `lhs op rhs` holds; false when either is NaN.
  bool Holds(double lhs_value, double rhs) const;
};

/// [from_s, to_s] of simulated time; the whole run by default.
struct TimeWindow {
  double from_s = 0.0;
  double to_s = 1e300;
  bool Contains(double t_s) const { return t_s >= from_s && t_s <= to_s; }
};

struct EventExpectation {
  Condition condition;
  std::optional<std::string> after_event;  // only look after this event's time
  TimeWindow within;
  int occurrence = 1;  // the n-th rising edge
};

struct RangeExpectation {
  std::string signal;
  double min = -1e300, max = 1e300;
  TimeWindow within;
  std::optional<std::string> from_event, to_event;  // between: [from, to] (both inclusive)
  double max_step = 1e300;                          // |x[k] - x[k-1]| inside the window
  enum class Trend { kNone, kRising, kFalling };
  Trend trend = Trend::kNone;
  double min_change = 0.0;  // trend: net change in its direction, > this
  double slack = 0.0;       // trend: largest single step against it
};

struct OrderExpectation {
  std::vector<std::string> events;  // names of events declared before
};

struct Expectation {
  std::string name;  // events: referenced by order/after; others: for the report
  int line = 0;
  std::variant<EventExpectation, RangeExpectation, OrderExpectation> check;

  /// "event", "range" or "order": the kind as the scenario file and summary.json name it.
  std::string_view kind() const;
  const EventExpectation* event() const { return std::get_if<EventExpectation>(&check); }
  const RangeExpectation* range() const { return std::get_if<RangeExpectation>(&check); }
  const OrderExpectation* order() const { return std::get_if<OrderExpectation>(&check); }
};

/// Parses "<signal> <op> <signal|number>"; returns nullopt with `error` set on bad syntax.
std::optional<Condition> ParseCondition(const std::string& text, std::string* error);

}  // namespace mexi
