#pragma once
// Start-up, from the process's start to the end of its first tick, stage by stage
// (summary.json's `startup_s`, `mexi bench`; docs/performance.md, "Start-up").
//
// The process starts when the kernel says it did: /proc/self/stat's starttime (clock ticks
// since boot, 10 ms steps, rounded down), so that what happens before main counts too
// (exec, mapping and relocating the shared libraries, their static initialisers): the
// "process" stage, up to MarkMainEntry. From main on, steady_clock. The stages are
// consecutive: they add up to the total.

#include <chrono>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace mexi {

/// Marks main's entry (call it first thing in main): the end of the "process" stage.
void MarkMainEntry();

/// The stages of one start-up, in order; seconds.
struct StartupTimes {
  double total_s = 0;
  std::vector<std::pair<std::string, double>> stages;
  /// {"total": .., "stages": {name: seconds, ..}}
  nlohmann::json Json() const;
};

class StartupTimer {
 public:
  using Clock = std::chrono::steady_clock;

  /// The first timer of a process whose main marked its entry starts at the process's start,
  /// with the stages "process" (to main) and "command_line" (main to here); any other starts now.
  static StartupTimer ForThisRun();

  /// The time since the last mark (or the start) is stage `name`'s, less the `within` parts,
  /// which are stages of their own (measured inside it); a repeated name adds up.
  void Mark(std::string_view name, std::initializer_list<std::pair<std::string_view, double>> within = {});
  const StartupTimes& times() const { return times_; }

 private:
  StartupTimer(Clock::time_point start, double before_s) : start_(start), last_(start), before_s_(before_s) {}
  void Add(std::string_view name, double s);

  Clock::time_point start_, last_;
  double before_s_ = 0;  // before start_: the "process" stage
  StartupTimes times_;
};

}  // namespace mexi
