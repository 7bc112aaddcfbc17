#pragma once
// The twin stepped one tick at a time from Python (`mexi.Twin`, docs/python.md): the same rig
// and loop as `mexi run` (rig/closed_loop.h), and the same per-tick signals as its trace.csv
// (TickSignals), kept for Twin.trace(). No observers: nothing is written but the scene, which
// is built into a temporary folder removed with the twin. Plain C++: module.cc binds it.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "loop/tick_record.h"
#include "rig/closed_loop.h"
#include "rig/run_config.h"
#include "scenario/scenario.h"

namespace mexi::python {

class Twin {
 public:
  /// Loads the scenario and the run config (empty: config/run.yaml's defaults, as `mexi run`)
  /// and assembles the rig. @throws InputError on bad input, as `mexi run` does.
  Twin(const std::string& scenario_path, std::optional<std::uint64_t> seed, const std::string& config_path);
  ~Twin();
  Twin(const Twin&) = delete;
  Twin& operator=(const Twin&) = delete;

  /// Runs the next tick (read, perceive, decide, write: Loop::Tick) and keeps its signals.
  /// Takes no Python lock; the caller releases the GIL around it. @throws std::logic_error
  /// once done().
  void Step();

  bool done() const { return done_; }
  int ticks() const { return ticks_; }            // ticks stepped so far
  int planned_ticks() const { return planned_; }  // the scenario's duration in ticks
  double tick_s() const { return loop_->tick_s(); }
  double t() const { return ticks_ * loop_->tick_s(); }  // simulated seconds so far
  std::uint64_t seed() const { return scenario_.seed; }
  const Scenario& scenario() const { return scenario_; }

  /// The last tick's record (valid until the next Step; empty images before the first).
  const TickRecord& record() const { return loop_->record(); }
  /// The names of the signals, in trace.csv's column order.
  const std::vector<std::string>& signal_names() const { return signals_->names(); }
  /// The last tick's signals (names() order); empty before the first tick.
  std::span<const double> last_signals() const;
  /// Every stepped tick's signals, row after row (ticks() x names().size()).
  const std::vector<double>& rows() const { return rows_; }

 private:
  Scenario scenario_;  // outlives the rig, which points to it
  std::filesystem::path scene_dir_;
  std::unique_ptr<ClosedLoop> loop_;
  std::unique_ptr<TickSignals> signals_;
  std::vector<double> rows_;
  int ticks_ = 0, planned_ = 0;
  bool done_ = false;
};

}  // namespace mexi::python
