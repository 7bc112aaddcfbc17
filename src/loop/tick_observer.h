#pragma once
// What watches a run and what may hold it. Each observer gets every tick's record after the
// loop ran it (the trace, the video, the live viewer, the sound card, the memory sampler, the
// progress bar). A gate is asked before each tick whether, and when, it may run: the wall clock
// of a real-time run, or the live viewer (paused, or paced at the speed its keys set).

namespace mexi {

struct TickRecord;

class TickObserver {
 public:
  virtual ~TickObserver() = default;
  /// After tick `record.k`; the record is valid during the call only.
  virtual void OnTick(const TickRecord& record) = 0;
  /// True once this observer has ended the run (the viewer's window was closed); asked after
  /// every OnTick.
  virtual bool ended_run() const { return false; }
};

class TickGate {
 public:
  virtual ~TickGate() = default;
  /// Before the tick at simulated time `t_s` (`last`: the previous tick's record): returns
  /// once the tick may run, or false when the run must end instead.
  virtual bool AwaitTick(const TickRecord& last, double t_s) = 0;
};

}  // namespace mexi
