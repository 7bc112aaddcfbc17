#pragma once
// The trace observer: one row per tick record, one column per TickSignals name (SPEC §8).

#include <string>
#include <vector>

#include "loop/tick_observer.h"
#include "loop/tick_record.h"
#include "outputs/trace.h"

namespace mexi {

class TraceRecorder final : public TickObserver {
 public:
  /// Keeps in memory only the columns in `kept` (what the expectations and the plot read), with
  /// room for `rows` ticks; the file comes with Open.
  TraceRecorder(const TickSignals& signals, const std::vector<std::string>& kept, std::size_t rows);
  /// Streams the rows to `path` from now on. @throws WriteError when it cannot be written (the
  /// trace then has no file, and its rows are kept in memory only).
  void Open(const std::string& path) { trace_.OpenFile(path); }

  void OnTick(const TickRecord& record) override;

  Trace& trace() { return trace_; }
  const Trace& trace() const { return trace_; }

 private:
  const TickSignals& signals_;
  Trace trace_;
  std::vector<double> values_;
};

}  // namespace mexi
