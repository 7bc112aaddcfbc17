#include "app/live_view.h"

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

// the renderer shares the window's context, so it must go first: ClosedLoop dies before us
LiveView::~LiveView() = default;

GlContextFactory LiveView::GlFactory() {
  return [this](mjModel* model) {
    viewer_ = std::make_unique<Viewer>(model, options_);
    pacer_.Restart(0.0);  // opening the window took time the run must not make up
    return viewer_->SharedGlContext();
  };
}

bool LiveView::AwaitTick(const ClosedLoop& loop, double t_s) {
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
      if (!Show(loop, t_s)) return false;
      last_redraw = now;
    } else {
      viewer_->PollEvents();
      if (controls.paused) SleepFor(kEventPollPeriod_s);
    }
  }
}

bool LiveView::Show(const ClosedLoop& loop, double t_s) {
  if (!viewer_) return true;
  const bool overlays = viewer_->controls().overlays;
  loop.left_eye().copyTo(left_);
  loop.right_eye().copyTo(right_);
  if (overlays && !left_.empty()) {
    DrawOverlay(left_, loop.perception().left());
    DrawOverlay(right_, loop.perception().right());
  }
  ++frames_shown_;
  return viewer_->Show(loop.world().data(), left_, right_, PanelLines(loop, t_s));
}

std::vector<std::string> LiveView::PanelLines(const ClosedLoop& loop, double t_s) const {
  std::vector<std::string> lines;
  lines.push_back(fmt::format("t {:.2f} s", t_s));
  const EmotionEngine& e = loop.tower().emotions();
  for (std::size_t i = 0; i < e.emotion_count(); ++i) lines.push_back(fmt::format("{:<14} {:5.2f}", e.emotion_name(i), e.emotion(i)));
  for (std::size_t i = 0; i < e.drive_count(); ++i) lines.push_back(fmt::format("drive {:<8} {:+5.2f}", e.drive_name(i), e.drive(i)));
  // the behaviours that shape the face now
  const BehaviorSystem& b = loop.tower().behaviors();
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b.influence()[i] > 0.05) lines.push_back(fmt::format("{:<14} gain {:4.2f} infl {:4.2f}", b.name(i), b.gain(i), b.influence()[i]));
  }
  return lines;
}

}  // namespace mexi
