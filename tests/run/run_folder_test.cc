// A run's folder holds one run (docs/outputs.md, "What a reader can rely on"): a run killed with
// SIGKILL at any point leaves the run before it untouched (or nothing, where there was none)
// beside its staging folder, which the next run removes and says so; a second writer into a
// folder in use is refused at once (exit 2) naming the first one's PID, and the first one's
// folder is whole. The points are the test hooks MEXI_TEST_KILL_AT and MEXI_TEST_STOP_AT
// (src/outputs/kill_point.h): the process raises SIGKILL or SIGSTOP there, so nothing is timed.

#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <thread>

#include "test_utils/output_folders.h"
#include "test_utils/run_mexi.h"
#include "test_utils/run_outputs.h"

namespace {

namespace fs = std::filesystem;
using mexi::testing::FilesNotWhole;
using mexi::testing::MexiProcess;
using mexi::testing::ReadBytes;
using mexi::testing::ReadJson;
using mexi::testing::RunMexi;
using mexi::testing::Snapshot;
using mexi::testing::StagingFolders;

fs::path FreshDir(const std::string& name) { return mexi::testing::FreshDir("mexi_run_folder", name); }

// the run before: short, silent
constexpr const char* kShort = "name: short\nduration: 0.4\n";
// the run killed: a face steps in and MEXI greets it (speech.wav, and the video's sound track)
constexpr const char* kGreeting = R"(name: greeting
duration: 1.2
actors:
  - name: visitor
    type: face
    texture: "drawn:bob"
    path: [{t: 0, pos: [0.8, 2.5, 0.47]}, {t: 0.4, pos: [0.8, 2.5, 0.47]}, {t: 0.44, pos: [0.8, 0.0, 0.47]}]
)";

fs::path WriteScenario(const fs::path& dir, const std::string& name, const std::string& text) {
  const fs::path path = dir / (name + ".yaml");
  std::ofstream(path) << text;
  return path;
}

// the names that differ between two snapshots (their bytes would flood the log)
std::string Differences(const std::map<std::string, std::string>& want, const std::map<std::string, std::string>& got) {
  std::string diff;
  for (const auto& [name, bytes] : want) {
    const auto it = got.find(name);
    if (it == got.end())
      diff += "missing " + name + "\n";
    else if (it->second != bytes)
      diff += "changed " + name + "\n";
  }
  for (const auto& [name, bytes] : got) {
    if (!want.count(name)) diff += "added " + name + "\n";
  }
  return diff;
}

std::size_t Lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// the folder is one run's: the summary's scenario and ticks are the trace's
void ExpectOneRun(const fs::path& out, const std::string& scenario) {
  ASSERT_TRUE(fs::exists(out / "summary.json")) << out;
  const nlohmann::json summary = ReadJson(out / "summary.json");
  EXPECT_EQ(summary["scenario"], scenario);
  EXPECT_EQ(Lines(ReadBytes(out / "trace.csv")), summary["ticks"].get<std::size_t>() + 1) << "rows and header";
  EXPECT_EQ(FilesNotWhole(out), "");
  EXPECT_TRUE(StagingFolders(out).empty());
}

struct KillAt {
  const char* point;
  bool record;  // with a video (the video's points need one)
  const char* name;
};

void PrintTo(const KillAt& at, std::ostream* os) { *os << at.point << (at.record ? " --record" : ""); }

class KillTest : public ::testing::TestWithParam<KillAt> {};

TEST_P(KillTest, LeavesThePreviousRunAsItWasAndTheNextRunRemovesTheLeftover) {
  const KillAt at = GetParam();
  const fs::path dir = FreshDir(std::string("kill_") + at.name);
  const fs::path out = dir / "run";
  const std::string short_run = "run " + WriteScenario(dir, "short", kShort).string() + " --quiet --no-speech --out ";
  const auto before_run = RunMexi(short_run + out.string());
  ASSERT_EQ(before_run.exit_code, 0) << before_run.output;
  const auto before = Snapshot(out);
  ASSERT_TRUE(before.count("report.html") && before.count("trace.csv")) << before_run.output;

  const fs::path log = dir / "killed.log";
  MexiProcess killed("run " + WriteScenario(dir, "greeting", kGreeting).string() + " --quiet" +
                         (at.record ? " --record" : "") + " --out " + out.string(),
                     log.string(), {std::string("MEXI_TEST_KILL_AT=") + at.point});
  ASSERT_EQ(killed.Wait(), -SIGKILL) << ReadBytes(log);
  EXPECT_EQ(Differences(before, Snapshot(out)), "") << "the run before is as it was";
  const auto leftovers = StagingFolders(out);
  ASSERT_EQ(leftovers.size(), 1u);

  const auto next = RunMexi(short_run + out.string());
  EXPECT_EQ(next.exit_code, 0) << next.output;
  EXPECT_NE(next.output.find("removed " + leftovers[0].string()), std::string::npos) << next.output;
  ExpectOneRun(out, "short");
}

INSTANTIATE_TEST_SUITE_P(
    Points, KillTest,
    ::testing::Values(KillAt{"locked", false, "startup_locked"}, KillAt{"assembled", false, "startup_scene_built"},
                      KillAt{"first_tick", false, "first_tick"}, KillAt{"tick:12", false, "mid_trace"},
                      KillAt{"tick:12", true, "mid_video"}, KillAt{"speech", true, "final_speech"},
                      KillAt{"video", true, "final_video_sound"}, KillAt{"plot", true, "final_plot"},
                      KillAt{"summary", true, "final_summary"}, KillAt{"report", true, "final_report"},
                      KillAt{"swap", true, "before_the_swap"}),
    [](const ::testing::TestParamInfo<KillAt>& p) { return std::string(p.param.name); });

TEST(KillTest, WithNoRunBeforeLeavesNothing) {
  const fs::path dir = FreshDir("kill_nothing_before");
  const fs::path out = dir / "run";
  MexiProcess killed("run " + WriteScenario(dir, "greeting", kGreeting).string() + " --quiet --out " + out.string(),
                     (dir / "killed.log").string(), {"MEXI_TEST_KILL_AT=tick:12"});
  ASSERT_EQ(killed.Wait(), -SIGKILL) << ReadBytes(dir / "killed.log");
  EXPECT_FALSE(fs::exists(out));
  ASSERT_EQ(StagingFolders(out).size(), 1u);
  const auto next =
      RunMexi("run " + WriteScenario(dir, "short", kShort).string() + " --quiet --no-speech --out " + out.string());
  EXPECT_EQ(next.exit_code, 0) << next.output;
  EXPECT_NE(next.output.find("removed "), std::string::npos) << next.output;
  ExpectOneRun(out, "short");
}

TEST(KillTest, JustAfterTheSwapLeavesTheNewRunWhole) {
  const fs::path dir = FreshDir("kill_after_swap");
  const fs::path out = dir / "run";
  const std::string short_run = "run " + WriteScenario(dir, "short", kShort).string() + " --quiet --no-speech --out ";
  ASSERT_EQ(RunMexi(short_run + out.string()).exit_code, 0);
  MexiProcess killed(
      "run " + WriteScenario(dir, "greeting", kGreeting).string() + " --quiet --record --out " + out.string(),
      (dir / "killed.log").string(), {"MEXI_TEST_KILL_AT=swapped"});
  ASSERT_EQ(killed.Wait(), -SIGKILL) << ReadBytes(dir / "killed.log");
  // the old run is the leftover now, under the staging folder's name
  const auto leftovers = StagingFolders(out);
  ASSERT_EQ(leftovers.size(), 1u);
  EXPECT_EQ(ReadJson(leftovers[0] / "summary.json")["scenario"], "short");
  {
    SCOPED_TRACE("the new run, whole");
    const nlohmann::json summary = ReadJson(out / "summary.json");
    EXPECT_EQ(summary["scenario"], "greeting");
    EXPECT_EQ(summary["ended"], "completed");
    EXPECT_EQ(Lines(ReadBytes(out / "trace.csv")), summary["ticks"].get<std::size_t>() + 1);
    for (const char* file : {"report.html", "state.png", "speech.wav", "video.mp4", "scene.xml"}) {
      EXPECT_TRUE(fs::exists(out / file)) << file;
    }
    EXPECT_EQ(FilesNotWhole(out), "");
  }
  const auto next = RunMexi(short_run + out.string());
  EXPECT_EQ(next.exit_code, 0) << next.output;
  EXPECT_NE(next.output.find("removed " + leftovers[0].string()), std::string::npos) << next.output;
  ExpectOneRun(out, "short");
}

// ------------------------------------------------------------------------------------------
// two writers

// waits until `pid` is stopped (it raised SIGSTOP at a MEXI_TEST_STOP_AT point)
bool WaitUntilStopped(pid_t pid) {
  for (int i = 0; i < 1200; ++i) {
    const std::string stat = ReadBytes("/proc/" + std::to_string(pid) + "/stat");
    const std::size_t paren = stat.rfind(')');
    if (paren != std::string::npos && paren + 2 < stat.size() && stat[paren + 2] == 'T') return true;
    if (stat.empty()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

// the PID on the first line of a folder's lock file (`<parent>/.<name>.lock`), or -1
pid_t LockHolder(const fs::path& out) {
  std::ifstream in(out.parent_path() / ("." + out.filename().string() + ".lock"));
  long pid = -1;
  in >> pid;
  return static_cast<pid_t>(pid);
}

// waits for the lock of `out` to be held by a process that is stopped; its PID, or -1
pid_t WaitForStoppedHolder(const fs::path& out) {
  for (int i = 0; i < 1200; ++i) {
    const pid_t pid = LockHolder(out);
    if (pid > 0 && WaitUntilStopped(pid)) return pid;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return -1;
}

pid_t ParentOf(pid_t pid) {
  std::smatch m;
  const std::string status = ReadBytes("/proc/" + std::to_string(pid) + "/status");
  return std::regex_search(status, m, std::regex("PPid:\\s+(\\d+)")) ? std::stoi(m[1]) : -1;
}

TEST(TwoWritersTest, ASecondRunIntoAFolderInUseIsRefusedNamingTheFirst) {
  const fs::path dir = FreshDir("two_runs");
  const fs::path out = dir / "run";
  const fs::path log = dir / "first.log";
  MexiProcess first("run " + WriteScenario(dir, "greeting", kGreeting).string() + " --quiet --out " + out.string(),
                    log.string(), {"MEXI_TEST_STOP_AT=first_tick"});
  ASSERT_TRUE(WaitUntilStopped(first.pid())) << ReadBytes(log);
  const auto second = RunMexi("run " + WriteScenario(dir, "short", kShort).string() + " --quiet --out " + out.string());
  EXPECT_EQ(second.exit_code, 2) << second.output;
  EXPECT_NE(second.output.find("in use by pid " + std::to_string(first.pid())), std::string::npos) << second.output;
  EXPECT_EQ(Lines(second.output), 1u) << second.output;
  // the first one was never disturbed
  first.Signal(SIGCONT);
  EXPECT_EQ(first.Wait(), 0) << ReadBytes(log);
  ExpectOneRun(out, "greeting");
  // and it said where it wrote
  EXPECT_NE(ReadBytes(log).find("writing in " + (dir / ".run.staging-").string()), std::string::npos) << ReadBytes(log);
}

TEST(TwoWritersTest, ALockLeftByADeadProcessIsNoLock) {
  const fs::path dir = FreshDir("dead_holder");
  const fs::path out = dir / "run";
  // a lock file whose holder is gone: no flock on it, a PID that does not run
  std::ofstream(dir / ".run.lock") << "999999999 mexi run gone.yaml\n";
  const auto r = RunMexi("run " + WriteScenario(dir, "short", kShort).string() + " --quiet --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  ExpectOneRun(out, "short");
  EXPECT_FALSE(fs::exists(dir / ".run.lock")) << "the last holder takes the lock file away";
}

constexpr const char* kBatchScenario = "name: batched\nduration: 0.6\n";

TEST(TwoWritersTest, ARunIntoABatchsRunFolderIsRefusedNamingTheBatchsRun) {
  const fs::path dir = FreshDir("batch_then_run");
  const fs::path batch_out = dir / "batch";
  const fs::path run_out = batch_out / "batched_s1";
  const fs::path scenario = WriteScenario(dir, "batched", kBatchScenario);
  MexiProcess batch("batch " + scenario.string() + " --seeds 1 --jobs 1 --out " + batch_out.string(),
                    (dir / "batch.log").string(), {"MEXI_TEST_STOP_AT=first_tick"});
  const pid_t child = WaitForStoppedHolder(run_out);
  ASSERT_GT(child, 0) << ReadBytes(dir / "batch.log");
  EXPECT_EQ(ParentOf(child), batch.pid());
  const auto run = RunMexi("run " + scenario.string() + " --quiet --seed 1 --out " + run_out.string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("in use by pid " + std::to_string(child)), std::string::npos) << run.output;
  // nor may a run take the batch's whole folder from under it
  const auto whole = RunMexi("run " + scenario.string() + " --quiet --out " + batch_out.string());
  EXPECT_EQ(whole.exit_code, 2) << whole.output;
  EXPECT_NE(whole.output.find("in use by pid " + std::to_string(batch.pid())), std::string::npos) << whole.output;
  kill(child, SIGCONT);
  EXPECT_EQ(batch.Wait(), 0) << ReadBytes(dir / "batch.log");
  ExpectOneRun(run_out, "batched");
  EXPECT_TRUE(fs::exists(run_out / "run.log")) << "the batch's log is carried into the run's new folder";
  EXPECT_TRUE(nlohmann::json::accept(ReadBytes(batch_out / "batch.json")));
}

TEST(TwoWritersTest, ABatchWhoseRunFolderIsInUseReportsItsHolder) {
  const fs::path dir = FreshDir("run_then_batch");
  const fs::path batch_out = dir / "batch";
  const fs::path run_out = batch_out / "batched_s1";
  const fs::path scenario = WriteScenario(dir, "batched", kBatchScenario);
  MexiProcess run("run " + scenario.string() + " --quiet --seed 1 --out " + run_out.string(),
                  (dir / "run.log").string(), {"MEXI_TEST_STOP_AT=first_tick"});
  ASSERT_TRUE(WaitUntilStopped(run.pid())) << ReadBytes(dir / "run.log");
  const auto batch = RunMexi("batch " + scenario.string() + " --seeds 1 --jobs 1 --out " + batch_out.string());
  EXPECT_EQ(batch.exit_code, 2) << batch.output;
  EXPECT_NE(batch.output.find("in use by pid " + std::to_string(run.pid())), std::string::npos) << batch.output;
  run.Signal(SIGCONT);
  EXPECT_EQ(run.Wait(), 0) << ReadBytes(dir / "run.log");
  ExpectOneRun(run_out, "batched");
}

TEST(TwoWritersTest, ABatchIntoAFolderARunWritesIsRefused) {
  const fs::path dir = FreshDir("run_then_batch_folder");
  const fs::path out = dir / "shared";
  const fs::path scenario = WriteScenario(dir, "batched", kBatchScenario);
  MexiProcess run("run " + scenario.string() + " --quiet --out " + out.string(), (dir / "run.log").string(),
                  {"MEXI_TEST_STOP_AT=first_tick"});
  ASSERT_TRUE(WaitUntilStopped(run.pid())) << ReadBytes(dir / "run.log");
  const auto batch = RunMexi("batch " + scenario.string() + " --seeds 1 --out " + out.string());
  EXPECT_EQ(batch.exit_code, 2) << batch.output;
  EXPECT_NE(batch.output.find("in use by pid " + std::to_string(run.pid())), std::string::npos) << batch.output;
  run.Signal(SIGCONT);
  EXPECT_EQ(run.Wait(), 0) << ReadBytes(dir / "run.log");
  ExpectOneRun(out, "batched");
}

TEST(TwoWritersTest, TheShardsOfABatchShareTheirFolder) {
  const fs::path dir = FreshDir("shards");
  const fs::path out = dir / "batch";
  const fs::path scenario = WriteScenario(dir, "batched", kBatchScenario);
  MexiProcess first("batch " + scenario.string() + " --seeds 2 --shard 0/2 --out " + out.string(),
                    (dir / "first.log").string(), {"MEXI_TEST_STOP_AT=first_tick"});
  const pid_t child = WaitForStoppedHolder(out / "batched_s1");
  ASSERT_GT(child, 0) << ReadBytes(dir / "first.log");
  const auto second = RunMexi("batch " + scenario.string() + " --seeds 2 --shard 1/2 --out " + out.string());
  EXPECT_EQ(second.exit_code, 0) << second.output;
  kill(child, SIGCONT);
  EXPECT_EQ(first.Wait(), 0) << ReadBytes(dir / "first.log");
  ExpectOneRun(out / "batched_s1", "batched");
  ExpectOneRun(out / "batched_s2", "batched");
  EXPECT_FALSE(fs::exists(dir / ".batch.lock")) << "the last shard takes the lock file away";
}

TEST(TwoWritersTest, ARunSaysWhereItWritesSoThatItsTraceCanBeWatched) {
  const fs::path dir = FreshDir("watch");
  const fs::path out = dir / "run";
  const fs::path log = dir / "run.log";
  MexiProcess run(
      "run " + WriteScenario(dir, "greeting", kGreeting).string() + " --quiet --no-speech --out " + out.string(),
      log.string(), {"MEXI_TEST_STOP_AT=tick:10"});
  ASSERT_TRUE(WaitUntilStopped(run.pid())) << ReadBytes(log);
  std::smatch m;
  const std::string said = ReadBytes(log);
  ASSERT_TRUE(std::regex_search(said, m, std::regex("writing in (\\S+), which takes the place of (\\S+) when")))
      << said;
  EXPECT_EQ(m[2].str(), out.string());
  // the header and ticks 0..10, while the folder itself does not exist yet
  EXPECT_EQ(Lines(ReadBytes(fs::path(m[1].str()) / "trace.csv.part")), 12u);
  EXPECT_FALSE(fs::exists(out));
  run.Signal(SIGCONT);
  EXPECT_EQ(run.Wait(), 0) << ReadBytes(log);
  ExpectOneRun(out, "greeting");
}

}  // namespace
