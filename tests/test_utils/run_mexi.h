#pragma once
// Runs the built `mexi` binary with arguments (stderr folded into the output) and returns its
// exit code and output, for tests of the command line.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace mexi::testing {

struct MexiResult {
  int exit_code = -1;  // -1: it did not exit normally (a signal)
  std::string output;
};

inline MexiResult RunMexi(const std::string& args) {
  const std::string cmd = std::string(MEXI_BINARY_DIR) + "/mexi " + args + " 2>&1";
  MexiResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 512> buf{};
  while (fgets(buf.data(), buf.size(), p) != nullptr) r.output += buf.data();
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace mexi::testing
