#include "run/run_result.h"

#include <fmt/format.h>

namespace mexi {

std::string RunResult::ended() const {
  switch (end) {
    case RunEnd::kCompleted: return "completed";
    case RunEnd::kCameraEnded: return "camera ended";
    case RunEnd::kViewerClosed: return "viewer closed";
    case RunEnd::kInterrupted: return "interrupted by " + end_detail;
    case RunEnd::kError: return "error: " + end_detail;
    case RunEnd::kWriteFailed: return "could not be completed: " + end_detail;
  }
  return "?";
}

std::string BusOutages::Describe() const {
  if (down_ticks == 0) return fmt::format("never down ({} ticks), {} reconnects", ticks, reconnects);
  return fmt::format("down {:.1f}% of ticks ({} of {}), longest outage {:.2f} s, {} outage{}, {} reconnect{}",
                     100.0 * down_share(), down_ticks, ticks, longest_s, outages, outages == 1 ? "" : "s", reconnects,
                     reconnects == 1 ? "" : "s");
}

}  // namespace mexi
