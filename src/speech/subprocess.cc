#include "speech/subprocess.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>

extern char** environ;

namespace mexi {

bool ToolInPath(const std::string& program) {
  if (program.find('/') != std::string::npos) return access(program.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "/usr/local/bin:/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) dir = ".";
    if (access((dir + "/" + program).c_str(), X_OK) == 0) return true;
  }
  return false;
}

ToolStatus RunTool(const std::vector<std::string>& argv, const std::string& log_path, bool wait) {
  ToolStatus status;
  if (argv.empty()) {
    status.message = "no program given";
    return status;
  }
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string out = log_path.empty() ? "/dev/null" : log_path;
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);

  pid_t pid = -1;
  const int err = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) {
    status.message = argv[0] + ": cannot run (" + std::strerror(err) + ")";
    return status;
  }
  status.started = true;
  status.pid = pid;
  status.message = argv[0];
  if (!wait) {
    status.ok = true;
    return status;
  }
  return WaitTool(status);
}

ToolStatus WaitTool(ToolStatus status) {
  if (!status.started || status.pid <= 0) return status;
  const std::string program = status.message;
  int wstatus = 0;
  while (waitpid(status.pid, &wstatus, 0) < 0) {
    if (errno != EINTR) {
      status.ok = false;
      status.message = program + ": waitpid failed (" + std::strerror(errno) + ")";
      return status;
    }
  }
  if (WIFEXITED(wstatus)) {
    status.exit_code = WEXITSTATUS(wstatus);
  } else if (WIFSIGNALED(wstatus)) {
    status.exit_code = 128 + WTERMSIG(wstatus);
  }
  status.pid = -1;
  status.ok = status.exit_code == 0;
  status.message = status.ok ? "" : program + " exited with status " + std::to_string(status.exit_code);
  return status;
}

}  // namespace mexi
