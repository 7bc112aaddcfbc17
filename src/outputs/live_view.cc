#include "outputs/live_view.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <thread>

namespace mexi {

namespace {
// how often the window is redrawn while the loop waits (paused, or ahead of the clock)
constexpr double kIdleRedrawPeriod_s = 1.0 / 30.0;
constexpr double kEventPollPeriod_s = 0.005;

void SleepFor(double seconds) { std::this_thread::sleep_for(std::chrono::duration<double>(seconds)); }
}  // namespace

LiveView::LiveView(const ViewerOptions& options) : options_(options) {}

// the renderer shares the window's context, so it must go first: the rig dies before us
LiveView::~LiveView() = default;

GlContextFactory LiveView::GlFactory() {
  return [this](mjModel* model) {
    viewer_ = std::make_unique<Viewer>(model, options_);
    pacer_.Restart(0.0);  // opening the window took time the run must not make up
    return viewer_->SharedGlContext();
  };
}

bool LiveView::AwaitTick(const TickRecord& last, double t_s) {
  if (!viewer_) return true;
  auto last_redraw = WallClockPacer::Clock::now();
  for (;;) {
    if (viewer_->ShouldClose()) return false;
    const ViewerControls controls = viewer_->controls();
    pacer_.SetSpeed(controls.speed, t_s);
    if (controls.paused) {
      was_paused_ = true;
      // one tick per step key, then paused again
      if (viewer_->ConsumeStepRequest()) {
        pacer_.Restart(t_s);
        return true;
      }
    } else {
      if (was_paused_) {
        pacer_.Restart(t_s);
        was_paused_ = false;
      }
      const double wait_s = pacer_.SecondsUntil(t_s);
      if (wait_s <= 0) return true;
      SleepFor(std::min(wait_s, kEventPollPeriod_s));
    }
    // keep the window alive while waiting: keys, and a redraw now and then
    const auto now = WallClockPacer::Clock::now();
    if (controls.paused && std::chrono::duration<double>(now - last_redraw).count() >= kIdleRedrawPeriod_s) {
      if (!Show(last, t_s)) return false;
      last_redraw = now;
    } else {
      viewer_->PollEvents();
      if (controls.paused) SleepFor(kEventPollPeriod_s);
    }
  }
}

void LiveView::OnTick(const TickRecord& record) {
  if (!Show(record, record.t_s)) closed_ = true;
}

bool LiveView::Show(const TickRecord& record, double t_s) {
  if (!viewer_ || world_ == nullptr) return true;
  CopyEyesWithOverlay(record, viewer_->controls().overlays, &left_, &right_);
  ReadStatePanel(*signals_, record, &panel_);
  panel_.t_s = t_s;
  ++frames_shown_;
  return viewer_->Show(world_->data(), left_, right_, StatePanelLines(panel_));
}

}  // namespace mexi
