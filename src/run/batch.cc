#include "run/batch.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "scenario/scenario.h"

extern char** environ;

namespace mexi {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

bool ParseInt(const std::string& text, int* value) {
  if (text.empty() || text.size() > 9) return false;
  int v = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') return false;
    v = v * 10 + (c - '0');
  }
  *value = v;
  return true;
}

void ReadSummary(BatchResult* result) {
  const fs::path path = fs::path(result->run.out_dir) / "summary.json";
  std::ifstream in(path);
  if (!in) return;
  // a half-written or foreign file must not take the batch down: it just has no figures
  const nlohmann::json summary = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!summary.is_object()) return;
  result->has_summary = true;
  if (summary.contains("duration_s") && summary["duration_s"].is_number()) {
    result->simulated_s = summary["duration_s"].get<double>();
  }
  if (summary.contains("expectations") && summary["expectations"].is_array()) {
    for (const auto& e : summary["expectations"]) {
      ++result->expectations_total;
      if (e.is_object() && e.value("passed", false)) ++result->expectations_passed;
    }
  }
}

void Classify(int status, BatchResult* result) {
  if (WIFEXITED(status)) {
    result->exit_code = WEXITSTATUS(status);
    switch (result->exit_code) {
      case 0: result->outcome = RunOutcome::kOk; break;
      case 1: result->outcome = RunOutcome::kFailed; break;
      case 2: result->outcome = RunOutcome::kBadInput; break;
      case 3: result->outcome = RunOutcome::kIncomplete; break;
      default: result->outcome = RunOutcome::kError; break;
    }
  } else if (WIFSIGNALED(status)) {
    result->signal = WTERMSIG(status);
    result->outcome = RunOutcome::kCrashed;
  }
}

// starts `mexi run` for one run; returns its pid, or -1 with the reason in *error
pid_t Spawn(const BatchRun& run, const BatchOptions& options, std::string* error) {
  std::error_code ec;
  fs::create_directories(run.out_dir, ec);
  if (ec) {
    *error = fmt::format("cannot create {}: {}", run.out_dir, ec.message());
    return -1;
  }
  std::vector<std::string> args = {options.mexi_binary,      "run",   run.scenario_file, "--seed",
                                   std::to_string(run.seed), "--out", run.out_dir,       "--quiet"};
  args.insert(args.end(), options.extra_args.begin(), options.extra_args.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  // parallel children would interleave on the terminal: each writes its own log
  const std::string log = (fs::path(run.out_dir) / "run.log").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, options.mexi_binary.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    *error = fmt::format("cannot start {}: {}", options.mexi_binary, std::strerror(rc));
    return -1;
  }
  return pid;
}

}  // namespace

Shard ParseShard(const std::string& text) {
  const auto slash = text.find('/');
  Shard shard;
  if (slash == std::string::npos || !ParseInt(text.substr(0, slash), &shard.index) ||
      !ParseInt(text.substr(slash + 1), &shard.count)) {
    throw InputError("--shard", 0, fmt::format("'{}' is not I/N (e.g. 0/16)", text));
  }
  if (shard.count < 1 || shard.index >= shard.count) {
    throw InputError("--shard", 0, fmt::format("'{}': need 0 <= I < N", text));
  }
  return shard;
}

std::vector<BatchRun> ExpandRuns(const BatchPlan& plan) {
  std::vector<BatchRun> runs;
  std::map<std::string, std::string> folder_owner;  // out folder -> scenario file
  std::size_t k = 0;
  for (const auto& file : plan.scenario_files) {
    const Scenario scenario = LoadScenario(file);
    const std::vector<std::uint64_t> seeds =
        plan.seeds.empty() ? std::vector<std::uint64_t>{scenario.seed} : plan.seeds;
    for (const std::uint64_t seed : seeds) {
      BatchRun run{file, scenario.name, seed, scenario.duration_s,
                   (fs::path(plan.out_dir) / fmt::format("{}_s{}", scenario.name, seed)).string()};
      // checked on every run, not only the shard's, so all shards agree on what is bad input
      const auto [it, inserted] = folder_owner.emplace(run.out_dir, file);
      if (!inserted) {
        throw InputError(file, 0,
                         fmt::format("scenario '{}' seed {} is also run from {}: both would write {}", scenario.name,
                                     seed, it->second, run.out_dir));
      }
      if (k++ % static_cast<std::size_t>(plan.shard.count) == static_cast<std::size_t>(plan.shard.index)) {
        runs.push_back(std::move(run));
      }
    }
  }
  return runs;
}

std::vector<std::size_t> LongestFirst(const std::vector<BatchRun>& runs) {
  std::vector<std::size_t> order(runs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return runs[a].duration_s > runs[b].duration_s; });
  return order;
}

std::vector<BatchResult> RunBatch(const std::vector<BatchRun>& runs, const BatchOptions& options) {
  std::vector<BatchResult> results(runs.size());
  std::map<pid_t, std::pair<std::size_t, Clock::time_point>> running;
  // the longest first, so that the batch does not end waiting for one long run on one core
  const std::vector<std::size_t> order = LongestFirst(runs);
  std::size_t next = 0;
  const std::size_t jobs = static_cast<std::size_t>(std::max(1, options.jobs));
  while (next < runs.size() || !running.empty()) {
    while (next < runs.size() && running.size() < jobs) {
      const std::size_t k = order[next];
      BatchResult& r = results[k];
      r.run = runs[k];
      std::string error;
      const pid_t pid = Spawn(r.run, options, &error);
      if (pid < 0) {
        r.outcome = RunOutcome::kError;
        std::fprintf(stderr, "error: %s\n", error.c_str());
      } else {
        running.emplace(pid, std::make_pair(k, Clock::now()));
      }
      ++next;
    }
    if (running.empty()) continue;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;  // ECHILD: nothing of ours is left
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;  // not a run of ours
    BatchResult& r = results[it->second.first];
    r.wall_s = std::chrono::duration<double>(Clock::now() - it->second.second).count();
    Classify(status, &r);
    ReadSummary(&r);
    running.erase(it);
  }
  return results;
}

double BatchEfficiency(double simulated_s, double wall_s, int jobs, double single_rtf) {
  if (wall_s <= 0 || jobs < 1 || single_rtf <= 0) return 0.0;
  return simulated_s / wall_s / (jobs * single_rtf);
}

std::string OutcomeText(const BatchResult& result) {
  switch (result.outcome) {
    case RunOutcome::kOk: return "ok";
    case RunOutcome::kFailed: return "FAIL";
    case RunOutcome::kBadInput: return "bad input";
    case RunOutcome::kIncomplete: return "incomplete";
    case RunOutcome::kCrashed: {
      const char* name = sigabbrev_np(result.signal);
      return name != nullptr ? fmt::format("crashed (SIG{})", name) : fmt::format("crashed (signal {})", result.signal);
    }
    case RunOutcome::kError: break;
  }
  return result.exit_code >= 0 ? fmt::format("exit {}", result.exit_code) : "not started";
}

std::string FormatBatchTable(const std::vector<BatchResult>& results, double batch_wall_s) {
  std::size_t name_width = 8;
  for (const auto& r : results) name_width = std::max(name_width, r.run.scenario_name.size());
  std::string out = fmt::format("{:<{}}  {:>6}  {:<16} {:>8} {:>8} {:>7}  {}\n", "scenario", name_width, "seed", "exit",
                                "sim_s", "wall_s", "rtf", "expect");
  int ok = 0;
  double simulated_total_s = 0;
  for (const auto& r : results) {
    const double sim_s = r.simulated_s.value_or(0.0);
    simulated_total_s += sim_s;
    ok += r.outcome == RunOutcome::kOk;
    const std::string rtf = r.simulated_s && r.wall_s > 0 ? fmt::format("{:.1f}", sim_s / r.wall_s) : "-";
    const std::string expect = r.has_summary ? fmt::format("{}/{}", r.expectations_passed, r.expectations_total) : "-";
    out += fmt::format("{:<{}}  {:>6}  {:<16} {:>8} {:>8.2f} {:>7}  {}\n", r.run.scenario_name, name_width, r.run.seed,
                       OutcomeText(r), r.simulated_s ? fmt::format("{:.2f}", sim_s) : "-", r.wall_s, rtf, expect);
  }
  out += fmt::format("{} of {} runs ok; {:.1f} s simulated in {:.1f} s wall ({:.1f}x real time over the batch)\n", ok,
                     results.size(), simulated_total_s, batch_wall_s,
                     batch_wall_s > 0 ? simulated_total_s / batch_wall_s : 0.0);
  return out;
}

int BatchExitCode(const std::vector<BatchResult>& results) {
  bool failed = false;
  for (const auto& r : results) {
    if (r.outcome == RunOutcome::kBadInput) return 2;
    failed = failed || r.outcome != RunOutcome::kOk;
  }
  return failed ? 1 : 0;
}

std::optional<EfficiencyFigures> MeasureEfficiency(const std::vector<BatchResult>& results, BatchOptions options,
                                                   double wall_s, const std::string& out_dir) {
  std::vector<BatchRun> runs;
  double simulated_s = 0;
  const std::filesystem::path alone_dir = std::filesystem::path(out_dir) / ".alone";
  for (const auto& r : results) {
    runs.push_back(r.run);
    runs.back().out_dir = (alone_dir / std::filesystem::path(r.run.out_dir).filename()).string();
    simulated_s += r.simulated_s.value_or(0.0);
  }
  if (runs.empty()) return std::nullopt;
  const int jobs = static_cast<int>(std::min<std::size_t>(runs.size(), static_cast<std::size_t>(options.jobs)));
  // each alone as a single `mexi run` would be: both threads for the eyes
  std::erase(options.extra_args, std::string("--serial-eyes"));
  options.jobs = 1;
  const std::vector<BatchResult> alone = RunBatch(runs, options);
  std::error_code ec;
  std::filesystem::remove_all(alone_dir, ec);
  double alone_simulated_s = 0, alone_wall_s = 0;
  for (const BatchResult& single : alone) {
    if (single.outcome != RunOutcome::kOk || !single.simulated_s || single.wall_s <= 0) return std::nullopt;
    alone_simulated_s += *single.simulated_s;
    alone_wall_s += single.wall_s;
  }
  EfficiencyFigures f;
  f.batch_rtf = simulated_s / wall_s;
  f.jobs = jobs;
  f.single_rtf = alone_simulated_s / alone_wall_s;
  f.runs = static_cast<int>(alone.size());
  f.efficiency = BatchEfficiency(simulated_s, wall_s, jobs, f.single_rtf);
  return f;
}

nlohmann::json BatchJson(const Shard& shard, const std::vector<BatchResult>& results, double wall_s,
                         const std::optional<EfficiencyFigures>& efficiency) {
  nlohmann::json j;
  j["shard"] = {{"index", shard.index}, {"count", shard.count}};
  j["wall_s"] = wall_s;
  if (efficiency) {
    j["efficiency"] = {{"efficiency", efficiency->efficiency},
                       {"batch_rtf", efficiency->batch_rtf},
                       {"jobs", efficiency->jobs},
                       {"single_rtf", efficiency->single_rtf},
                       {"runs_alone", efficiency->runs}};
  }
  auto& runs = j["runs"] = nlohmann::json::array();
  for (const auto& r : results) {
    nlohmann::json row = {{"scenario", r.run.scenario_name},
                          {"file", r.run.scenario_file},
                          {"seed", r.run.seed},
                          {"out", r.run.out_dir},
                          {"result", OutcomeText(r)},
                          {"wall_s", r.wall_s},
                          {"expectations_passed", r.expectations_passed},
                          {"expectations_total", r.expectations_total}};
    if (r.exit_code >= 0) row["exit_code"] = r.exit_code;
    if (r.signal != 0) row["signal"] = r.signal;
    if (r.simulated_s) row["simulated_s"] = *r.simulated_s;
    runs.push_back(row);
  }
  return j;
}

std::string ShardFileName(const std::string& stem, const std::string& ext, const Shard& shard) {
  return shard.count == 1 ? stem + ext : fmt::format("{}_shard{}of{}{}", stem, shard.index, shard.count, ext);
}

FolderLock LockBatchFolder(const std::string& out_dir) {
  std::filesystem::path dir = std::filesystem::absolute(out_dir).lexically_normal();
  if (!dir.has_filename()) dir = dir.parent_path();
  // the lock first: a batch refused must not make the folder a run is about to swap in
  std::error_code ec;
  std::filesystem::create_directories(dir.parent_path(), ec);
  if (ec) throw InputError(out_dir, 0, "cannot create the output folder: " + ec.message());
  return FolderLock(dir, LockKind::kShared);
}

}  // namespace mexi
