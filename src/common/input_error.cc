#include "common/input_error.h"

#include <fmt/format.h>

namespace mexi {

namespace {
std::string Format(const std::string& file, int line, const std::string& what) {
  if (line > 0) return fmt::format("{}:{}: {}", file, line, what);
  return fmt::format("{}: {}", file, what);
}
}  // namespace

InputError::InputError(std::string file, int line, const std::string& what)
    : std::runtime_error(Format(file, line, what)), file_(std::move(file)), line_(line), message_(what) {}

}  // namespace mexi
