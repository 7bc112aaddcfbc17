#pragma once
// Bad input (a scenario, a config, a model, a CLI value) is reported with the file,
// the line where there is one, and what is wrong; the CLI turns it into exit code 2.

#include <stdexcept>
#include <string>

namespace mexi {

class InputError : public std::runtime_error {
 public:
  // line is 1-based; 0 means "no line" (e.g. a missing file)
  InputError(std::string file, int line, const std::string& what);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  std::string message_;
};

}  // namespace mexi
