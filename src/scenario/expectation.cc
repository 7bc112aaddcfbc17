#include "scenario/expectation.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace mexi {

std::optional<Condition> ParseCondition(const std::string& text, std::string* error) {
  std::istringstream in(text);
  Condition c;
  std::string rhs, extra;
  if (!(in >> c.lhs >> c.op >> rhs) || (in >> extra)) {
    *error = "expected '<signal> <op> <signal or number>', e.g. 'emotion.joy >= 0.9'";
    return std::nullopt;
  }
  if (c.op != ">" && c.op != ">=" && c.op != "<" && c.op != "<=") {
    *error = "operator '" + c.op + "': expected one of > >= < <=";
    return std::nullopt;
  }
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
