#pragma once
// Bad input (a scenario, a config, a model, a CLI value) is reported with the file,
// the line where there is one, and what is wrong; the CLI turns it into exit code 2.
// Every input file is bounded: a regular file of at most a few MB (a device, a FIFO or a
// 50 MB file is refused before anything reads it; docs/reliability.md).

#include <cstddef>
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

// the cap on a scenario, a config (YAML) or a model (MJCF) file: the largest shipped one is
// 12 KB, and yaml-cpp needs about 100 bytes of memory per byte of YAML (docs/reliability.md)
inline constexpr std::size_t kMaxInputFileBytes = 2u << 20;  // 2 MiB

/// Refuses, without opening it, a path that is missing, a directory, or not a regular file
/// (a device such as /dev/urandom, a FIFO, a socket), and a file over max_bytes.
/// @throws InputError(path, 0, what) with one message for each case.
void CheckInputFile(const std::string& path, std::size_t max_bytes = kMaxInputFileBytes);

/// The whole of a file CheckInputFile accepts, read through a descriptor that never blocks
/// and never reads past max_bytes (a file that grows while it is read is refused too).
std::string ReadInputFile(const std::string& path, std::size_t max_bytes = kMaxInputFileBytes);

}  // namespace mexi
