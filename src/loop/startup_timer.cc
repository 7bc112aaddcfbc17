#include "loop/startup_timer.h"

#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <fstream>
#include <iterator>
#include <sstream>

namespace mexi {

namespace {

struct MainEntry {
  StartupTimer::Clock::time_point t;
  double since_process_start_s = 0;  // exec, shared libraries, static initialisers
};
MainEntry g_main_entry;
std::atomic<bool> g_main_marked{false};
std::atomic<bool> g_main_taken{false};

// seconds since boot at which this process started (/proc/self/stat field 22), or < 0
double ProcessStartSinceBoot_s() {
  std::ifstream in("/proc/self/stat");
  const std::string stat((std::istreambuf_iterator<char>(in)), {});
  // the command name (field 2) may hold spaces and parentheses: count fields after its ')'
  const auto paren = stat.rfind(')');
  if (paren == std::string::npos) return -1;
  std::istringstream fields(stat.substr(paren + 1));
  std::string field;
  for (int i = 3; i <= 22 && fields >> field; ++i) {
    if (i == 22) return std::stod(field) / static_cast<double>(sysconf(_SC_CLK_TCK));
  }
  return -1;
}

}  // namespace

void MarkMainEntry() {
  g_main_entry.t = StartupTimer::Clock::now();
  // starttime counts on the boot clock (CLOCK_BOOTTIME), not on steady_clock's
  timespec boot{};
  clock_gettime(CLOCK_BOOTTIME, &boot);
  const double start_s = ProcessStartSinceBoot_s();
  const double now_s = static_cast<double>(boot.tv_sec) + 1e-9 * static_cast<double>(boot.tv_nsec);
  g_main_entry.since_process_start_s = start_s >= 0 ? std::max(0.0, now_s - start_s) : 0.0;
  g_main_marked = true;
}

nlohmann::json StartupTimes::Json() const {
  nlohmann::json s = nlohmann::json::object();
  for (const auto& [name, seconds] : stages) s[name] = seconds;
  return {{"total", total_s}, {"stages", s}};
}

StartupTimer StartupTimer::ForThisRun() {
  if (!g_main_marked || g_main_taken.exchange(true)) return StartupTimer(Clock::now(), 0.0);
  StartupTimer timer(g_main_entry.t, g_main_entry.since_process_start_s);
  timer.Add("process", g_main_entry.since_process_start_s);
  timer.Mark("command_line");
  return timer;
}

void StartupTimer::Mark(std::string_view name, std::initializer_list<std::pair<std::string_view, double>> within) {
  const Clock::time_point now = Clock::now();
  double s = std::chrono::duration<double>(now - last_).count();
  last_ = now;
  for (const auto& [part, part_s] : within) {
    const double p = std::clamp(part_s, 0.0, s);
    Add(part, p);
    s -= p;
  }
  Add(name, s);
  // measured whole, not summed: the stages' sum can be checked against it
  times_.total_s = before_s_ + std::chrono::duration<double>(now - start_).count();
}

void StartupTimer::Add(std::string_view name, double s) {
  for (auto& [n, seconds] : times_.stages) {
    if (n == name) {
      seconds += s;
      return;
    }
  }
  times_.stages.emplace_back(name, s);
}

}  // namespace mexi
