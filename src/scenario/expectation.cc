#include "scenario/expectation.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace mexi {

namespace {
constexpr CompareOp kOps[] = {CompareOp::kGreater, CompareOp::kGreaterEqual, CompareOp::kLess, CompareOp::kLessEqual};
}  // namespace

std::string_view ToString(CompareOp op) {
  switch (op) {
    case CompareOp::kGreater: return ">";
    case CompareOp::kGreaterEqual: return ">=";
    case CompareOp::kLess: return "<";
    case CompareOp::kLessEqual: return "<=";
  }
  return "?";
}

std::optional<CompareOp> ParseCompareOp(std::string_view text) {
  for (CompareOp op : kOps) {
    if (ToString(op) == text) return op;
  }
  return std::nullopt;
}

bool Condition::Holds(double lhs_value, double rhs) const {
  if (std::isnan(lhs_value) || std::isnan(rhs)) return false;
  switch (op) {
    case CompareOp::kGreater: return lhs_value > rhs;
    case CompareOp::kGreaterEqual: return lhs_value >= rhs;
    case CompareOp::kLess: return lhs_value < rhs;
    case CompareOp::kLessEqual: return lhs_value <= rhs;
  }
  return false;
}

std::string_view Expectation::kind() const {
  if (event()) return "event";
  if (range()) return "range";
  return "order";
}

std::optional<Condition> ParseCondition(const std::string& text, std::string* error) {
  std::istringstream in(text);
  Condition c;
  std::string op, rhs, extra;
  if (!(in >> c.lhs >> op >> rhs) || (in >> extra)) {
    *error = "expected '<signal> <op> <signal or number>', e.g. 'emotion.joy >= 0.9'";
    return std::nullopt;
  }
  const std::optional<CompareOp> parsed = ParseCompareOp(op);
  if (!parsed) {
    *error = "operator '" + op + "': expected one of > >= < <=";
    return std::nullopt;
  }
  c.op = *parsed;
  char* end = nullptr;
  const double v = std::strtod(rhs.c_str(), &end);
  if (end != nullptr && *end == '\0' && end != rhs.c_str()) {
    if (!std::isfinite(v)) {
      *error = "'" + rhs + "' is not a finite number";
      return std::nullopt;
    }
    c.rhs_value = v;
  } else {
    c.rhs_signal = rhs;
  }
  return c;
}

}  // namespace mexi
