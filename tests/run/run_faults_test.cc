// Faults a run must not hide: a full disk ends it with exit code 3 and leaves every
// output whole or absent; a failed start leaves the output folder as it was; a start removes
// the outputs of an earlier run that this one does not write; a servo controller that goes
// away mid-run fails it, and one that comes back is counted.

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "test_utils/output_folders.h"
#include "test_utils/camera_clip.h"
#include "test_utils/run_mexi.h"
#include "test_utils/run_outputs.h"

namespace {

namespace fs = std::filesystem;
using mexi::testing::MexiProcess;
using mexi::testing::ReadJson;
using mexi::testing::RunMexi;

const std::string kSource = MEXI_SOURCE_DIR;
const std::string kMexi = std::string(MEXI_BINARY_DIR) + "/mexi";

fs::path FreshDir(const std::string& name) { return mexi::testing::FreshDir("mexi_run_faults", name); }

std::string ReadText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// `mexi args...` in a child whose files may grow to `max_file_bytes` (writes past it fail with
// EFBIG, SIGXFSZ ignored, as a full disk fails them); its exit code, output to `log`
int RunWithFileLimit(const std::vector<std::string>& args, rlim_t max_file_bytes, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{max_file_bytes, max_file_bytes};
    setrlimit(RLIMIT_FSIZE, &limit);
    std::vector<std::string> words{kMexi};
    words.insert(words.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

// every file left in `dir` is whole: no temporary names, a trace of full rows ending in a
// newline, a summary that parses, a video that plays
void ExpectEveryFileWhole(const fs::path& dir, const std::string& log) {
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.find(".part"), std::string::npos) << e.path() << "\n" << log;
    EXPECT_EQ(name.find(".partial"), std::string::npos) << e.path();
    EXPECT_NE(name, "video.sound.mp4");
  }
  if (fs::exists(dir / "trace.csv")) {
    const std::string trace = ReadText(dir / "trace.csv");
    ASSERT_FALSE(trace.empty());
    EXPECT_EQ(trace.back(), '\n');
    std::istringstream in(trace);
    std::string line;
    std::getline(in, line);
    const auto fields = std::count(line.begin(), line.end(), ',');
    while (std::getline(in, line)) ASSERT_EQ(std::count(line.begin(), line.end(), ','), fields) << line;
  }
  if (fs::exists(dir / "video.mp4")) {
    cv::VideoCapture video((dir / "video.mp4").string(), cv::CAP_FFMPEG);
    EXPECT_TRUE(video.isOpened()) << "video.mp4 does not play";
  }
}

TEST(DiskFullTest, TraceThatCannotBeWrittenEndsTheRunWithExitThree) {
  const fs::path out = FreshDir("trace_full");
  // 200 KB: the trace fills it within a few seconds of simulated time
  const int code = RunWithFileLimit(
      {"run", kSource + "/scenarios/example_session.yaml", "--record", "--quiet", "--out", out.string()}, 200 * 1024,
      out.parent_path() / "mexi_run_faults_trace_full.log");
  const std::string log = ReadText(out.parent_path() / "mexi_run_faults_trace_full.log");
  EXPECT_EQ(code, 3) << log;
  EXPECT_NE(log.find("File too large"), std::string::npos) << log;
  ExpectEveryFileWhole(out, log);
  // the summary says why, and the trace holds the ticks finished
  ASSERT_TRUE(fs::exists(out / "summary.json")) << log;
  const nlohmann::json summary = ReadJson(out / "summary.json");
  EXPECT_EQ(summary["ended"].get<std::string>().rfind("could not be completed: cannot write", 0), 0u) << summary;
  EXPECT_FALSE(summary["passed"].get<bool>());
  EXPECT_LT(summary["ticks"].get<int>(), summary["planned_ticks"].get<int>());
  EXPECT_FALSE(fs::exists(out / "video.mp4"));
  EXPECT_FALSE(fs::exists(out / "speech.wav"));
  ASSERT_TRUE(fs::exists(out / "trace.csv"));
  const std::string trace = ReadText(out / "trace.csv");
  EXPECT_EQ(std::count(trace.begin(), trace.end(), '\n'), summary["ticks"].get<int>() + 1);
}

TEST(DiskFullTest, VideoThatCannotBeWrittenIsNotLeft) {
  const fs::path out = FreshDir("video_full");
  // a scripted run (no speech): its trace (190 KB) and plot (125 KB) fit, its video (440 KB)
  // does not
  const int code =
      RunWithFileLimit({"run", kSource + "/scenarios/servo_tour.yaml", "--record", "--quiet", "--out", out.string()},
                       300 * 1024, out.parent_path() / "mexi_run_faults_video_full.log");
  const std::string log = ReadText(out.parent_path() / "mexi_run_faults_video_full.log");
  EXPECT_EQ(code, 3) << log;
  ExpectEveryFileWhole(out, log);
  EXPECT_FALSE(fs::exists(out / "video.mp4")) << log;
  ASSERT_TRUE(fs::exists(out / "summary.json")) << log;
  const nlohmann::json summary = ReadJson(out / "summary.json");
  EXPECT_NE(summary["ended"].get<std::string>().find("video.mp4"), std::string::npos) << summary;
  EXPECT_FALSE(summary["outputs"].contains("video"));
}

// every file under dir with its bytes
std::map<std::string, std::string> Snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).string();
    files[rel] = e.is_regular_file() ? ReadText(e.path()) : "<folder>";
  }
  return files;
}

TEST(FailedStartTest, BadModelLeavesTheFolderAsItWas) {
  const fs::path out = FreshDir("bad_model");
  const std::string run = "run " + kSource + "/scenarios/toy_wave.yaml --quiet --no-speech --out " + out.string();
  const auto good = RunMexi(run);
  ASSERT_EQ(good.exit_code, 0) << good.output;
  const auto before = Snapshot(out);
  ASSERT_TRUE(before.count("scene.xml"));
  const fs::path model = out.parent_path() / "mexi_run_faults_bad_model.xml";
  std::ofstream(model) << "<mujoco><worldbody><body name=\"x\"></worldbody></mujoco>\n";
  const auto bad = RunMexi(run + " --model " + model.string());
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_EQ(Snapshot(out), before) << bad.output;
  // nothing beside it either (the staging folder and the lock are gone)
  for (const auto& e : fs::directory_iterator(out.parent_path())) {
    EXPECT_NE(e.path().filename().string().rfind(".mexi_run_faults_bad_model.", 0), 0u) << e.path();
  }
}

TEST(FailedStartTest, MissingTextureLeavesNoFolder) {
  const fs::path dir = FreshDir("missing_texture");
  const fs::path scenario = dir / "scenario.yaml";
  std::ofstream(scenario) << "name: missing_texture\nduration: 1\nactors:\n"
                             "  - name: visitor\n    type: face\n    texture: photo:no_such_photo\n"
                             "    path:\n      - {t: 0, pos: [1.0, 0.0, 0.3]}\n";
  const fs::path out = dir / "out" / "run";
  const auto r = RunMexi("run " + scenario.string() + " --quiet --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out")) << r.output;
}

TEST(FailedStartTest, MissingPortLeavesNoFolder) {
  const fs::path dir = FreshDir("missing_port");
  const fs::path out = dir / "run";
  const auto r = RunMexi("run " + kSource + "/scenarios/servo_tour.yaml --quiet --backend serial --port " +
                         (dir / "no_such_port").string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_FALSE(fs::exists(out)) << r.output;
}

TEST(StartTest, RunRemovesTheOutputsOfAnEarlierRunItDoesNotWrite) {
  const fs::path out = FreshDir("stale");
  // what an earlier --record run with speech left
  for (const char* stale : {"video.mp4", "speech.wav", "trace.csv.part"}) std::ofstream(out / stale) << "old";
  fs::create_directories(out / "said");
  std::ofstream(out / "said" / "000.wav") << "old";
  std::ofstream(out / "run.log") << "kept: not a run's output";
  const auto r = RunMexi("run " + kSource + "/scenarios/toy_wave.yaml --quiet --no-speech --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(out / "video.mp4"));
  EXPECT_FALSE(fs::exists(out / "speech.wav"));
  EXPECT_FALSE(fs::exists(out / "trace.csv.part"));
  EXPECT_FALSE(fs::exists(out / "said"));
  EXPECT_TRUE(fs::exists(out / "trace.csv"));
  EXPECT_TRUE(fs::exists(out / "run.log"));
}

// `mexi firmware --pty` in its own process, reached through a link whose target can change
class Firmware {
 public:
  Firmware(const fs::path& dir, const fs::path& link, int n) : log_(dir / ("firmware" + std::to_string(n) + ".log")) {
    process_ = std::make_unique<MexiProcess>("firmware --pty --timeout-ms 0", log_.string());
    std::string pty;
    for (int i = 0; i < 200 && pty.empty(); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      std::smatch m;
      const std::string text = ReadText(log_);
      if (std::regex_search(text, m, std::regex("pty: (\\S+)"))) pty = m[1];
    }
    EXPECT_FALSE(pty.empty()) << ReadText(log_);
    const fs::path tmp = link.string() + ".new";
    fs::remove(tmp);
    fs::create_symlink(pty, tmp);
    fs::rename(tmp, link);
  }
  void Kill() { process_->Signal(SIGKILL), process_->Wait(); }

 private:
  fs::path log_;
  std::unique_ptr<MexiProcess> process_;
};

// waits until the run into `out` has streamed `rows` ticks (its trace grows in the staging
// folder beside `out`)
bool WaitForRows(MexiProcess& mexi, const fs::path& out, int rows) {
  for (int i = 0; i < 1200 && mexi.Running(); ++i) {
    const fs::path part = mexi::testing::StagedFile(out, "trace.csv.part");
    const std::string text = part.empty() ? std::string() : ReadText(part);
    if (std::count(text.begin(), text.end(), '\n') > rows) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

// the samples in a 16-bit mono WAV file (its "data" chunk), or -1
long WavSamples(const fs::path& wav) {
  const std::string bytes = ReadText(wav);
  const auto u32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  for (std::size_t at = 12; at + 8 <= bytes.size(); at += 8 + u32(at + 4) + (u32(at + 4) & 1)) {
    if (bytes.compare(at, 4, "data") == 0) return static_cast<long>(u32(at + 4) / 2);
  }
  return -1;
}

TEST(InterruptSpeechTest, SpeechWavHasTheRunsLengthNotThePlannedOne) {
  const fs::path out = FreshDir("interrupt_speech");
  const fs::path log = out.parent_path() / "mexi_run_faults_interrupt_speech.log";
  MexiProcess mexi("run " + kSource + "/scenarios/example_session.yaml --quiet --out " + out.string(), log.string());
  ASSERT_TRUE(WaitForRows(mexi, out, 75)) << ReadText(log);
  mexi.Signal(SIGINT);
  EXPECT_EQ(mexi.Wait(), 130) << ReadText(log);
  const nlohmann::json summary = ReadJson(out / "summary.json");
  const int ticks = summary["ticks"];
  ASSERT_LT(ticks, summary["planned_ticks"].get<int>());
  // 22050 Hz: the run's ticks of 40 ms, not the scenario's 60 s
  EXPECT_EQ(WavSamples(out / "speech.wav"), std::lround(ticks * 0.04 * 22050)) << ticks << " ticks";
}

TEST(LostLinkTest, FirmwareKilledMidRunFailsTheRunAndItsReturnIsCounted) {
  const fs::path out = FreshDir("lost_link");
  const fs::path link = out.parent_path() / "mexi_run_faults_port";
  Firmware first(out.parent_path(), link, 1);
  MexiProcess run("run " + kSource + "/scenarios/servo_tour.yaml --backend serial --no-speech --quiet --port " +
                      link.string() + " --out " + out.string(),
                  (out.parent_path() / "mexi_run_faults_lost_link.log").string());
  ASSERT_TRUE(WaitForRows(run, out, 50)) << "the run did not get going";
  first.Kill();  // the controller is gone for 2.5 s, and back within a reconnect period (1 s)
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  Firmware second(out.parent_path(), link, 2);
  const int code = run.Wait();
  const std::string log = ReadText(out.parent_path() / "mexi_run_faults_lost_link.log");
  second.Kill();
  EXPECT_EQ(code, 1) << log;
  const nlohmann::json summary = ReadJson(out / "summary.json");
  bool found = false;
  for (const auto& c : summary["checks"]) {
    if (c["name"] != "servo bus") continue;
    found = true;
    EXPECT_FALSE(c["passed"].get<bool>()) << c;
  }
  EXPECT_TRUE(found) << summary["checks"];
  const nlohmann::json& bus = summary["servo_bus"];
  EXPECT_GT(bus["longest_outage_s"].get<double>(), 1.5) << bus;
  EXPECT_LT(bus["longest_outage_s"].get<double>(), 6.0) << bus;  // 4.0 s measured
  EXPECT_EQ(bus["reconnects"].get<int>(), 1) << bus;
  EXPECT_GT(bus["down_share"].get<double>(), 0.1) << bus;
  EXPECT_LT(bus["down_share"].get<double>(), 0.6) << bus;
  // the closing line says so
  EXPECT_NE(log.find("servo bus down"), std::string::npos) << log;
  EXPECT_NE(log.find("1 reconnect"), std::string::npos) << log;
}

// hardware mode keeps the same rule: a robot that lost its controller did not do what it was told
TEST(LostLinkTest, LiveWithItsControllerGoneFailsToo) {
  const fs::path out = FreshDir("lost_link_live");
  const fs::path link = out.parent_path() / "mexi_run_faults_live_port";
  const fs::path clip = mexi::testing::WriteCameraClip(out.parent_path() / "mexi_run_faults_camera.mp4", 6.0);
  ASSERT_TRUE(cv::VideoCapture(clip.string(), cv::CAP_FFMPEG).isOpened());
  Firmware firmware(out.parent_path(), link, 3);
  const fs::path log_path = out.parent_path() / "mexi_run_faults_lost_link_live.log";
  MexiProcess live("live --camera " + clip.string() + " --no-speech --port " + link.string() + " --out " + out.string(),
                   log_path.string());
  ASSERT_TRUE(WaitForRows(live, out, 25)) << "the live run did not get going";
  firmware.Kill();  // gone for the rest of the clip (about 5 s)
  EXPECT_EQ(live.Wait(), 1) << ReadText(log_path);
  const nlohmann::json summary = ReadJson(out / "summary.json");
  EXPECT_EQ(summary["ended"], "camera ended") << summary;
  EXPECT_GT(summary["servo_bus"]["longest_outage_s"].get<double>(), 1.5) << summary["servo_bus"];
  EXPECT_EQ(summary["servo_bus"]["reconnects"].get<int>(), 0) << summary["servo_bus"];
  const std::string log = ReadText(log_path);
  EXPECT_NE(log.find("FAIL  bus    servo bus: down"), std::string::npos) << log;
  EXPECT_NE(log.find("live: camera ended"), std::string::npos) << log;
}

}  // namespace
