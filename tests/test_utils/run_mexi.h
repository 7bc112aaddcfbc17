#pragma once
// Runs the built `mexi` binary with arguments (stderr folded into the output) and returns its
// exit code and output, for tests of the command line; or starts it in the background, for
// tests that signal it or drive its window.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace mexi::testing {

struct MexiResult {
  int exit_code = -1;  // -1: it did not exit normally (a signal)
  std::string output;
};

/// `env`: NAME=VALUE words put before the command (a test hook, a preloaded library).
inline MexiResult RunMexi(const std::string& args, const std::string& env = "") {
  const std::string cmd = env + (env.empty() ? "" : " ") + std::string(MEXI_BINARY_DIR) + "/mexi " + args + " 2>&1";
  MexiResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 512> buf{};
  while (fgets(buf.data(), buf.size(), p) != nullptr) r.output += buf.data();
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// `mexi` in the background (arguments split at spaces; stdout and stderr to `log_path`; `env`:
/// NAME=VALUE entries added to the environment).
class MexiProcess {
 public:
  MexiProcess(const std::string& args, const std::string& log_path, const std::vector<std::string>& env = {}) {
    std::vector<std::string> words{std::string(MEXI_BINARY_DIR) + "/mexi"};
    std::istringstream in(args);
    for (std::string w; in >> w;) words.push_back(w);
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    std::vector<std::string> env_words = env;
    std::vector<char*> envp;
    for (auto& e : env_words) envp.push_back(e.data());
    for (char** e = environ; *e != nullptr; ++e) envp.push_back(*e);
    envp.push_back(nullptr);
    if (posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), envp.data()) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
  }
  ~MexiProcess() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  MexiProcess(const MexiProcess&) = delete;
  MexiProcess& operator=(const MexiProcess&) = delete;

  bool started() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }
  void Signal(int signo) const { kill(pid_, signo); }
  /// True while it runs.
  bool Running() {
    if (pid_ <= 0) return false;
    int status = 0;
    const pid_t r = waitpid(pid_, &status, WNOHANG);
    if (r == 0) return true;
    Reap(status);
    return false;
  }
  /// Waits for the exit: its exit code, or -signal when a signal killed it.
  int Wait() {
    if (pid_ > 0) {
      int status = 0;
      waitpid(pid_, &status, 0);
      Reap(status);
    }
    return exit_code_;
  }

 private:
  void Reap(int status) {
    exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? -WTERMSIG(status) : -1;
    pid_ = -1;
  }
  pid_t pid_ = -1;
  int exit_code_ = -1;
};

}  // namespace mexi::testing
