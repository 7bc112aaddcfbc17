#pragma once
// A rig and its full loop in one object, for the commands that step a scenario without
// observers (`mexi gallery`, `mexi eval-perception`). `mexi run` and `mexi bench`
// wire the rig and the loop themselves (run/runner.h, commands/bench_command.cc).

#include <memory>
#include <string>

#include "rig/assembly.h"
#include "loop/loop.h"

namespace mexi {

class ClosedLoop {
 public:
  /// Assembles the rig (see AssembleRig) and its full loop. @throws InputError on bad input.
  ClosedLoop(const Scenario& scenario, const RunConfig& config, const ServoBusOptions& bus_options,
             const std::string& model_path, const std::string& data_dir, const std::string& out_dir,
             const std::string& camera = "", const GlContextFactory& make_gl = {});
  explicit ClosedLoop(const RigSpec& spec);

  TickOutcome Tick(int k) { return loop_.Tick(k); }

  double tick_s() const { return loop_.tick_s(); }
  const TickRecord& record() const { return loop_.record(); }
  const cv::Mat& left_eye() const { return loop_.record().left_eye; }
  const cv::Mat& right_eye() const { return loop_.record().right_eye; }
  const std::vector<ActorTruth>& truth() const { return loop_.record().truth; }
  const LoopTimes& times() const { return loop_.times(); }

  Rig& rig() { return *rig_; }
  const BuiltScene& scene() const { return rig_->world->scene(); }
  MujocoWorld& world() { return rig_->world->world(); }
  OffscreenRenderer& renderer() { return *rig_->renderer; }
  const Perception& perception() const { return *rig_->perception; }

 private:
  std::unique_ptr<Rig> rig_;
  Loop loop_;
};

}  // namespace mexi
