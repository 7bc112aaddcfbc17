#include "run/run_summary.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "common/whole_file.h"
#include "outputs/kill_point.h"
#include "rig/speech_director.h"
#include "sim/mujoco_world.h"

namespace mexi {

namespace fs = std::filesystem;

namespace {

nlohmann::json ToJson(const std::vector<ExpectationResult>& results) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& e : results) {
    nlohmann::json j = {
        {"name", e.name}, {"kind", std::string(Name(e.kind))}, {"passed", e.passed}, {"detail", e.detail}};
    if (e.time_s) j["t"] = *e.time_s;
    list.push_back(j);
  }
  return list;
}

bool EndedNormally(RunEnd end) { return end == RunEnd::kCompleted || end == RunEnd::kCameraEnded; }

// what the run keeps in memory by design, so that a long run's growth can be told from a leak
nlohmann::json MemoryJson(const SummaryContext& c, const RunResult& result) {
  constexpr double kMb = 1024.0 * 1024.0;
  const SpeechDirector* speech = c.rig.speech.get();
  const double speech_mb =
      speech ? static_cast<double>(speech->speaker().track().stored_samples() * sizeof(int16_t)) / kMb : 0.0;
  return {
      {"peak", result.peak_rss_mb},
      {"resident_each_minute_and_end", result.rss_mb},
      {"recorded_in_memory", {{"trace", static_cast<double>(c.trace.InMemoryBytes()) / kMb}, {"speech", speech_mb}}}};
}

nlohmann::json StageJson(const StageTimes& st) {
  return {{"render", st.render_ms}, {"perception", st.perception_ms}, {"behavior_emotion", st.behavior_emotion_ms},
          {"speech", st.speech_ms}, {"firmware", st.firmware_ms},     {"physics", st.physics_ms},
          {"record", st.record_ms}};
}

// the outputs that are there, whole (a run that could not be completed lacks some)
nlohmann::json OutputsJson(const fs::path& out) {
  nlohmann::json outputs = nlohmann::json::object();
  for (const auto& [key, file] : {std::pair{"trace", "trace.csv"},
                                  {"plot", "state.png"},
                                  {"scene", "scene.xml"},
                                  {"speech", "speech.wav"},
                                  {"video", "video.mp4"}}) {
    if (fs::exists(out / file)) outputs[key] = file;
  }
  return outputs;
}

}  // namespace

std::vector<PlotPanel> Figure6Panels() {
  return {
      {"face percept strength", {{"percept.face.strength", "face strength", {40, 40, 200}}}, 0, 1},
      {"weights",
       {{"behavior.FollowFace.weight", "FollowFace weight", {200, 80, 30}},
        {"behavior.LookAround.weight", "LookAround weight", {30, 150, 30}}},
       0,
       1},
      {"FollowFace",
       {{"behavior.FollowFace.gain", "FollowFace gain", {200, 80, 30}},
        {"behavior.FollowFace.influence", "FollowFace influence", {160, 30, 160}}},
       0,
       1},
      {"communication drive", {{"drive.communication", "communication", {20, 120, 220}}}, -1, 1},
      {"joy", {{"emotion.joy", "joy", {0, 170, 240}}, {"behavior.Smile.gain", "Smile gain", {120, 60, 20}}}, 0, 1},
      {"other emotions",
       {{"emotion.sadness", "sadness", {160, 60, 20}},
        {"emotion.anger", "anger", {30, 30, 200}},
        {"emotion.disgust", "disgust", {40, 140, 40}}},
       0,
       1},
      {"neck (rad)",
       {{"servo.neck_pan.position", "pan", {200, 80, 30}}, {"servo.neck_tilt.position", "tilt", {30, 150, 30}}},
       0,
       0},
  };
}

BusOutages MeasureBusOutages(const Trace& trace, double tick_s, int reconnects) {
  BusOutages b;
  b.reconnects = reconnects;
  const int column = trace.ColumnIndex("bus.ok");
  if (column < 0) return b;
  int run = 0;
  for (const double ok : trace.Column(column)) {
    ++b.ticks;
    if (ok == 0.0) {
      ++b.down_ticks;
      if (run++ == 0) ++b.outages;
      b.longest_s = std::max(b.longest_s, run * tick_s);
    } else {
      run = 0;
    }
  }
  return b;
}

void JudgeRun(const Scenario& scenario, const Trace& trace, const Rig& rig, double max_outage_s, RunResult* result) {
  result->expectations = EvaluateExpectations(scenario, trace);
  // every run also checks the physics and the servo limits, PWM frame by PWM frame
  const int warnings = result->mujoco_warnings;
  result->checks.push_back({"no MuJoCo warnings", VerdictKind::kPhysics, warnings == 0, std::nullopt,
                            warnings == 0 ? "none" : fmt::format("{} warning(s), see the log", warnings)});
  const LimitCheck* limits = rig.limit_check;
  if (limits != nullptr && limits->frames_checked > 0) {
    result->checks.push_back({"servo limits", VerdictKind::kLimits, limits->violations == 0, std::nullopt,
                              fmt::format("{} PWM frames checked, {} pulse(s) outside the calibrated range",
                                          limits->frames_checked, limits->violations)});
  }
  // a lost controller must not pass: a real robot without it did nothing it was told
  result->bus = MeasureBusOutages(trace, rig.tick_s(), rig.bus ? rig.bus->reconnects() : 0);
  result->checks.push_back({"servo bus", VerdictKind::kBus, result->bus.longest_s <= max_outage_s + 1e-9, std::nullopt,
                            fmt::format("{} (limit {} s)", result->bus.Describe(), max_outage_s)});
  result->passed = EndedNormally(result->end);
  for (const auto& e : result->expectations) result->passed = result->passed && e.passed;
  for (const auto& c : result->checks) result->passed = result->passed && c.passed;
}

namespace {
// ffmpeg's own words for a full disk or a file too large: the run cannot be completed then
bool MuxFailedToWrite(const fs::path& log) {
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  for (const int error : {ENOSPC, EFBIG, EIO, EDQUOT}) {
    if (text.find(std::strerror(error)) != std::string::npos) return true;
  }
  return false;
}

// the video with its sound track, under its final name; without sound when ffmpeg is missing
void FinishVideo(VideoRecorder& video, const fs::path& out, const std::string& wav) {
  video.Finish();
  if (wav.empty()) {
    video.Close();
    return;
  }
  KillPoint("video");
  PendingFile with_sound(out / "video.mp4", out / "video.sound.mp4");
  const fs::path log = out / "mux.log";
  const ToolStatus mux = MuxAudio(video.partial_path(), wav, with_sound.part().string(), log.string());
  std::error_code ec;
  if (mux.ok) {
    with_sound.Commit();
    video.Discard();
    fs::remove(log, ec);
    return;
  }
  if (MuxFailedToWrite(log)) {
    fs::remove(log, ec);
    throw WriteError(EIO, "cannot write " + (out / "video.mp4").string() + ": " + mux.message);
  }
  spdlog::warn("the video has no sound: {}", mux.message);
  video.Close();
}
}  // namespace

nlohmann::json WriteSpeechOutputs(const SpeechDirector* speech, const std::string& out_dir, VideoRecorder* video,
                                  double length_s) {
  nlohmann::json said = nlohmann::json::array();
  const fs::path out(out_dir);
  std::string wav;
  if (speech != nullptr) {
    wav = (out / "speech.wav").string();
    PendingFile file(wav);
    const SpeechTrack& track = speech->speaker().track();
    if (length_s >= track.duration_s()) {
      track.WriteWav(file.part().string());
    } else {
      track.WriteWav(file.part().string(), 0.0, length_s);
    }
    file.Commit();
    for (const auto& s : speech->speaker().said()) {
      said.push_back({{"t", s.t_s},
                      {"trigger", s.trigger},
                      {"emotion", s.emotion},
                      {"text", s.text},
                      {"duration_s", s.duration_s}});
    }
  }
  if (video != nullptr) FinishVideo(*video, out, wav);
  return said;
}

void WriteSummary(const SummaryContext& c, const RunResult& result) {
  const bool video = c.options.record;
  const double simulated_s = result.ticks * c.rig.tick_s();
  nlohmann::json summary;
  summary["scenario"] = c.scenario.name;
  summary["file"] = c.scenario.file;
  summary["seed"] = c.options.seed.value_or(c.scenario.seed);
  summary["duration_s"] = c.scenario.duration_s;
  summary["ticks"] = result.ticks;
  summary["planned_ticks"] = c.planned_ticks;
  summary["simulated_s"] = simulated_s;
  summary["ended"] = result.ended();
  if (!c.options.camera.empty()) summary["camera"] = c.options.camera;
  summary["passed"] = result.passed;
  summary["backend"] = std::string(c.rig.bus->backend());
  summary["commands_from"] = c.rig.commands_from == CommandsFrom::kServoScript ? "servo_script" : "model_tower";
  summary["wall_s"] = result.wall_s;
  summary["realtime_factor"] = result.wall_s > 0 ? simulated_s / result.wall_s : 0.0;
  summary["stage_ms"] = StageJson(result.stage);
  summary["startup_s"] = result.startup.Json();
  summary["renderer"] = result.gl_renderer;
  summary["mujoco_warnings"] = result.mujoco_warnings;
  summary["memory_mb"] = MemoryJson(c, result);
  // values and frames refused at the towers' boundaries (NaN votes, black frames): counted, not fatal
  summary["rejected"] = {{"behavior_values", c.rig.tower->behaviors().rejected_values()},
                         {"eye_frames", c.rig.perception->rejected_frames()}};
  summary["pwm_frames_checked"] = c.rig.limit_check ? c.rig.limit_check->frames_checked : 0L;
  summary["limit_violations"] = c.rig.limit_check ? c.rig.limit_check->violations : 0L;
  if (c.options.viewer) summary["viewer_frames"] = result.viewer_frames;
  summary["outputs"] = OutputsJson(c.dir);
  summary["said"] = c.said;
  if (video) summary["video_frames"] = result.video_frames;
  summary["expectations"] = ToJson(result.expectations);
  summary["checks"] = ToJson(result.checks);
  summary["servo_bus"] = {{"down_share", result.bus.down_share()}, {"down_ticks", result.bus.down_ticks},
                          {"outages", result.bus.outages},         {"longest_outage_s", result.bus.longest_s},
                          {"reconnects", result.bus.reconnects},   {"max_outage_s", c.options.bus.max_outage_s}};
  WriteWholeFile(c.dir / "summary.json", summary.dump(2) + "\n");
}

}  // namespace mexi
