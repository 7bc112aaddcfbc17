#pragma once
// What watches a run: each observer gets every tick's record after the loop ran it (the trace,
// the video, the live viewer, the sound card, the memory sampler, the progress bar).

namespace mexi {

struct TickRecord;

class TickObserver {
 public:
  virtual ~TickObserver() = default;
  /// After tick `record.k`; the record is valid during the call only.
  virtual void OnTick(const TickRecord& record) = 0;
};

}  // namespace mexi
