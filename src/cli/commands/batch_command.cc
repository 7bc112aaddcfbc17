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
#include "run/run_reports.h"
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

// index.html (index_shard<I>of<N>.html in a job array's shared folder), and the JUnit file
void WriteReports(const BatchArgs& a, const std::vector<BatchResult>& results, double wall_s) {
  const std::vector<RunReport> reports = ReportsOfBatch(results);
  WriteWholeFile(std::filesystem::path(a.plan.out_dir) / ShardFileName("index", ".html", a.plan.shard),
                 BatchHtml(reports, a.plan.out_dir, wall_s));
  if (!a.junit.empty()) WriteWholeFile(a.junit, JUnitXml(reports));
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
  WriteWholeFile(std::filesystem::path(a.plan.out_dir) / ShardFileName("batch", ".json", a.plan.shard),
                 BatchJson(a.plan.shard, results, wall_s, efficiency).dump(2) + "\n");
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
