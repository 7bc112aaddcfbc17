// A write that fails, injected into every writer one at a time (docs/reliability.md, "A write
// that fails, writer by writer"): the shim tests/test_utils/fail_writes_shim.cc, preloaded into
// `mexi` (and the ffmpeg it starts), makes every write to a file of the given name fail with
// ENOSPC. Whatever the writer, no file is left under its final name that is not whole, the
// command ends with exit 3 and names the file, and a run's summary says why. A writer that
// wrote straight under the final name would leave a 0-byte file there and fail these tests.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <string>

#include "test_utils/output_folders.h"
#include "test_utils/camera_clip.h"
#include "test_utils/run_mexi.h"
#include "test_utils/run_outputs.h"

namespace {

namespace fs = std::filesystem;
using mexi::testing::FilesNotWhole;
using mexi::testing::MexiResult;
using mexi::testing::ReadBytes;
using mexi::testing::ReadJson;
using mexi::testing::RunMexi;
using mexi::testing::Snapshot;
using mexi::testing::StagingFolders;

const std::string kSource = MEXI_SOURCE_DIR;

fs::path FreshDir(const std::string& name) { return mexi::testing::FreshDir("mexi_write_failures", name); }

// MEXI greets a face that steps in: a trace, speech.wav, state.png, and with --record a video
// with its sound track
constexpr const char* kGreeting = R"(name: greeting
duration: 1.2
actors:
  - name: visitor
    type: face
    texture: "drawn:bob"
    path: [{t: 0, pos: [0.8, 2.5, 0.47]}, {t: 0.4, pos: [0.8, 2.5, 0.47]}, {t: 0.44, pos: [0.8, 0.0, 0.47]}]
)";

std::string Scenario(const fs::path& dir, const char* text = kGreeting) {
  const fs::path path = dir / "scenario.yaml";
  std::ofstream(path) << text;
  return path.string();
}

// `mexi args` with every write to a file whose name starts with `target` failing once the file
// has `after_bytes`
MexiResult RunFailing(const std::string& target, const std::string& args, long after_bytes = 0) {
  // an ASan build's runtime would refuse a library loaded before it
  const char* asan = std::getenv("ASAN_OPTIONS");
  const std::string env = std::string("LD_PRELOAD=") + MEXI_FAIL_WRITES_SHIM + " MEXI_FAIL_WRITES_TO=" + target +
                          " MEXI_FAIL_WRITES_AFTER=" + std::to_string(after_bytes) + " ASAN_OPTIONS='" +
                          (asan != nullptr ? std::string(asan) + ":" : "") + "verify_asan_link_order=0'";
  return RunMexi(args, env);
}

// what every failed writer must leave: whole files only, nothing staged, exit 3 naming the file
// (and the reason, where the writer is told it: a video's encoder is not, its check is)
void ExpectFailedWhole(const MexiResult& r, const fs::path& out, const std::string& file, bool says_why = true) {
  EXPECT_EQ(r.exit_code, 3) << r.output;
  if (says_why) {
    EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
  }
  EXPECT_NE(r.output.find(file), std::string::npos) << r.output;
  EXPECT_EQ(FilesNotWhole(out), "") << r.output;
  EXPECT_TRUE(StagingFolders(out).empty());
}

// a run's summary says what could not be written, and lists only what is there
void ExpectSummarySaysWhy(const fs::path& out, const std::string& file) {
  ASSERT_TRUE(fs::exists(out / "summary.json"));
  const nlohmann::json summary = ReadJson(out / "summary.json");
  const std::string ended = summary["ended"];
  EXPECT_EQ(ended.rfind("could not be completed: cannot write " + (out / file).string(), 0), 0u) << ended;
  EXPECT_FALSE(summary["passed"].get<bool>());
  for (const auto& [key, name] : summary["outputs"].items()) EXPECT_TRUE(fs::exists(out / name.get<std::string>()));
}

struct RunWriter {
  const char* target;  // the start of the file's names (the temporary's and the final one's)
  const char* file;    // its final name
  long after_bytes;    // the writes that fail: from the first (0), or once the file has this many
  bool record;
  bool summary_says_why;  // the summary is written after it fails (not for the files after it)
  const char* name;
};

void PrintTo(const RunWriter& w, std::ostream* os) { *os << w.name; }

class RunWriterTest : public ::testing::TestWithParam<RunWriter> {};

TEST_P(RunWriterTest, AFailedWriteLeavesOnlyWholeFilesAndSaysWhy) {
  const RunWriter w = GetParam();
  if (std::string(w.target) == "video.sound" && std::system("ffmpeg -version >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "no ffmpeg: the video gets no sound track";
  }
  const fs::path dir = FreshDir(std::string("run_") + w.name);
  const fs::path out = dir / "run";
  const auto r = RunFailing(
      w.target, "run " + Scenario(dir) + " --quiet" + (w.record ? " --record" : "") + " --out " + out.string(),
      w.after_bytes);
  ExpectFailedWhole(r, out, (out / w.file).string(), std::string(w.file) != "video.mp4");
  // a trace keeps the whole rows it could write; every other file is whole or not there
  const bool rows_kept = std::string(w.file) == "trace.csv" && w.after_bytes > 0;
  EXPECT_EQ(fs::exists(out / w.file), rows_kept) << r.output;
  if (w.summary_says_why) ExpectSummarySaysWhy(out, w.file);
  if (rows_kept) {
    const nlohmann::json summary = ReadJson(out / "summary.json");
    const std::string trace = ReadBytes(out / "trace.csv");
    EXPECT_EQ(std::count(trace.begin(), trace.end(), '\n'), summary["ticks"].get<int>() + 1);
    EXPECT_LE(trace.size(), static_cast<std::size_t>(w.after_bytes));
  }
}

INSTANTIATE_TEST_SUITE_P(Files, RunWriterTest,
                         ::testing::Values(RunWriter{"trace.csv", "trace.csv", 0, false, true, "trace_first_write"},
                                           RunWriter{"trace.csv", "trace.csv", 20000, false, true, "trace_mid_run"},
                                           RunWriter{"video.partial", "video.mp4", 0, true, true, "video_open"},
                                           RunWriter{"video.partial", "video.mp4", 50000, true, true, "video_mid_run"},
                                           RunWriter{"video.sound", "video.mp4", 0, true, true, "video_sound_mux"},
                                           RunWriter{"speech.wav", "speech.wav", 0, false, true, "speech"},
                                           RunWriter{"speech.wav", "speech.wav", 4000, false, true, "speech_half"},
                                           RunWriter{"state", "state.png", 0, false, true, "plot"},
                                           RunWriter{"state", "state.png", 10000, false, true, "plot_half"},
                                           RunWriter{"summary.json", "summary.json", 0, false, false, "summary"},
                                           RunWriter{"summary.json", "summary.json", 500, false, false, "summary_half"},
                                           RunWriter{"report.html", "report.html", 0, false, false, "report"},
                                           RunWriter{"report.html", "report.html", 2000, false, false, "report_half"}),
                         [](const ::testing::TestParamInfo<RunWriter>& p) { return std::string(p.param.name); });

TEST(WriteFailureTest, TheTraceOfAStartThatFailsAtItsHeaderIsNoTrace) {
  // ENOSPC at the trace's first write: no 0-byte trace.csv, a summary that says why
  const fs::path dir = FreshDir("trace_header");
  const fs::path out = dir / "run";
  const auto r = RunFailing("trace.csv", "run " + Scenario(dir) + " --quiet --out " + out.string());
  ExpectFailedWhole(r, out, "trace.csv");
  EXPECT_FALSE(fs::exists(out / "trace.csv"));
  ExpectSummarySaysWhy(out, "trace.csv");
  EXPECT_EQ(ReadJson(out / "summary.json")["ticks"], 0);
}

TEST(WriteFailureTest, ARunsJUnitFile) {
  const fs::path dir = FreshDir("run_junit");
  const fs::path out = dir / "run";
  for (const long after_bytes : {0L, 300L}) {
    SCOPED_TRACE(after_bytes);
    const auto r = RunFailing("results.xml",
                              "run " + Scenario(dir) + " --quiet --no-speech --out " + out.string() + " --junit " +
                                  (dir / "results.xml").string(),
                              after_bytes);
    ExpectFailedWhole(r, out, "results.xml");
    EXPECT_FALSE(fs::exists(dir / "results.xml"));
    EXPECT_EQ(FilesNotWhole(dir), "");
    EXPECT_TRUE(fs::exists(out / "summary.json")) << "the run itself is whole";
  }
}

TEST(WriteFailureTest, TheSceneLeavesTheRunBeforeAsItWas) {
  // the scene is built before the run starts: a start that fails touches nothing
  const fs::path dir = FreshDir("scene");
  const fs::path out = dir / "run";
  const std::string run = "run " + Scenario(dir) + " --quiet --no-speech --out " + out.string();
  ASSERT_EQ(RunMexi(run).exit_code, 0);
  const auto before = Snapshot(out);
  const auto r = RunFailing("scene.xml", run);
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_TRUE(Snapshot(out) == before) << r.output;
  EXPECT_TRUE(StagingFolders(out).empty());
}

struct BatchWriter {
  const char* target;
  const char* file;  // in the batch's folder
  long after_bytes;
  const char* name;
};

void PrintTo(const BatchWriter& w, std::ostream* os) { *os << w.name; }

class BatchWriterTest : public ::testing::TestWithParam<BatchWriter> {};

TEST_P(BatchWriterTest, AFailedWriteLeavesOnlyWholeFiles) {
  const BatchWriter w = GetParam();
  const fs::path dir = FreshDir(std::string("batch_") + w.name);
  const fs::path out = dir / "batch";
  const auto r = RunFailing(w.target,
                            "batch " + Scenario(dir, "name: short\nduration: 0.4\n") + " --seeds 1 --jobs 1 --junit " +
                                (out / "batch_junit.xml").string() + " --out " + out.string(),
                            w.after_bytes);
  ExpectFailedWhole(r, out, (out / w.file).string());
  EXPECT_FALSE(fs::exists(out / w.file)) << r.output;
  EXPECT_TRUE(fs::exists(out / "short_s1" / "summary.json")) << "the batch's run is whole";
}

INSTANTIATE_TEST_SUITE_P(Files, BatchWriterTest,
                         ::testing::Values(BatchWriter{"batch.json", "batch.json", 0, "batch_json"},
                                           BatchWriter{"batch.json", "batch.json", 100, "batch_json_half"},
                                           BatchWriter{"index.html", "index.html", 0, "index"},
                                           BatchWriter{"index.html", "index.html", 1000, "index_half"},
                                           BatchWriter{"batch_junit", "batch_junit.xml", 0, "junit"},
                                           BatchWriter{"batch_junit", "batch_junit.xml", 300, "junit_half"}),
                         [](const ::testing::TestParamInfo<BatchWriter>& p) { return std::string(p.param.name); });

TEST(WriteFailureTest, PerceiveLeavesTheFolderAsItWas) {
  const fs::path dir = FreshDir("perceive");
  const fs::path out = dir / "perceive";
  const std::string photo = kSource + "/tests/data/small_face_lfw040_2.0m.png";
  const std::string perceive = "perceive " + photo + " --out " + out.string();
  ASSERT_EQ(RunMexi(perceive).exit_code, 0);
  const auto before = Snapshot(out);
  ASSERT_TRUE(before.count("percepts.json") && before.count("small_face_lfw040_2.0m_annotated.png"));
  for (const auto& [target, after_bytes] : {std::pair{"percepts.json", 0L},
                                            {"percepts.json", 20L},
                                            {"small_face_lfw040_2.0m_annotated", 0L},
                                            {"small_face_lfw040_2.0m_annotated", 800L}}) {
    SCOPED_TRACE(std::string(target) + " after " + std::to_string(after_bytes));
    const auto r = RunFailing(target, perceive, after_bytes);
    ExpectFailedWhole(r, out, target);
    EXPECT_TRUE(Snapshot(out) == before) << "a perceive that fails leaves the one before";
  }
}

TEST(WriteFailureTest, GalleryLeavesNoHalfGallery) {
  const fs::path dir = FreshDir("gallery");
  const fs::path out = dir / "gallery";
  const auto r = RunFailing("gallery.json", "gallery --out " + out.string());
  ExpectFailedWhole(r, out, "gallery.json");
  EXPECT_FALSE(fs::exists(out)) << "all or nothing";
}

TEST(WriteFailureTest, LivesRecording) {
  const fs::path dir = FreshDir("live");
  const fs::path out = dir / "live";
  const fs::path clip = mexi::testing::WriteCameraClip(dir / "camera.mp4", 1.0);
  const auto r = RunFailing(
      "video.partial", "live --camera " + clip.string() + " --backend mock --no-speech --record --out " + out.string());
  ExpectFailedWhole(r, out, (out / "video.mp4").string(), false);
  EXPECT_FALSE(fs::exists(out / "video.mp4"));
  ExpectSummarySaysWhy(out, "video.mp4");
}

}  // namespace
