// mexi batch: sharding picks the right runs, children's outcomes are classified, and a batch run
// gives the same trace, byte for byte, at --jobs 1, --jobs 2 and as a plain `mexi run`.

#include "run/batch.h"
#include "run/run_reports.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "test_utils/run_mexi.h"

#include "common/input_error.h"

namespace mexi {
namespace {

namespace fs = std::filesystem;

using Result = mexi::testing::MexiResult;
inline Result Mexi(const std::string& args) { return mexi::testing::RunMexi(args); }

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("mexi_batch_test_" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string Write(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path.string();
}

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// short but not trivial: a ball crosses the eyes' view and a servo moves
constexpr const char* kMovingScene =
    "duration: 0.6\n"
    "seed: 3\n"
    "actors:\n"
    "  - {name: ball, type: ball, color: [0.9, 0.2, 0.2], path: [{t: 0, pos: [1.2, 0.4, 0.45]}, "
    "{t: 0.6, pos: [1.0, -0.3, 0.5]}]}\n"
    "servo_script:\n"
    "  - {t: 0.0, targets: {neck_pan: 0.3}, velocity: 2.0}\n"
    "expect:\n"
    "  - {event: 't >= 0.2', name: later}\n";

TEST(BatchTest, ParseShard) {
  const Shard s = ParseShard("3/16");
  EXPECT_EQ(s.index, 3);
  EXPECT_EQ(s.count, 16);
  EXPECT_EQ(ParseShard("0/1").count, 1);
  for (const char* bad : {"16/16", "1", "/2", "1/", "-1/2", "0/0", "a/b", "1/2/3", " 1/2", "99999999999/2"}) {
    EXPECT_THROW(ParseShard(bad), InputError) << bad;
  }
}

TEST(BatchTest, ShardsPartitionTheRuns) {
  const fs::path dir = TempDir("shards");
  BatchPlan plan;
  for (const char* name : {"a", "b", "c"}) {
    plan.scenario_files.push_back(Write(dir / (std::string(name) + ".yaml"), "duration: 0.4\n"));
  }
  plan.seeds = {1, 2};
  plan.out_dir = (dir / "out").string();

  const std::vector<BatchRun> all = ExpandRuns(plan);
  ASSERT_EQ(all.size(), 6u);
  EXPECT_EQ(all[0].scenario_name, "a");
  EXPECT_EQ(all[0].seed, 1u);
  EXPECT_EQ(all[1].seed, 2u);
  EXPECT_EQ(all[5].scenario_name, "c");
  EXPECT_EQ(all[3].out_dir, (dir / "out" / "b_s2").string());

  // shard 1/4 keeps runs 1 and 5: a seed 2 and c seed 2
  plan.shard = ParseShard("1/4");
  const std::vector<BatchRun> one = ExpandRuns(plan);
  ASSERT_EQ(one.size(), 2u);
  EXPECT_EQ(one[0].scenario_name, "a");
  EXPECT_EQ(one[0].seed, 2u);
  EXPECT_EQ(one[1].scenario_name, "c");
  EXPECT_EQ(one[1].seed, 2u);

  // every run in exactly one shard, for a count that does not divide the runs
  std::multiset<std::string> seen;
  for (int i = 0; i < 4; ++i) {
    plan.shard = {i, 4};
    for (const auto& r : ExpandRuns(plan)) seen.insert(r.out_dir);
  }
  ASSERT_EQ(seen.size(), all.size());
  for (const auto& r : all) EXPECT_EQ(seen.count(r.out_dir), 1u) << r.out_dir;

  // more shards than runs: the extra shards are empty, not an error
  plan.shard = {7, 8};
  EXPECT_TRUE(ExpandRuns(plan).empty());
}

TEST(BatchTest, LongestRunsStartFirstTiesInRunOrder) {
  std::vector<BatchRun> runs(5);
  const double durations_s[] = {10, 60, 10, 70, 60};
  for (std::size_t i = 0; i < runs.size(); ++i) runs[i].duration_s = durations_s[i];
  EXPECT_EQ(LongestFirst(runs), (std::vector<std::size_t>{3, 1, 4, 0, 2}));
}

TEST(BatchTest, EfficiencyIsTheBatchAgainstJobsSingleRuns) {  // 210 s simulated in 10 s wall = 21x; two cores of 12x
                                                              // alone would give 24x
  EXPECT_DOUBLE_EQ(BatchEfficiency(210.0, 10.0, 2, 12.0), 0.875);
  EXPECT_DOUBLE_EQ(BatchEfficiency(210.0, 10.0, 1, 21.0), 1.0);
  EXPECT_EQ(BatchEfficiency(210.0, 0.0, 2, 12.0), 0.0);
  EXPECT_EQ(BatchEfficiency(210.0, 10.0, 2, 0.0), 0.0);
}

TEST(BatchTest, EfficiencyFlagRunsEveryRunAloneAndLeavesNoFolder) {
  const fs::path dir = TempDir("efficiency");
  const std::string scene = Write(dir / "moving.yaml", kMovingScene);
  const Result r = Mexi("batch " + scene + " --seed 1 --seed 2 --jobs 2 --efficiency --out " + (dir / "b").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("efficiency "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(2 jobs x "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the 2 runs alone)"), std::string::npos) << r.output;
  for (const auto& e : fs::directory_iterator(dir / "b")) {
    EXPECT_NE(e.path().filename().string().rfind(".alone", 0), 0u) << "the runs alone were left: " << e.path();
  }
  const std::string json = ReadAll(dir / "b" / "batch.json");
  EXPECT_NE(json.find("\"single_rtf\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"runs_alone\": 2"), std::string::npos) << json;
  EXPECT_NE(json.find("\"efficiency\""), std::string::npos) << json;
}

TEST(BatchTest, DefaultSeedIsTheScenarios) {
  const fs::path dir = TempDir("default_seed");
  BatchPlan plan;
  plan.scenario_files = {Write(dir / "s.yaml", "name: named\nduration: 0.4\nseed: 42\n")};
  plan.out_dir = (dir / "out").string();
  const auto runs = ExpandRuns(plan);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].seed, 42u);
  EXPECT_EQ(runs[0].out_dir, (dir / "out" / "named_s42").string());
}

TEST(BatchTest, BadScenarioOrCollidingOutputsAreBadInput) {
  const fs::path dir = TempDir("bad");
  BatchPlan plan;
  plan.scenario_files = {(dir / "missing.yaml").string()};
  EXPECT_THROW(ExpandRuns(plan), InputError);
  const std::string s = Write(dir / "s.yaml", "duration: 0.4\n");
  plan.scenario_files = {s, s};
  EXPECT_THROW(ExpandRuns(plan), InputError);
}

TEST(BatchTest, CrashedChildIsReportedAsCrashed) {
  const fs::path dir = TempDir("crash");
  // stands in for mexi: the first run dies of SIGSEGV, the second fails, the fourth cannot write
  // its outputs (exit 3), the third passes
  const std::string fake = Write(dir / "fake_mexi.sh",
                                 "#!/bin/sh\n"
                                 "case \"$4\" in 1) kill -SEGV $$ ;; 2) exit 1 ;; 4) exit 3 ;; *) exit 0 ;; esac\n");
  ::chmod(fake.c_str(), 0755);
  std::vector<BatchRun> runs;
  for (std::uint64_t seed : {1, 2, 3, 4}) {
    runs.push_back({"x.yaml", "x", seed, 1.0, (dir / ("x_s" + std::to_string(seed))).string()});
  }
  BatchOptions options;
  options.mexi_binary = fake;
  options.jobs = 2;
  const auto results = RunBatch(runs, options);
  ASSERT_EQ(results.size(), 4u);
  EXPECT_EQ(results[0].outcome, RunOutcome::kCrashed);
  EXPECT_EQ(OutcomeText(results[0]), "crashed (SIGSEGV)");
  EXPECT_EQ(results[1].outcome, RunOutcome::kFailed);
  EXPECT_EQ(results[2].outcome, RunOutcome::kOk);
  EXPECT_EQ(results[3].outcome, RunOutcome::kIncomplete);
  EXPECT_EQ(OutcomeText(results[3]), "incomplete");
  EXPECT_EQ(BatchExitCode(results), 1);
  EXPECT_EQ(BatchExitCode({results[2]}), 0);
  const std::string table = FormatBatchTable(results, 1.0);
  EXPECT_NE(table.find("crashed (SIGSEGV)"), std::string::npos) << table;
  EXPECT_NE(table.find("incomplete"), std::string::npos) << table;
  EXPECT_NE(table.find("1 of 4 runs ok"), std::string::npos) << table;
}

TEST(BatchTest, JobsOneJobsTwoAndPlainRunGiveTheSameTraces) {
  const fs::path dir = TempDir("determinism");
  const std::string scene = Write(dir / "moving.yaml", kMovingScene);
  const std::string seeds = " --seed 1 --seed 2 ";
  const Result one = Mexi("batch " + scene + seeds + "--jobs 1 --out " + (dir / "j1").string());
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const Result two = Mexi("batch " + scene + seeds + "--jobs 2 --out " + (dir / "j2").string());
  ASSERT_EQ(two.exit_code, 0) << two.output;
  const Result plain = Mexi("run " + scene + " --seed 2 --quiet --out " + (dir / "plain").string());
  ASSERT_EQ(plain.exit_code, 0) << plain.output;

  EXPECT_NE(one.output.find("moving"), std::string::npos) << one.output;
  EXPECT_NE(one.output.find("1/1"), std::string::npos) << "expectations passed/total: " << one.output;
  for (const char* run : {"moving_s1", "moving_s2"}) {
    const std::string a = ReadAll(dir / "j1" / run / "trace.csv");
    ASSERT_FALSE(a.empty()) << run;
    EXPECT_EQ(a, ReadAll(dir / "j2" / run / "trace.csv")) << run << ": --jobs 1 and --jobs 2 differ";
  }
  EXPECT_EQ(ReadAll(dir / "j1" / "moving_s2" / "trace.csv"), ReadAll(dir / "plain" / "trace.csv"))
      << "a batch run differs from a plain mexi run";
  EXPECT_TRUE(fs::exists(dir / "j1" / "batch.json"));
}

TEST(BatchTest, ExitCodes) {
  const fs::path dir = TempDir("exit_codes");
  const std::string failing =
      Write(dir / "failing.yaml", "duration: 0.4\nexpect:\n  - {event: 't >= 5', name: never}\n");
  const Result failed = Mexi("batch " + failing + " --out " + (dir / "out").string());
  EXPECT_EQ(failed.exit_code, 1) << failed.output;
  EXPECT_NE(failed.output.find("FAIL"), std::string::npos) << failed.output;
  EXPECT_NE(failed.output.find("0/1"), std::string::npos) << failed.output;

  EXPECT_EQ(Mexi("batch " + (dir / "nowhere.yaml").string()).exit_code, 2);
  const Result shard = Mexi("batch " + failing + " --shard 2/2");
  EXPECT_EQ(shard.exit_code, 2) << shard.output;
  EXPECT_NE(shard.output.find("--shard"), std::string::npos) << shard.output;
  EXPECT_EQ(Mexi("batch " + failing + " --seeds 2 --seed 3").exit_code, 2) << "--seeds and --seed exclude each other";
}

}  // namespace
}  // namespace mexi

namespace mexi {
namespace {

// a batch's result as a child would leave it, without running one
BatchResult Finished(const std::string& name, RunOutcome outcome, const fs::path& out_dir) {
  BatchResult r;
  r.run.scenario_name = name;
  r.run.scenario_file = name + ".yaml";
  r.run.seed = 7;
  r.run.out_dir = out_dir.string();
  r.outcome = outcome;
  r.exit_code = outcome == RunOutcome::kOk ? 0 : 2;
  r.wall_s = 1.5;
  r.simulated_s = 3.0;
  r.expectations_passed = 2;
  r.expectations_total = 3;
  return r;
}

TEST(BatchOutputsTest, BatchJsonHasTheShardEveryRunAndTheEfficiencyWhenMeasured) {
  const fs::path dir = TempDir("json");
  const std::vector<BatchResult> results = {Finished("a", RunOutcome::kOk, dir / "a_s7"),
                                            Finished("b", RunOutcome::kBadInput, dir / "b_s7")};
  const nlohmann::json plain = BatchJson(Shard{1, 4}, results, 9.0, std::nullopt);
  EXPECT_EQ(plain["shard"]["index"], 1);
  EXPECT_EQ(plain["shard"]["count"], 4);
  EXPECT_FALSE(plain.contains("efficiency"));
  ASSERT_EQ(plain["runs"].size(), 2u);
  EXPECT_EQ(plain["runs"][0]["result"], "ok");
  EXPECT_EQ(plain["runs"][1]["result"], "bad input");
  EXPECT_EQ(plain["runs"][1]["exit_code"], 2);
  EXPECT_EQ(plain["runs"][0]["simulated_s"], 3.0);
  EfficiencyFigures figures;
  figures.efficiency = 0.8;
  figures.jobs = 2;
  EXPECT_EQ(BatchJson(Shard{}, results, 9.0, figures)["efficiency"]["jobs"], 2);
}

TEST(BatchOutputsTest, AShardsFilesAreNamedForItInASharedFolder) {
  EXPECT_EQ(ShardFileName("index", ".html", Shard{}), "index.html");
  EXPECT_EQ(ShardFileName("batch", ".json", Shard{2, 3}), "batch_shard2of3.json");
}

TEST(BatchOutputsTest, AChildWithoutAVerdictIsReportedWithItsLogsLastLines) {
  const fs::path dir = TempDir("reports");
  fs::create_directories(dir / "b_s7");
  Write(dir / "b_s7" / "run.log", "starting\nb.yaml:3: unknown key 'wobble'\n");
  const std::vector<RunReport> reports = ReportsOfBatch({Finished("b", RunOutcome::kBadInput, dir / "b_s7")});
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_FALSE(reports[0].ok);
  EXPECT_EQ(reports[0].result, "bad input");
  EXPECT_EQ(reports[0].seed, 7u);
  EXPECT_NE(reports[0].message.find("unknown key 'wobble'"), std::string::npos) << reports[0].message;
}

TEST(BatchOutputsTest, ShardsShareTheBatchsFolderLock) {
  const fs::path dir = TempDir("lock") / "batch";
  const FolderLock first = LockBatchFolder(dir.string());
  EXPECT_NO_THROW(LockBatchFolder(dir.string()));  // another shard of the same job array
}

}  // namespace
}  // namespace mexi
