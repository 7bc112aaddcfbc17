#include "outputs/kill_point.h"

#include <csignal>
#include <cstdlib>
#include <string>
#include <vector>

namespace mexi {

namespace {

// the k of tick:<k>, or -1
int TickOf(const std::string& point) {
  constexpr std::string_view kPrefix = "tick:";
  if (point.rfind(kPrefix, 0) != 0 || point.size() == kPrefix.size()) return -1;
  int k = 0;
  for (const char c : point.substr(kPrefix.size())) {
    if (c < '0' || c > '9' || k > 100000000) return -1;
    k = 10 * k + (c - '0');
  }
  return k;
}

struct Hook {
  std::string point;
  int tick = -1;
  int signal = 0;
};

// the hooks set in the environment, read once
const std::vector<Hook>& Hooks() {
  static const std::vector<Hook> hooks = [] {
    std::vector<Hook> set;
    for (const auto& [variable, signal] : {std::pair{"MEXI_TEST_KILL_AT", SIGKILL}, {"MEXI_TEST_STOP_AT", SIGSTOP}}) {
      const char* point = std::getenv(variable);
      if (point != nullptr && *point != '\0') set.push_back({point, TickOf(point), signal});
    }
    return set;
  }();
  return hooks;
}

}  // namespace

void KillPoint(std::string_view point) {
  for (const Hook& hook : Hooks()) {
    if (hook.point == point) std::raise(hook.signal);
  }
}

void KillAfterTick(int k) {
  for (const Hook& hook : Hooks()) {
    if (hook.tick == k) std::raise(hook.signal);
  }
}

}  // namespace mexi
