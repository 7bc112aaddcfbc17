#pragma once
// `mexi run --viewer`: the loop owner's side of the live viewer. It opens the window once the
// model is loaded (the eyes are then rendered in the window's context), paces the ticks to the
// wall clock at the speed the keys set, holds the loop while paused (one tick per step key),
// and shows each tick: the head, both eyes with the percepts drawn on, and the emotion/drive
// panel.

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "app/assembly.h"
#include "app/state_panel.h"
#include "app/tick_record.h"
#include "app/wall_clock_pacer.h"
#include "viewer/viewer.h"

namespace mexi {

class LiveView {
 public:
  explicit LiveView(const ViewerOptions& options);
  ~LiveView();

  /// For the assembly: opens the window for the loaded model and shares its GL context.
  /// @throws std::runtime_error without a display (see Viewer).
  GlContextFactory GlFactory();
  /// The world the window films and the names of the records' signals; before the first tick.
  void Attach(const MujocoWorld& world, const TickSignals& signals) {
    world_ = &world;
    signals_ = &signals;
  }

  /// Before the tick at simulated time t_s: waits while paused (redrawing the last tick's
  /// record, handling keys) and until t_s is due at the chosen speed. Returns false once the
  /// user quit.
  bool AwaitTick(const TickRecord& last, double t_s);
  /// After a tick: shows its record. Returns false once the user quit.
  bool Show(const TickRecord& record, double t_s);

  /// The pacer the loop's serial reads wait on (real time at the viewer's speed).
  const WallClockPacer& pacer() const { return pacer_; }
  int frames_shown() const { return frames_shown_; }
  bool opened() const { return viewer_ != nullptr; }

 private:
  ViewerOptions options_;
  std::unique_ptr<Viewer> viewer_;
  WallClockPacer pacer_;
  bool was_paused_ = false;
  int frames_shown_ = 0;
  const MujocoWorld* world_ = nullptr;
  const TickSignals* signals_ = nullptr;
  StatePanel panel_;
  cv::Mat left_, right_;  // the eyes with overlays (copies: the renderer's buffer is reused)
};

}  // namespace mexi
