#pragma once
// SIGINT and SIGTERM end a run cleanly: while a StopSignals is alive, the first such signal
// only records itself, and the loop owner ends the run at the next tick, closing the trace,
// the video and the summary (which says why it ended). A second signal kills as usual.

namespace mexi {

class StopSignals {
 public:
  StopSignals();   // installs the handlers
  ~StopSignals();  // restores the previous ones
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  /// The signal received since construction (SIGINT or SIGTERM), or 0.
  static int received();
  /// "SIGINT", "SIGTERM" or "".
  static const char* received_name();
};

}  // namespace mexi
