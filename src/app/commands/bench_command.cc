// mexi bench [--json] [--seconds S]: the standard scene (the example session's) headless, three
// ways in one run: the complete loop, rendering and physics only, physics only; the per-tick
// cost of every stage; our perception beside Haar on the same frames. docs/performance.md.

#include <sys/resource.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/closed_loop.h"
#include "app/commands/command.h"
#include "app/run_config.h"
#include "common/input_error.h"
#include "perception/haar_face_detector.h"
#include "scenario/scenario.h"

namespace mexi::cli {

namespace {
using Clock = std::chrono::steady_clock;

struct BenchArgs {
  bool json = false;
  double seconds = 20.0;
  std::string scenario, config;
};

struct Pass {
  double wall_s = 0;
  int ticks = 0;
  LoopTimes times;
  double haar_s = 0;
  double rtf(double tick_s) const { return wall_s > 0 ? ticks * tick_s / wall_s : 0.0; }
  double ms(double s) const { return ticks ? 1000.0 * s / ticks : 0.0; }
};

Pass RunPass(const Scenario& s, const RunConfig& config, const std::string& out, TickMode mode, int ticks,
             HaarFaceDetector* haar, std::string* renderer) {
  ClosedLoop loop(s, config, ServoBusOptions{}, ProjectRoot() + "/models/mexi.xml", ProjectRoot() + "/data", out);
  *renderer = loop.renderer().gl_renderer();
  Pass p;
  p.ticks = ticks;
  Clock::duration haar_time{};
  const auto start = Clock::now();
  for (int k = 0; k < ticks; ++k) {
    loop.Tick(k, mode);
    if (haar != nullptr) {
      // the peer on the same frames; its time is taken out of the loop's
      const auto h0 = Clock::now();
      haar->Detect(loop.left_eye());
      haar_time += Clock::now() - h0;
    }
  }
  p.wall_s = std::chrono::duration<double>(Clock::now() - start - haar_time).count();
  p.haar_s = std::chrono::duration<double>(haar_time).count();
  p.times = loop.times();
  return p;
}

int Bench(const BenchArgs& a) {
  const std::string path = a.scenario.empty() ? ProjectRoot() + "/scenarios/example_session.yaml" : a.scenario;
  Scenario scenario = LoadScenario(path);
  scenario.expectations.clear();
  const RunConfig config = a.config.empty() ? DefaultRunConfig() : LoadRunConfig(a.config);
  const int ticks = static_cast<int>(std::lround(std::min(a.seconds, scenario.duration_s) * config.tick_rate_hz));
  const std::string out = (std::filesystem::temp_directory_path() / "mexi_bench").string();
  HaarFaceDetector haar;
  if (!haar.loaded()) throw InputError(kDefaultHaarCascadePath, 0, "cannot load the Haar cascade (Debian's opencv-data)");
  std::string renderer;
  const double tick_s = 1.0 / config.tick_rate_hz;
  const Pass physics = RunPass(scenario, config, out, TickMode::kPhysicsOnly, ticks, nullptr, &renderer);
  const Pass render = RunPass(scenario, config, out, TickMode::kRenderOnly, ticks, nullptr, &renderer);
  const Pass full = RunPass(scenario, config, out, TickMode::kFull, ticks, &haar, &renderer);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);

  nlohmann::json j;
  j["scenario"] = scenario.name;
  j["simulated_s"] = ticks * tick_s;
  j["eye_px"] = {config.render.eye_width_px, config.render.eye_height_px};
  j["rtf_full"] = full.rtf(tick_s);
  j["rtf_render_only"] = render.rtf(tick_s);
  j["rtf_physics_only"] = physics.rtf(tick_s);
  j["full_over_render_only"] = render.rtf(tick_s) > 0 ? full.rtf(tick_s) / render.rtf(tick_s) : 0.0;
  j["stage_ms"] = {{"render", full.ms(full.times.render_s)},
                   {"perception", full.ms(full.times.perception_s)},
                   {"behavior_emotion", full.ms(full.times.model_s)},
                   {"speech", full.ms(full.times.speech_s)},
                   {"firmware", full.ms(full.times.firmware_s)},
                   {"physics", full.ms(full.times.physics_s)}};
  j["perception_ms"] = full.ms(full.times.perception_s);
  j["haar_ms"] = full.ms(full.haar_s);
  j["perception_speedup_vs_haar"] = full.times.perception_s > 0 ? full.haar_s / full.times.perception_s : 0.0;
  j["behavior_emotion_us"] = 1000.0 * full.ms(full.times.model_s);
  j["peak_rss_mb"] = usage.ru_maxrss / 1024.0;
  j["renderer"] = renderer;
  if (a.json) {
    std::printf("%s\n", j.dump(2).c_str());
    return kExitOk;
  }
  std::printf("mexi bench: %s, %.0f s simulated, eyes %dx%d, %s\n", scenario.name.c_str(), ticks * tick_s,
              config.render.eye_width_px, config.render.eye_height_px, renderer.c_str());
  std::printf("  real-time factor   full loop %6.2f   render only %6.2f   physics only %7.1f   (full/render %.2f)\n",
              full.rtf(tick_s), render.rtf(tick_s), physics.rtf(tick_s), j["full_over_render_only"].get<double>());
  std::printf("  ms per tick        render %.3f   perception %.3f   behaviour+emotion %.4f   firmware %.3f   physics %.3f\n",
              j["stage_ms"]["render"].get<double>(), j["stage_ms"]["perception"].get<double>(),
              j["stage_ms"]["behavior_emotion"].get<double>(), j["stage_ms"]["firmware"].get<double>(),
              j["stage_ms"]["physics"].get<double>());
  std::printf("  perception (both eyes) %.3f ms   Haar (one eye) %.3f ms   (%.1fx)\n", j["perception_ms"].get<double>(),
              j["haar_ms"].get<double>(), j["perception_speedup_vs_haar"].get<double>());
  std::printf("  peak memory %.0f MB\n", j["peak_rss_mb"].get<double>());
  return kExitOk;
}
}  // namespace

Command AddBenchCommand(CLI::App& mexi) {
  auto args = std::make_shared<BenchArgs>();
  auto* c = mexi.add_subcommand("bench", "measure the whole loop and every stage on the standard scene");
  c->add_flag("--json", args->json, "print one JSON object");
  c->add_option("--seconds", args->seconds, "simulated seconds per pass (default 20)")->check(CLI::Range(0.2, 3600.0));
  c->add_option("--scenario", args->scenario, "another scene (default scenarios/example_session.yaml)");
  c->add_option("--config", args->config, "run settings, e.g. another eye resolution");
  return {c, [args] { return Bench(*args); }};
}

}  // namespace mexi::cli
