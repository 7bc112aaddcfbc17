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
  /// Streams to `path`; keeps in memory only the columns in `kept` (what the expectations and
  /// the plot read), with room for `rows` ticks. @throws InputError when it cannot write.
  TraceRecorder(const TickSignals& signals, const std::vector<std::string>& kept, std::size_t rows,
                const std::string& path);

  void OnTick(const TickRecord& record) override;

  Trace& trace() { return trace_; }
  const Trace& trace() const { return trace_; }

 private:
  const TickSignals& signals_;
  Trace trace_;
  std::vector<double> values_;
};

}  // namespace mexi
