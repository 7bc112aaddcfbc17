#include "evaluation/bench_passes.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <memory>
#include <sstream>
#include <utility>

#include "common/input_error.h"
#include "perception/faces/haar_face_detector.h"
#include "rig/assembly.h"
#include "scenario/scenario.h"

namespace mexi {

namespace {
using Clock = std::chrono::steady_clock;

double LoadAverage1() {
  double load[1] = {0};
  return getloadavg(load, 1) == 1 ? load[0] : -1.0;
}

std::string Now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M", std::localtime(&t));
  return buf;
}

nlohmann::json RenderJson(const RenderSettings& r) {
  return {{"eye_px", {r.eye_width_px, r.eye_height_px}},
          {"multisamples", r.multisamples},
          {"shadows", r.shadows},
          {"reflections", r.reflections},
          {"frustum_culling", r.frustum_culling},
          {"plane_grid_m", r.plane_grid_m},
          {"plane_textures_trilinear", r.plane_textures_trilinear},
          {"eye_geom_slices", r.eye_geom_slices},
          {"eye_geom_stacks", r.eye_geom_stacks}};
}

// CPU time of the whole process (every thread: llvmpipe rasterises on its own threads)
double ProcessCpuS() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// what a pass runs: a choice of the loop's parts (loop/loop.h), not a mode inside the loop
enum class PassParts { kPhysicsOnly, kRenderOnly, kFull };

LoopParts PartsOf(Rig& rig, PassParts parts) {
  switch (parts) {
    case PassParts::kPhysicsOnly: return {rig.world.get()};                 // the scene and physics
    case PassParts::kRenderOnly: return {rig.world.get(), rig.eyes.get()};  // and rendering
    case PassParts::kFull: return rig.FullLoop();
  }
  return rig.FullLoop();
}

RigSpec BenchRig(const Scenario& s, const RunConfig& config, const std::string& out, StartupTimer* startup) {
  RigSpec spec;
  spec.startup = startup;
  spec.scenario = &s;
  spec.config = config;
  spec.model_path = ProjectRoot() + "/models/mexi.xml";
  spec.data_dir = ProjectRoot() + "/data";
  spec.out_dir = out;
  return spec;
}

// one pass: its own rig and loop, run a chunk of ticks at a time so that the passes take turns.
// The process's first pass measures the start-up (`startup`, else null) to its first tick.
class PassRunner {
 public:
  PassRunner(const Scenario& s, const RunConfig& config, const std::string& out, PassParts parts,
             HaarFaceDetector* haar, StartupTimer* startup)
      : rig_(AssembleRig(BenchRig(s, config, out, startup))),
        loop_(PartsOf(*rig_, parts), rig_->tick_s()),
        haar_(haar),
        startup_(startup) {}

  const std::string& gl_renderer() { return rig_->renderer->gl_renderer(); }

  void Run(int from, int to) {
    Clock::duration haar_time{};
    const auto start = Clock::now();
    const double cpu0 = ProcessCpuS();
    for (int k = from; k < to; ++k) {
      // passes built side by side: the others' assembly came between this one's and its first tick
      if (startup_ != nullptr) startup_->Mark("other_passes");
      loop_.Tick(k);
      if (startup_ != nullptr) {
        startup_->Mark("first_tick");
        startup_ = nullptr;
      }
      pass_.per_tick.push_back(loop_.record().times);
      if (haar_ != nullptr) {
        // the peer on the same frames; its time is taken out of the loop's
        const auto h0 = Clock::now();
        haar_->Detect(loop_.record().left_eye);
        haar_time += Clock::now() - h0;
      }
    }
    pass_.cpu_s += ProcessCpuS() - cpu0;
    pass_.wall_s += std::chrono::duration<double>(Clock::now() - start - haar_time).count();
    pass_.haar_s += std::chrono::duration<double>(haar_time).count();
    pass_.ticks += to - from;
    pass_.times = loop_.times();
  }

  const Pass& pass() const { return pass_; }

 private:
  std::unique_ptr<Rig> rig_;
  Loop loop_;
  HaarFaceDetector* haar_;
  StartupTimer* startup_;
  Pass pass_;
};

double MedianMs(const std::vector<LoopTimes>& ticks, double LoopTimes::*stage) {
  if (ticks.empty()) return 0.0;
  std::vector<double> v;
  v.reserve(ticks.size());
  for (const auto& t : ticks) v.push_back(t.*stage);
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return 1000.0 * v[v.size() / 2];
}

// the two passes of the ratio full / render only have their loops side by side and take turns a
// simulated second at a time: a load that comes and goes on this shared machine then weighs on
// both alike. Physics only before and the Haar comparison after, each alone (two loops at once
// take about 25 MB more memory than one).
void RunPasses(const Scenario& scenario, const RunConfig& config, const std::set<std::string>& passes,
               HaarFaceDetector* haar, StartupTimer* startup, BenchResults* r) {
  const std::string out = (std::filesystem::temp_directory_path() / "mexi_bench").string();
  // the first pass built measures the start-up; the ones after it find the process warm
  const auto first = [&startup] { return std::exchange(startup, nullptr); };
  const auto run_alone = [&](const std::string& name, PassParts parts, HaarFaceDetector* detector) {
    PassRunner runner(scenario, config, out + "/" + name, parts, detector, first());
    r->renderer = runner.gl_renderer();
    runner.Run(0, r->ticks);
    return runner.pass();
  };
  if (passes.count("physics")) r->physics = run_alone("physics", PassParts::kPhysicsOnly, nullptr);
  std::vector<std::pair<Pass*, std::unique_ptr<PassRunner>>> side_by_side;
  if (passes.count("render")) {
    side_by_side.emplace_back(&r->render, std::make_unique<PassRunner>(scenario, config, out + "/render",
                                                                       PassParts::kRenderOnly, nullptr, first()));
  }
  if (passes.count("full")) {
    side_by_side.emplace_back(
        &r->full, std::make_unique<PassRunner>(scenario, config, out + "/full", PassParts::kFull, nullptr, first()));
  }
  const int chunk = std::max(1, static_cast<int>(std::lround(config.tick_rate_hz)));
  for (int from = 0; from < r->ticks; from += chunk) {
    for (auto& [pass, runner] : side_by_side) runner->Run(from, std::min(r->ticks, from + chunk));
  }
  for (auto& [pass, runner] : side_by_side) {
    *pass = runner->pass();
    r->renderer = runner->gl_renderer();
  }
  side_by_side.clear();
  if (haar != nullptr) r->beside_haar = run_alone("haar", PassParts::kFull, haar);
}

// the stages of a pass, as mean or median ms per tick
struct StageMs {
  double render, perception, model, speech, firmware, physics;
};
StageMs MeanMs(const Pass& p) {
  return {p.ms(p.times.render_s), p.ms(p.times.perception_s), p.ms(p.times.model_s),
          p.ms(p.times.speech_s), p.ms(p.times.firmware_s),   p.ms(p.times.physics_s)};
}
StageMs MedianMs(const Pass& p) {
  return {MedianMs(p.per_tick, &LoopTimes::render_s),   MedianMs(p.per_tick, &LoopTimes::perception_s),
          MedianMs(p.per_tick, &LoopTimes::model_s),    MedianMs(p.per_tick, &LoopTimes::speech_s),
          MedianMs(p.per_tick, &LoopTimes::firmware_s), MedianMs(p.per_tick, &LoopTimes::physics_s)};
}
nlohmann::json StageJson(const StageMs& s) {
  return {{"render", s.render}, {"perception", s.perception}, {"behavior_emotion", s.model},
          {"speech", s.speech}, {"firmware", s.firmware},     {"physics", s.physics}};
}
void PrintStages(std::FILE* out, const char* label, const StageMs& s) {
  std::fprintf(out,
               "  %-18s render %.3f   perception %.3f   behaviour+emotion %.4f   speech %.3f   firmware %.3f"
               "   physics %.3f\n",
               label, s.render, s.perception, s.model, s.speech, s.firmware, s.physics);
}

}  // namespace

void ApplyRenderOverride(const std::string& kv, RenderSettings* r) {
  const auto eq = kv.find('=');
  if (eq == std::string::npos) throw InputError("--render", 0, "expected KEY=VALUE, got '" + kv + "'");
  const std::string key = kv.substr(0, eq), value = kv.substr(eq + 1);
  const auto as_bool = [&] {
    if (value == "true" || value == "1") return true;
    if (value == "false" || value == "0") return false;
    throw InputError("--render", 0, key + ": expected true or false, got '" + value + "'");
  };
  const auto as_number = [&] {
    std::istringstream in(value);
    double v = 0;
    if (!(in >> v) || !in.eof()) throw InputError("--render", 0, key + ": expected a number, got '" + value + "'");
    return v;
  };
  if (key == "eye_width_px")
    r->eye_width_px = static_cast<int>(as_number());
  else if (key == "eye_height_px")
    r->eye_height_px = static_cast<int>(as_number());
  else if (key == "multisamples")
    r->multisamples = static_cast<int>(as_number());
  else if (key == "shadows")
    r->shadows = as_bool();
  else if (key == "reflections")
    r->reflections = as_bool();
  else if (key == "frustum_culling")
    r->frustum_culling = as_bool();
  else if (key == "plane_grid_m")
    r->plane_grid_m = as_number();
  else if (key == "plane_textures_trilinear")
    r->plane_textures_trilinear = as_bool();
  else if (key == "eye_geom_slices")
    r->eye_geom_slices = static_cast<int>(as_number());
  else if (key == "eye_geom_stacks")
    r->eye_geom_stacks = static_cast<int>(as_number());
  else {
    throw InputError(
        "--render", 0,
        "unknown render setting '" + key +
            "' (eye_width_px, eye_height_px, multisamples, "
            "shadows, reflections, frustum_culling, plane_grid_m, plane_textures_trilinear, eye_geom_slices, "
            "eye_geom_stacks)");
  }
}

std::set<std::string> ParsePasses(const std::vector<std::string>& names) {
  const std::set<std::string> passes(names.begin(), names.end());
  for (const auto& p : passes) {
    if (p != "full" && p != "render" && p != "physics" && p != "haar") {
      throw InputError("--passes", 0, "unknown pass '" + p + "' (physics, render, full, haar)");
    }
  }
  return passes;
}

double HaarSpeedup(const Pass& p) {
  return p.times.perception_s > 0 && p.haar_s > 0 ? p.haar_s / p.times.perception_s : 0.0;
}
double FullOverRender(const BenchResults& r) {
  return r.render.rtf(r.tick_s) > 0 ? r.full.rtf(r.tick_s) / r.render.rtf(r.tick_s) : 0.0;
}

nlohmann::json BenchJson(const BenchResults& r) {
  const RunConfig& config = r.config;
  const char* lp_threads = std::getenv("LP_NUM_THREADS");
  nlohmann::json j;
  j["scenario"] = r.scenario;
  j["actors"] = r.actors;
  j["simulated_s"] = r.ticks * r.tick_s;
  j["eye_px"] = {config.render.eye_width_px, config.render.eye_height_px};
  j["render_settings"] = RenderJson(config.render);
  j["parallel_eyes"] = config.parallel_eyes;
  j["lp_num_threads"] = lp_threads ? nlohmann::json(lp_threads) : nlohmann::json(nullptr);
  j["date"] = r.date;
  j["load_average_1min"] = {r.load_before, r.load_after};  // before and after the passes
  j["rtf_full"] = r.full.rtf(r.tick_s);
  j["rtf_render_only"] = r.render.rtf(r.tick_s);
  j["rtf_physics_only"] = r.physics.rtf(r.tick_s);
  // CPU per tick is steadier than wall time on a loaded machine
  j["cpu_ms_per_tick"] = {{"full", r.full.ms(r.full.cpu_s)},
                          {"render_only", r.render.ms(r.render.cpu_s)},
                          {"physics_only", r.physics.ms(r.physics.cpu_s)}};
  j["full_over_render_only"] = FullOverRender(r);
  j["stage_ms"] = StageJson(MeanMs(r.full));
  j["stage_ms_median"] = StageJson(MedianMs(r.full));
  j["perception_ms"] = r.full.ms(r.full.times.perception_s);
  // the comparison pass: both on the same frames, under the same conditions
  j["perception_ms_beside_haar"] = r.beside_haar.ms(r.beside_haar.times.perception_s);
  j["haar_ms"] = r.beside_haar.ms(r.beside_haar.haar_s);
  j["perception_speedup_vs_haar"] = HaarSpeedup(r.beside_haar);
  j["behavior_emotion_us"] = 1000.0 * r.full.ms(r.full.times.model_s);
  j["behavior_emotion_us_median"] = 1000.0 * MedianMs(r.full.per_tick, &LoopTimes::model_s);
  j["peak_rss_mb"] = r.peak_rss_mb;
  j["renderer"] = r.renderer;
  j["startup_s"] = r.startup.Json();
  return j;
}

BenchResults RunBench(const BenchSpec& spec, StartupTimer* startup) {
  const std::string path = spec.scenario.empty() ? ProjectRoot() + "/scenarios/example_session.yaml" : spec.scenario;
  Scenario scenario = LoadScenario(path);
  scenario.expectations.clear();
  RunConfig config = spec.config.empty() ? DefaultRunConfig() : LoadRunConfig(spec.config);
  for (const auto& kv : spec.render) ApplyRenderOverride(kv, &config.render);
  const std::set<std::string> passes = ParsePasses(spec.passes);
  HaarFaceDetector haar;
  const bool with_haar = passes.count("haar") && spec.haar;
  if (with_haar && !haar.loaded()) {
    throw InputError(kDefaultHaarCascadePath, 0, "cannot load the Haar cascade (Debian's opencv-data)");
  }
  BenchResults r;
  r.config = config;
  r.scenario = scenario.name;
  r.actors = scenario.actors.size();
  r.ticks = static_cast<int>(std::lround(std::min(spec.seconds, scenario.duration_s) * config.tick_rate_hz));
  r.tick_s = 1.0 / config.tick_rate_hz;
  r.load_before = LoadAverage1();
  r.date = Now();
  if (startup != nullptr) startup->Mark("bench_setup");  // the scene, the configs and the Haar cascade
  RunPasses(scenario, config, passes, with_haar ? &haar : nullptr, startup, &r);
  if (startup != nullptr) r.startup = startup->times();
  r.load_after = LoadAverage1();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  r.peak_rss_mb = usage.ru_maxrss / 1024.0;
  return r;
}

void PrintBench(std::FILE* out, const BenchResults& r) {
  const RunConfig& config = r.config;
  const char* lp_threads = std::getenv("LP_NUM_THREADS");
  std::fprintf(out, "mexi bench: %s (%zu actors), %.0f s simulated, eyes %dx%d, %s\n", r.scenario.c_str(), r.actors,
               r.ticks * r.tick_s, config.render.eye_width_px, config.render.eye_height_px, r.renderer.c_str());
  std::fprintf(out, "  %s, load average %.2f before, %.2f after%s%s\n", r.date.c_str(), r.load_before, r.load_after,
               lp_threads ? ", LP_NUM_THREADS=" : "", lp_threads ? lp_threads : "");
  std::fprintf(out,
               "  real-time factor   full loop %6.2f   render only %6.2f   physics only %7.1f   (full/render %.2f)\n",
               r.full.rtf(r.tick_s), r.render.rtf(r.tick_s), r.physics.rtf(r.tick_s), FullOverRender(r));
  PrintStages(out, "mean ms per tick", MeanMs(r.full));
  PrintStages(out, "median per tick", MedianMs(r.full));
  std::fprintf(out, "  beside Haar, same frames: perception (both eyes%s) %.3f ms   Haar (one eye) %.3f ms   (%.1fx)\n",
               config.parallel_eyes ? ", two threads" : "", r.beside_haar.ms(r.beside_haar.times.perception_s),
               r.beside_haar.ms(r.beside_haar.haar_s), HaarSpeedup(r.beside_haar));
  std::fprintf(out, "  peak memory %.0f MB\n", r.peak_rss_mb);
  std::fprintf(out, "  start-up %.3f s to the first pass's first tick:", r.startup.total_s);
  for (const auto& [stage, s] : r.startup.stages) std::fprintf(out, " %s %.3f", stage.c_str(), s);
  std::fprintf(out, "\n");
}

}  // namespace mexi
