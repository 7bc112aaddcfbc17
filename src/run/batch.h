#pragma once
// Batch runs (docs/batch.md): scenarios x seeds expanded into runs, every I-th of N kept for a
// cluster's job array, each run a child process of the same `mexi` binary (`mexi run ... --quiet`),
// at most `jobs` at a time, and one summary table from the children's exit codes and summary.json.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "outputs/output_folder.h"

namespace mexi {

/// Keep runs whose index k (in expansion order) has k % count == index.
struct Shard {
  int index = 0;
  int count = 1;
};

/// Parses "I/N" (0 <= I < N). @throws InputError naming `--shard` and what is wrong.
Shard ParseShard(const std::string& text);

struct BatchRun {
  std::string scenario_file;
  std::string scenario_name;
  std::uint64_t seed = 0;
  double duration_s = 0;  // simulated seconds, from the scenario
  std::string out_dir;    // <out>/<scenario name>_s<seed>
};

struct BatchPlan {
  std::vector<std::string> scenario_files;
  std::vector<std::uint64_t> seeds;  // empty: each scenario's own seed
  Shard shard;
  std::string out_dir = "out/batch";
};

/// Loads every scenario (so bad files fail before anything runs), expands scenario x seed in
/// that order and keeps the shard's runs. @throws InputError for a bad scenario file or two runs
/// that would share an output folder.
std::vector<BatchRun> ExpandRuns(const BatchPlan& plan);

/// The child's exit: 0 ok, 1 failed, 2 bad input, 3 incomplete (an output could not be written),
/// a signal (crashed), anything else or not started (error).
enum class RunOutcome { kOk, kFailed, kBadInput, kIncomplete, kCrashed, kError };

struct BatchResult {
  BatchRun run;
  RunOutcome outcome = RunOutcome::kError;
  int exit_code = -1;                 // when it exited
  int signal = 0;                     // when it was killed by a signal
  double wall_s = 0;                  // the child process, start to exit (includes loading the model)
  std::optional<double> simulated_s;  // from summary.json (ticks / 25 Hz is not assumed)
  int expectations_passed = 0;
  int expectations_total = 0;
  bool has_summary = false;
};

struct BatchOptions {
  std::string mexi_binary = "/proc/self/exe";
  int jobs = 1;                         // children at a time
  std::vector<std::string> extra_args;  // passed to every `mexi run` (e.g. --config FILE)
};

/// The order runs are started in: the longest (simulated) first, ties in run order.
std::vector<std::size_t> LongestFirst(const std::vector<BatchRun>& runs);

/// Runs every run as a child process, at most options.jobs at a time, the longest first;
/// results in run order.
/// A child's stdout and stderr go to <run out_dir>/run.log.
std::vector<BatchResult> RunBatch(const std::vector<BatchRun>& runs, const BatchOptions& options);

/// How much of `jobs` single runs' speed the batch got: (simulated_s / wall_s) divided by
/// (jobs x the real-time factor of its runs alone, one at a time). 1 is every core as fast as a
/// run alone; 0 when any figure is missing.
double BatchEfficiency(double simulated_s, double wall_s, int jobs, double single_rtf);

/// ok / FAIL / bad input / incomplete / crashed (SIGSEGV) / exit N.
std::string OutcomeText(const BatchResult& result);

/// The summary table, one row per run plus a totals line.
std::string FormatBatchTable(const std::vector<BatchResult>& results, double batch_wall_s);

/// 0 all ok, 2 if any run had bad input, else 1 if any failed or crashed.
int BatchExitCode(const std::vector<BatchResult>& results);

/// The batch against the same runs alone, run again after it on the same machine.
struct EfficiencyFigures {
  double batch_rtf = 0;
  int jobs = 0;
  double single_rtf = 0;  // the runs alone: their simulated seconds over their wall seconds
  int runs = 0;
  double efficiency = 0;
};

/// Runs the batch's runs again, one at a time, each as a single `mexi run` would run (both
/// threads for the eyes), in <out_dir>/.alone (removed after); none when any did not complete.
std::optional<EfficiencyFigures> MeasureEfficiency(const std::vector<BatchResult>& results, BatchOptions options,
                                                   double wall_s, const std::string& out_dir);

/// batch.json: the shard, the wall time, the efficiency when measured, and a row per run.
nlohmann::json BatchJson(const Shard& shard, const std::vector<BatchResult>& results, double wall_s,
                         const std::optional<EfficiencyFigures>& efficiency);

/// `<stem><ext>`, or `<stem>_shard<I>of<N><ext>` in a job array's shared folder (one file per shard).
std::string ShardFileName(const std::string& stem, const std::string& ext, const Shard& shard);

/// The batch's folder, locked shared with the other shards of a job array: a run into the folder
/// itself (which would swap it away under the batch) is refused while the batch runs, and so is
/// the batch while such a run writes it; each run's own folder is locked by the run.
/// @throws InputError when the folder cannot be made or another writer holds it.
FolderLock LockBatchFolder(const std::string& out_dir);

}  // namespace mexi
