#include "run/expectations.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <variant>

#include "common/input_error.h"

namespace mexi {

namespace {

using EventTimes = std::map<std::string, std::optional<double>>;

void RequireSignal(const Scenario& s, const std::vector<std::string>& signals, const Expectation& e,
                   const std::string& name) {
  if (std::find(signals.begin(), signals.end(), name) != signals.end()) return;
  // list close names, so a typo is quick to fix
  std::string similar;
  const auto dot = name.find('.');
  for (const auto& c : signals) {
    if (dot != std::string::npos && c.compare(0, dot + 1, name, 0, dot + 1) == 0 && similar.size() < 300) {
      similar += (similar.empty() ? "" : ", ") + c;
    }
  }
  throw InputError(
      s.file, e.line,
      fmt::format("unknown signal '{}'{}", name, similar.empty() ? "" : " (the trace has: " + similar + ")"));
}

// the signals one expectation reads
std::vector<std::string> SignalsOf(const Expectation& e) {
  if (const EventExpectation* ev = e.event()) {
    std::vector<std::string> names{ev->condition.lhs};
    if (ev->condition.rhs_signal) names.push_back(*ev->condition.rhs_signal);
    return names;
  }
  if (const RangeExpectation* r = e.range()) return {r->signal};
  return {};
}

void EvaluateEvent(const EventExpectation& e, const Trace& trace, EventTimes& event_time, ExpectationResult* r) {
  const auto& t = trace.Column("t");
  const auto& lhs = trace.Column(e.condition.lhs);
  const std::vector<double>* rhs = e.condition.rhs_signal ? &trace.Column(*e.condition.rhs_signal) : nullptr;
  double from = e.within.from_s;
  bool after_known = true;
  if (e.after_event) {
    const auto& at = event_time[*e.after_event];
    after_known = at.has_value();
    if (at) from = std::max(from, *at);
  }
  // the n-th rising edge: false (or the window's start) -> true
  int seen = 0;
  bool previous = false;
  for (std::size_t i = 0; after_known && i < t.size(); ++i) {
    if (t[i] < from || t[i] > e.within.to_s) {
      previous = false;
      continue;
    }
    const bool now = e.condition.Holds(lhs[i], rhs ? (*rhs)[i] : e.condition.rhs_value);
    if (now && !previous && ++seen == e.occurrence) {
      r->time_s = t[i];
      break;
    }
    previous = now;
  }
  r->passed = r->time_s.has_value();
  r->detail = r->passed
                  ? fmt::format("at t = {:.2f} s", *r->time_s)
                  : (!after_known ? fmt::format("not looked for: '{}' never happened", *e.after_event)
                                  : fmt::format("never happened (occurrence {} wanted, {} seen)", e.occurrence, seen));
  event_time[r->name] = r->time_s;
}

void EvaluateOrder(const OrderExpectation& e, EventTimes& event_time, ExpectationResult* r) {
  r->passed = true;
  double last = -1e300;
  for (const auto& name : e.events) {
    const auto& at = event_time[name];
    if (!at) {
      r->passed = false;
      r->detail += fmt::format("{} never happened; ", name);
      continue;
    }
    if (*at <= last) {
      r->passed = false;
      r->detail += fmt::format("{} ({:.2f} s) is not after the previous; ", name, *at);
    }
    last = std::max(last, *at);
  }
  if (r->passed) r->detail = "in order";
}

// the shape of a range: steps no larger than max_step, and the trend with its slack
std::string ShapeProblem(const RangeExpectation& e, const std::vector<double>& t, const std::vector<double>& v,
                         double from, double to) {
  std::optional<std::size_t> first, last, prev;
  double worst_step = 0.0, worst_back = 0.0;
  std::optional<double> step_at, back_at;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < from || t[i] > to || std::isnan(v[i])) continue;
    if (!first) first = i;
    last = i;
    if (prev) {
      const double step = v[i] - v[*prev];
      if (std::abs(step) > e.max_step && std::abs(step) > worst_step) {
        worst_step = std::abs(step);
        step_at = t[i];
      }
      const double back = e.trend == RangeExpectation::Trend::kRising ? -step : step;
      if (e.trend != RangeExpectation::Trend::kNone && back > e.slack && back > worst_back) {
        worst_back = back;
        back_at = t[i];
      }
    }
    prev = i;
  }
  if (!first) return "";
  std::string problem;
  if (step_at)
    problem += fmt::format("; a step of {:.4g} at t = {:.2f} s (max_step {:.4g})", worst_step, *step_at, e.max_step);
  if (back_at)
    problem += fmt::format("; steps back by {:.4g} at t = {:.2f} s (slack {:.4g})", worst_back, *back_at, e.slack);
  if (e.trend != RangeExpectation::Trend::kNone) {
    const double change = (v[*last] - v[*first]) * (e.trend == RangeExpectation::Trend::kRising ? 1.0 : -1.0);
    if (!(change > e.min_change)) {
      problem += fmt::format("; net change {:.4g} in the trend's direction (wanted > {:.4g})", change, e.min_change);
    }
  }
  return problem;
}

void EvaluateRange(const RangeExpectation& e, const Trace& trace, EventTimes& event_time, ExpectationResult* r) {
  const auto& t = trace.Column("t");
  const auto& v = trace.Column(e.signal);
  double from = e.within.from_s, to = e.within.to_s;
  for (const auto* ev : {&e.from_event, &e.to_event}) {
    if (!*ev) continue;
    const auto& at = event_time[**ev];
    if (!at) {
      r->passed = false;
      r->detail = fmt::format("not looked at: '{}' never happened", **ev);
      return;
    }
    (ev == &e.from_event ? from : to) = *at;
  }
  double lo = 1e300, hi = -1e300;
  std::optional<double> first_bad;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < from || t[i] > to || std::isnan(v[i])) continue;
    lo = std::min(lo, v[i]);
    hi = std::max(hi, v[i]);
    if (!first_bad && (v[i] < e.min || v[i] > e.max)) first_bad = t[i];
  }
  const std::string shape = ShapeProblem(e, t, v, from, to);
  r->passed = !first_bad && lo <= hi && shape.empty();
  r->detail = lo > hi ? "no samples in the window"
                      : fmt::format("values in [{:.4g}, {:.4g}]{}{}", lo, hi,
                                    first_bad ? fmt::format(", first outside at t = {:.2f} s", *first_bad) : "", shape);
}

}  // namespace

std::vector<std::string> ExpectationSignals(const Scenario& s) {
  std::vector<std::string> names;
  for (const auto& e : s.expectations) {
    for (auto& n : SignalsOf(e)) names.push_back(std::move(n));
  }
  return names;
}

void CheckExpectationSignals(const Scenario& s, const std::vector<std::string>& signals) {
  for (const auto& e : s.expectations) {
    for (const auto& n : SignalsOf(e)) RequireSignal(s, signals, e, n);
  }
}

std::string_view Name(VerdictKind kind) {
  switch (kind) {
    case VerdictKind::kEvent: return "event";
    case VerdictKind::kRange: return "range";
    case VerdictKind::kOrder: return "order";
    case VerdictKind::kPhysics: return "physics";
    case VerdictKind::kLimits: return "limits";
    case VerdictKind::kBus: return "bus";
  }
  return "?";
}

std::vector<ExpectationResult> EvaluateExpectations(const Scenario& s, const Trace& trace) {
  std::vector<ExpectationResult> results;
  EventTimes event_time;
  for (const auto& e : s.expectations) {
    ExpectationResult r;
    r.name = e.name;
    std::visit(
        [&](const auto& check) {
          using T = std::decay_t<decltype(check)>;
          if constexpr (std::is_same_v<T, EventExpectation>) {
            r.kind = VerdictKind::kEvent;
            EvaluateEvent(check, trace, event_time, &r);
          }
          if constexpr (std::is_same_v<T, RangeExpectation>) {
            r.kind = VerdictKind::kRange;
            EvaluateRange(check, trace, event_time, &r);
          }
          if constexpr (std::is_same_v<T, OrderExpectation>) {
            r.kind = VerdictKind::kOrder;
            EvaluateOrder(check, event_time, &r);
          }
        },
        e.check);
    results.push_back(std::move(r));
  }
  return results;
}

}  // namespace mexi
