#include "outputs/trace_recorder.h"

namespace mexi {

TraceRecorder::TraceRecorder(const TickSignals& signals, const std::vector<std::string>& kept, std::size_t rows)
    : signals_(signals), values_(signals.names().size()) {
  for (const auto& name : signals.names()) trace_.AddColumn(name);
  trace_.KeepInMemoryOnly(kept);
  trace_.ReserveRows(rows);
}

void TraceRecorder::OnTick(const TickRecord& record) {
  signals_.Fill(record, values_);
  for (std::size_t i = 0; i < values_.size(); ++i) trace_.Set(static_cast<int>(i), values_[i]);
  trace_.CommitRow();
}

}  // namespace mexi
