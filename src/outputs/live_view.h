#pragma once
// `mexi run --viewer`: the loop owner's side of the live viewer. It opens the window once the
// model is loaded (the eyes are then rendered in the window's context). As the run's gate it
// paces the ticks to the wall clock at the speed the keys set and holds the loop while paused
// (one tick per step key); as an observer it shows each tick: the head, both eyes with the
// percepts drawn on, and the emotion/drive panel. Closing the window ends the run.

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "loop/tick_observer.h"
#include "loop/tick_record.h"
#include "loop/wall_clock_pacer.h"
#include "outputs/state_panel.h"
#include "sim/mujoco_world.h"
#include "sim/renderer.h"
#include "viewer/viewer.h"

namespace mexi {

class LiveView final : public TickObserver, public TickGate {
 public:
  explicit LiveView(const ViewerOptions& options);
  ~LiveView() override;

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
  bool AwaitTick(const TickRecord& last, double t_s) override;
  /// After a tick: shows its record.
  void OnTick(const TickRecord& record) override;
  /// The user quit while the last tick was shown.
  bool ended_run() const override { return closed_; }

  /// The pacer the loop's serial reads wait on (real time at the viewer's speed).
  const WallClockPacer& pacer() const { return pacer_; }
  int frames_shown() const { return frames_shown_; }
  bool opened() const { return viewer_ != nullptr; }

 private:
  // draws `record` with the panel's time t_s; false once the user quit
  bool Show(const TickRecord& record, double t_s);

  ViewerOptions options_;
  std::unique_ptr<Viewer> viewer_;
  WallClockPacer pacer_;
  bool was_paused_ = false;
  bool closed_ = false;
  int frames_shown_ = 0;
  const MujocoWorld* world_ = nullptr;
  const TickSignals* signals_ = nullptr;
  StatePanel panel_;
  cv::Mat left_, right_;  // the eyes with overlays (copies: the renderer's buffer is reused)
};

}  // namespace mexi
