// mexi batch SCENARIO... [--seeds N | --seed S...] [--jobs N] [--shard I/N] [--out DIR]

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <memory>
#include <optional>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands/command.h"
#include "common/input_error.h"
#include "common/whole_file.h"
#include "outputs/output_folder.h"
#include "reports/html_report.h"
#include "reports/junit_xml.h"
#include "run/batch.h"
#include "scenario/scenario.h"

namespace mexi::cli {

namespace {
struct BatchArgs {
  BatchPlan plan;
  int seed_count = 0;
  std::vector<std::uint64_t> seeds;
  int jobs = 0;
  std::string shard = "0/1";
  std::string config;
  std::string junit;  // JUnit XML file, or ""
  bool record = false;
  bool efficiency = false;
};

// the batch against the same runs alone, run again after it on the same machine
struct EfficiencyFigures {
  double batch_rtf = 0;
  int jobs = 0;
  double single_rtf = 0;  // the runs alone: their simulated seconds over their wall seconds
  int runs = 0;
  double efficiency = 0;
};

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

// what each child left in its folder, for the HTML page and the JUnit file
std::vector<RunReport> Reports(const std::vector<BatchResult>& results) {
  std::vector<RunReport> reports;
  for (const auto& r : results) {
    RunReport report;
    report.scenario = r.run.scenario_name;
    report.file = r.run.scenario_file;
    report.seed = r.run.seed;
    report.out_dir = r.run.out_dir;
    report.result = OutcomeText(r);
    report.ok = r.outcome == RunOutcome::kOk;
    report.wall_s = r.wall_s;
    if (r.has_summary) ReadSummary(report);
    if (report.message.empty() && !report.verdict) report.message = LastLines(report.out_dir / "run.log", 8);
    reports.push_back(std::move(report));
  }
  return reports;
}

// index.html (index_shard<I>of<N>.html in a job array's shared folder), and the JUnit file
void WriteReports(const BatchArgs& a, const std::vector<BatchResult>& results, double wall_s) {
  const std::vector<RunReport> reports = Reports(results);
  const std::string page = a.plan.shard.count == 1
                               ? std::string("index.html")
                               : fmt::format("index_shard{}of{}.html", a.plan.shard.index, a.plan.shard.count);
  WriteWholeFile(std::filesystem::path(a.plan.out_dir) / page, BatchHtml(reports, a.plan.out_dir, wall_s));
  if (!a.junit.empty()) WriteWholeFile(a.junit, JUnitXml(reports));
}

void WriteBatchJson(const BatchArgs& a, const std::vector<BatchResult>& results, double wall_s,
                    const std::optional<EfficiencyFigures>& efficiency) {
  nlohmann::json j;
  j["shard"] = {{"index", a.plan.shard.index}, {"count", a.plan.shard.count}};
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
  // one file per shard: the shards of a job array share the output folder
  const std::string name = a.plan.shard.count == 1
                               ? std::string("batch.json")
                               : fmt::format("batch_shard{}of{}.json", a.plan.shard.index, a.plan.shard.count);
  WriteWholeFile(std::filesystem::path(a.plan.out_dir) / name, j.dump(2) + "\n");
}

// the batch's folder, shared with the other shards of a job array: a run into the folder itself
// (which would swap it away under the batch) is refused while the batch runs, and so is the
// batch while such a run writes it; each run's own folder is locked by the run
FolderLock LockBatchFolder(const std::string& out_dir) {
  std::filesystem::path dir = std::filesystem::absolute(out_dir).lexically_normal();
  if (!dir.has_filename()) dir = dir.parent_path();
  // the lock first: a batch refused must not make the folder a run is about to swap in
  std::error_code ec;
  std::filesystem::create_directories(dir.parent_path(), ec);
  if (ec) throw InputError(out_dir, 0, "cannot create the output folder: " + ec.message());
  return FolderLock(dir, LockKind::kShared);
}

int Batch(BatchArgs& a) {
  a.plan.shard = ParseShard(a.shard);
  for (int s = 1; s <= a.seed_count; ++s) a.plan.seeds.push_back(static_cast<std::uint64_t>(s));
  if (!a.seeds.empty()) a.plan.seeds = a.seeds;
  const std::vector<BatchRun> runs = ExpandRuns(a.plan);
  const FolderLock lock = LockBatchFolder(a.plan.out_dir);

  BatchOptions options;
  options.jobs = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (!a.config.empty()) options.extra_args = {"--config", a.config};
  if (a.record) options.extra_args.push_back("--record");
  // the eyes' helper thread speeds up a run alone, but contends when the runs already fill the cores
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (std::min<std::size_t>(options.jobs, runs.size()) >= static_cast<std::size_t>(cores)) {
    options.extra_args.push_back("--serial-eyes");
  }
  std::fprintf(stderr, "mexi batch: %zu runs (shard %d/%d), %d at a time, outputs in %s\n", runs.size(),
               a.plan.shard.index, a.plan.shard.count, options.jobs, a.plan.out_dir.c_str());

  const auto start = std::chrono::steady_clock::now();
  const std::vector<BatchResult> results = RunBatch(runs, options);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::fputs(FormatBatchTable(results, wall_s).c_str(), stdout);
  for (const auto& r : results) {
    if (r.outcome == RunOutcome::kOk) continue;
    const std::filesystem::path log = std::filesystem::path(r.run.out_dir) / "run.log";
    std::string last = LastLines(log, 1);
    if (!last.empty() && last.back() == '\n') last.pop_back();
    // a run refused (another writer holds its folder) says by whom
    if (r.outcome == RunOutcome::kBadInput && !last.empty()) {
      std::printf("  %s: %s (%s)\n", OutcomeText(r).c_str(), last.c_str(), log.c_str());
    } else {
      std::printf("  %s: see %s\n", OutcomeText(r).c_str(), log.c_str());
    }
  }
  std::optional<EfficiencyFigures> efficiency;
  if (a.efficiency) {
    efficiency = MeasureEfficiency(results, options, wall_s, a.plan.out_dir);
    if (efficiency) {
      std::printf("efficiency %.2f: %.1fx real time over the batch / (%d jobs x %.1fx, the %d runs alone)\n",
                  efficiency->efficiency, efficiency->batch_rtf, efficiency->jobs, efficiency->single_rtf,
                  efficiency->runs);
    } else {
      std::printf("efficiency: not measured (not every run alone completed)\n");
    }
  }
  std::error_code ec;
  std::filesystem::create_directories(a.plan.out_dir, ec);
  WriteBatchJson(a, results, wall_s, efficiency);
  WriteReports(a, results, wall_s);
  return BatchExitCode(results);
}
}  // namespace

Command AddBatchCommand(CLI::App& mexi) {
  auto args = std::make_shared<BatchArgs>();
  auto* batch = mexi.add_subcommand("batch", "run scenarios x seeds as parallel processes and print one summary table");
  batch->add_option("scenarios", args->plan.scenario_files, "scenario files (YAML)")->required();
  auto* seeds =
      batch->add_option("--seeds", args->seed_count, "run seeds 1..N of every scenario (default: its own seed)")
          ->check(CLI::Range(1, 1000000));
  batch->add_option("--seed", args->seeds, "these seeds of every scenario (repeatable; 0..4294967295)")
      ->check(CLI::Range(std::int64_t{0}, static_cast<std::int64_t>(kMaxSeed)))
      ->excludes(seeds);
  batch->add_option("--jobs,-j", args->jobs, "runs at a time (default: the number of cores)")
      ->check(CLI::Range(1, 4096));
  batch->add_option("--shard", args->shard, "keep every N-th run starting at I (0-based), for job arrays: I/N");
  batch->add_option("--out", args->plan.out_dir,
                    "output folder; run k goes to DIR/<scenario>_s<seed> (default out/batch)");
  batch->add_option("--config", args->config, "run settings passed to every run (YAML)");
  batch->add_flag("--record", args->record, "every run also writes video.mp4");
  batch->add_option("--junit", args->junit, "also write every run's result as JUnit XML (a suite per run)");
  batch->add_flag(
      "--efficiency", args->efficiency,
      "then run each of the batch's runs alone, one at a time, and print the batch's efficiency against them");
  return {batch, [args] { return Batch(*args); }};
}

}  // namespace mexi::cli
