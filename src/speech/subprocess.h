#pragma once
// Runs an external tool (ffmpeg, aplay) without a shell: posix_spawnp with an argument vector,
// its output sent to a log file or /dev/null. Errors are returned, never thrown.

#include <string>
#include <vector>

namespace mexi {

/// The outcome of running a tool. `ok` only when it started and exited with status 0.
struct ToolStatus {
  bool ok = false;
  bool started = false;  // false: the program was not found or could not be executed
  int exit_code = -1;    // the tool's exit status (or 128 + signal)
  std::string message;   // what went wrong, for the log
  int pid = -1;          // the child's process id (for RunTool with wait = false)
};

/// Runs argv[0] (looked up in PATH) with argv. stdout and stderr go to `log_path` (empty:
/// /dev/null); stdin is /dev/null. With `wait` it returns when the tool exited; without, as soon
/// as it started (`ok` = started; collect it later with WaitTool).
ToolStatus RunTool(const std::vector<std::string>& argv, const std::string& log_path = "", bool wait = true);

/// Waits for a tool started with wait = false and fills in its exit status.
ToolStatus WaitTool(ToolStatus started);

/// True when `program` is an executable file in PATH.
bool ToolInPath(const std::string& program);

}  // namespace mexi
