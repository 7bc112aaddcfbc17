#include "python/twin.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <system_error>

#include "common/input_error.h"

namespace mexi::python {

namespace fs = std::filesystem;

namespace {
// a folder of the twin's own for the scene (scene.xml, its textures), under $TMPDIR or /tmp
fs::path MakeSceneDir() {
  std::string pattern = (fs::temp_directory_path() / "mexi-twin-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) {
    throw std::system_error(errno, std::generic_category(), "cannot make a folder for the twin's scene");
  }
  return pattern;
}

RigSpec SpecFor(const Scenario& scenario, const RunConfig& config, const fs::path& scene_dir) {
  RigSpec spec;
  spec.scenario = &scenario;
  spec.config = config;
  spec.model_path = ProjectRoot() + "/models/mexi.xml";  // as RunScenario's defaults
  spec.data_dir = ProjectRoot() + "/data";
  spec.out_dir = scene_dir.string();
  return spec;
}
}  // namespace

Twin::Twin(const std::string& scenario_path, std::optional<std::uint64_t> seed, const std::string& config_path)
    : scenario_(LoadScenario(scenario_path)) {
  if (seed) scenario_.seed = *seed;
  const RunConfig config = config_path.empty() ? DefaultRunConfig() : LoadRunConfig(config_path);
  scene_dir_ = MakeSceneDir();
  try {
    loop_ = std::make_unique<ClosedLoop>(SpecFor(scenario_, config, scene_dir_));
    // the trace's columns, as RunScenario names them (run/runner.cc, CheckedSignals)
    std::vector<std::string> actor_names;
    for (const auto& a : loop_->scene().actors) actor_names.push_back(a.name);
    signals_ = std::make_unique<TickSignals>(actor_names, loop_->rig().tower->signal_names());
  } catch (...) {
    loop_.reset();
    std::error_code ec;
    fs::remove_all(scene_dir_, ec);
    throw;
  }
  planned_ = static_cast<int>(std::lround(scenario_.duration_s * config.tick_rate_hz));
  rows_.reserve(static_cast<std::size_t>(planned_) * signals_->names().size());
  done_ = planned_ <= 0;
}

Twin::~Twin() {
  loop_.reset();  // the rig first: it may hold files of the scene open
  std::error_code ec;
  fs::remove_all(scene_dir_, ec);
}

void Twin::Step() {
  if (done_) {
    throw std::logic_error("the scenario '" + scenario_.name + "' has ended (" + std::to_string(ticks_) +
                           " ticks): make a new Twin to run it again");
  }
  const TickOutcome outcome = loop_->Tick(ticks_);
  const std::size_t n = signals_->names().size();
  rows_.resize(rows_.size() + n);
  signals_->Fill(loop_->record(), std::span<double>(rows_).last(n));
  ++ticks_;
  done_ = ticks_ >= planned_ || outcome == TickOutcome::kEyesEnded;
}

std::span<const double> Twin::last_signals() const {
  const std::size_t n = signals_->names().size();
  if (ticks_ == 0) return {};
  return std::span<const double>(rows_).last(n);
}

}  // namespace mexi::python
