#include "app/runner.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "app/closed_loop.h"
#include "app/live_view.h"
#include "app/plot.h"
#include "app/speech_director.h"
#include "app/stop_signals.h"
#include "app/trace.h"
#include "app/video_recorder.h"
#include "app/wall_clock_pacer.h"
#include "common/input_error.h"

namespace mexi {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

class ProgressBar {
 public:
  ProgressBar(bool enabled, int total) : enabled_(enabled && isatty(STDERR_FILENO)), total_(total) {}
  void Update(int done, double t_s) {
    if (!enabled_ || (done % 5 != 0 && done != total_)) return;
    const int width = 40, filled = static_cast<int>(width * static_cast<double>(done) / total_);
    std::fprintf(stderr, "\r[%s%s] %5.1f s simulated", std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), t_s);
    if (done == total_) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }

 private:
  bool enabled_;
  int total_;
};

// resident memory now (MB), from /proc/self/statm; 0 where there is none
double ResidentMb() {
  std::ifstream statm("/proc/self/statm");
  long size_pages = 0, resident_pages = 0;
  if (!(statm >> size_pages >> resident_pages)) return 0.0;
  return resident_pages * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

double PeakResidentMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

constexpr PerceptType kPerceptTypes[] = {PerceptType::kFace, PerceptType::kToy, PerceptType::kTux, PerceptType::kNoise};

// the trace's columns (SPEC §8) and how each tick fills them
class TraceLayout {
 public:
  TraceLayout(const ClosedLoop& loop, Trace* trace) : trace_(*trace) {
    t_ = trace->AddColumn("t");
    for (PerceptType type : kPerceptTypes) {
      percept_.push_back({trace->AddColumn(fmt::format("percept.{}.strength", Name(type))),
                          trace->AddColumn(fmt::format("percept.{}.distance", Name(type))),
                          trace->AddColumn(fmt::format("percept.{}.azimuth", Name(type))),
                          trace->AddColumn(fmt::format("percept.{}.track", Name(type)))});
    }
    for (const auto& a : loop.scene().actors) {
      const auto c = [&](const char* what) { return trace->AddColumn(fmt::format("truth.{}.{}", a.name, what)); };
      truth_.push_back({c("visible"), c("distance"), c("azimuth"), c("left_visible"), c("left_u"), c("left_v"),
                        c("right_visible"), c("right_u"), c("right_v")});
    }
    const BehaviorSystem& b = loop.tower().behaviors();
    for (std::size_t i = 0; i < b.size(); ++i) {
      const auto c = [&](const char* what) { return trace->AddColumn(fmt::format("behavior.{}.{}", b.name(i), what)); };
      behavior_.push_back({c("vote"), c("gain"), c("weight"), c("influence")});
    }
    for (const auto& name : loop.tower().emotions().signal_names()) signal_.push_back(trace->AddColumn(name));
    signal_values_.resize(signal_.size());
    for (std::size_t s = 0; s < kServoCount; ++s) {
      servo_.push_back({trace->AddColumn(fmt::format("servo.{}.target", kServoNames[s])),
                        trace->AddColumn(fmt::format("servo.{}.position", kServoNames[s])),
                        trace->AddColumn(fmt::format("servo.{}.pulse_us", kServoNames[s]))});
    }
    for (std::size_t i = 0; i < kLedBlockCount; ++i) {
      led_[i] = trace->AddColumn(fmt::format("led.brow_{}_{}.level", i < kBrowBlocks ? "left" : "right", i % kBrowBlocks));
    }
    bus_ok_ = trace->AddColumn("bus.ok");
    speech_opening_ = trace->AddColumn("speech.opening");
    speech_speaking_ = trace->AddColumn("speech.speaking");
  }

  void Fill(const ClosedLoop& loop, double t) {
    trace_.Set(t_, t);
    for (std::size_t i = 0; i < std::size(kPerceptTypes); ++i) {
      const Percept* p = loop.percepts().Strongest(kPerceptTypes[i]);
      trace_.Set(percept_[i][0], p ? p->strength : 0.0);
      if (p) {
        trace_.Set(percept_[i][1], p->distance_m);
        trace_.Set(percept_[i][2], p->azimuth_rad);
        trace_.Set(percept_[i][3], p->track_id);
      }
    }
    for (std::size_t i = 0; i < truth_.size(); ++i) {
      const ActorTruth& a = loop.truth()[i];
      const auto& c = truth_[i];
      const double values[] = {a.visible() ? 1.0 : 0.0, a.distance_m, a.azimuth_rad, a.eye[0].visible ? 1.0 : 0.0,
                               a.eye[0].u_px, a.eye[0].v_px, a.eye[1].visible ? 1.0 : 0.0, a.eye[1].u_px, a.eye[1].v_px};
      for (std::size_t k = 0; k < c.size(); ++k) trace_.Set(c[k], values[k]);
    }
    const BehaviorSystem& b = loop.tower().behaviors();
    for (std::size_t i = 0; i < behavior_.size(); ++i) {
      trace_.Set(behavior_[i][0], b.max_vote()[i]);
      trace_.Set(behavior_[i][1], b.gain(i));
      trace_.Set(behavior_[i][2], b.max_weight()[i]);
      trace_.Set(behavior_[i][3], b.influence()[i]);
    }
    loop.tower().emotions().ReadSignals(signal_values_);
    for (std::size_t i = 0; i < signal_.size(); ++i) trace_.Set(signal_[i], signal_values_[i]);
    for (std::size_t s = 0; s < kServoCount; ++s) {
      trace_.Set(servo_[s][0], loop.commands().target_rad[s]);
      trace_.Set(servo_[s][1], loop.positions()[s]);
      trace_.Set(servo_[s][2], loop.pulses_us()[s]);
    }
    for (std::size_t i = 0; i < kLedBlockCount; ++i) trace_.Set(led_[i], loop.commands().led_level[i]);
    trace_.Set(bus_ok_, loop.bus_status() == BusStatus::kOk ? 1 : 0);
    if (const SpeechDirector* speech = loop.speech()) {
      trace_.Set(speech_opening_, speech->opening());
      trace_.Set(speech_speaking_, speech->speaker().IsSpeaking(t) ? 1 : 0);
    }
    trace_.CommitRow();
  }

 private:
  Trace& trace_;
  int t_, bus_ok_, speech_opening_, speech_speaking_;
  std::vector<std::array<int, 4>> percept_;
  std::vector<std::array<int, 9>> truth_;
  std::vector<std::array<int, 4>> behavior_;
  std::vector<int> signal_;
  std::vector<double> signal_values_;
  std::vector<std::array<int, 3>> servo_;
  std::array<int, kLedBlockCount> led_{};
};

// the live panel of the video: emotions, drives and the behaviours' gains and influences
void DrawStatePanel(const ClosedLoop& loop, int width, cv::Mat* panel) {
  panel->create(150, width, CV_8UC3);
  panel->setTo(cv::Scalar(35, 35, 35));
  const auto text = [&](const std::string& s, int x, int y) {
    cv::putText(*panel, s, {x, y}, cv::FONT_HERSHEY_SIMPLEX, 0.42, {230, 230, 230}, 1, cv::LINE_AA);
  };
  // a bar for v in [lo, 1], zero marked
  const auto bar = [&](int x, int y, double v, double lo, const cv::Scalar& color) {
    const int w = 110, h = 10;
    cv::rectangle(*panel, {x, y - h}, {x + w, y}, {80, 80, 80}, cv::FILLED);
    const int zero = x + static_cast<int>(w * (0 - lo) / (1 - lo));
    const int end = x + static_cast<int>(w * (std::clamp(v, lo, 1.0) - lo) / (1 - lo));
    cv::rectangle(*panel, {std::min(zero, end), y - h}, {std::max(zero, end), y}, color, cv::FILLED);
    if (lo < 0) cv::line(*panel, {zero, y - h - 2}, {zero, y + 2}, {200, 200, 200});
  };
  const EmotionEngine& e = loop.tower().emotions();
  text("emotions", 10, 18);
  for (std::size_t i = 0; i < e.emotion_count(); ++i) {
    const int y = 38 + 22 * static_cast<int>(i);
    text(e.emotion_name(i), 10, y);
    bar(80, y, e.emotion(i), 0.0, {60, 200, 240});
  }
  text("drives", 215, 18);
  for (std::size_t i = 0; i < e.drive_count(); ++i) {
    const int y = 38 + 22 * static_cast<int>(i);
    text(e.drive_name(i), 215, y);
    bar(320, y, e.drive(i), -1.0, {240, 160, 60});
  }
  text("behaviours: gain | influence", 455, 18);
  const BehaviorSystem& b = loop.tower().behaviors();
  for (std::size_t i = 0; i < b.size(); ++i) {
    const int col = static_cast<int>(i) / 5, row = static_cast<int>(i) % 5;
    const int x = 455 + 250 * col, y = 38 + 22 * row;
    text(b.name(i), x, y);
    bar(x + 105, y, b.gain(i), 0.0, {120, 200, 120});
    cv::rectangle(*panel, {x + 105, y + 1}, {x + 105 + static_cast<int>(110 * b.influence()[i]), y + 4}, {230, 120, 230},
                  cv::FILLED);
  }
}

std::vector<PlotPanel> Figure6Panels() {
  // the paper's Figure 6: face strength, the two weights, FollowFace's gain and influence,
  // the communication drive, joy and Smile's gain
  return {
      {"face percept strength", {{"percept.face.strength", "face strength", {40, 40, 200}}}, 0, 1},
      {"weights", {{"behavior.FollowFace.weight", "FollowFace weight", {200, 80, 30}},
                   {"behavior.LookAround.weight", "LookAround weight", {30, 150, 30}}}, 0, 1},
      {"FollowFace", {{"behavior.FollowFace.gain", "FollowFace gain", {200, 80, 30}},
                      {"behavior.FollowFace.influence", "FollowFace influence", {160, 30, 160}}}, 0, 1},
      {"communication drive", {{"drive.communication", "communication", {20, 120, 220}}}, -1, 1},
      {"joy", {{"emotion.joy", "joy", {0, 170, 240}}, {"behavior.Smile.gain", "Smile gain", {120, 60, 20}}}, 0, 1},
      {"other emotions", {{"emotion.sadness", "sadness", {160, 60, 20}}, {"emotion.anger", "anger", {30, 30, 200}},
                          {"emotion.disgust", "disgust", {40, 140, 40}}}, 0, 1},
      {"neck (rad)", {{"servo.neck_pan.position", "pan", {200, 80, 30}}, {"servo.neck_tilt.position", "tilt", {30, 150, 30}}}, 0, 0},
  };
}

// hardware mode: each utterance goes to the sound card as it starts, as its own WAV in said/
// (aplay in the background, so the loop keeps its pace); no card or no aplay is said once
class SoundCard {
 public:
  void PlayNew(const ClosedLoop& loop, const fs::path& out) {
    const SpeechDirector* speech = loop.speech();
    if (speech == nullptr) return;
    const auto& said = speech->speaker().said();
    for (; played_ < said.size(); ++played_) {
      std::error_code ec;
      fs::create_directories(out / "said", ec);
      const std::string wav = (out / "said" / fmt::format("{:03d}.wav", played_)).string();
      speech->speaker().track().WriteWav(wav, said[played_].t_s, said[played_].duration_s);
      const ToolStatus s = PlayOnSoundCard(wav);
      if (!s.ok && !warned_) {
        spdlog::warn("no sound: {}", s.message);
        warned_ = true;
      }
    }
  }

 private:
  std::size_t played_ = 0;
  bool warned_ = false;
};

// everything a run writes after its last tick; called once, also when the loop threw
void WriteOutputs(const Scenario& scenario, const RunOptions& options, ClosedLoop& loop, Trace& trace,
                  std::optional<VideoRecorder>& video, int planned_ticks, const std::string& ended,
                  int warnings_before, RunResult* result) {
  const fs::path out(result->out_dir);
  std::error_code ec;
  trace.Close();
  if (video) {
    result->video_frames = video->frames();
    video->Close();
  }
  // what MEXI said: beside the trace, and as the video's sound track
  nlohmann::json said = nlohmann::json::array();
  if (const SpeechDirector* speech = loop.speech()) {
    const std::string wav = (out / "speech.wav").string();
    speech->speaker().track().WriteWav(wav);
    for (const auto& s : speech->speaker().said()) {
      said.push_back({{"t", s.t_s}, {"trigger", s.trigger}, {"emotion", s.emotion}, {"text", s.text},
                      {"duration_s", s.duration_s}});
    }
    if (video) {
      const std::string with_sound = (out / "video.sound.mp4").string();
      const ToolStatus mux = MuxAudio((out / "video.mp4").string(), wav, with_sound, (out / "mux.log").string());
      if (mux.ok) {
        fs::rename(with_sound, out / "video.mp4", ec);
        fs::remove(out / "mux.log", ec);
      } else {
        spdlog::warn("the video has no sound: {}", mux.message);
      }
    }
  }
  result->mujoco_warnings = MujocoWarningCount() - warnings_before;
  result->ended = ended;

  result->expectations = EvaluateExpectations(scenario, trace);
  // every run also checks the physics and the servo limits, PWM frame by PWM frame
  result->checks.push_back(
      {"no MuJoCo warnings", "physics", result->mujoco_warnings == 0, std::nullopt,
       result->mujoco_warnings == 0 ? "none" : fmt::format("{} warning(s), see the log", result->mujoco_warnings)});
  const LimitCheck& limits = loop.limit_check();
  if (limits.frames_checked > 0) {
    result->checks.push_back({"servo limits", "limits", limits.violations == 0, std::nullopt,
                              fmt::format("{} PWM frames checked, {} pulse(s) outside the calibrated range",
                                          limits.frames_checked, limits.violations)});
  }
  result->passed = ended == "completed" || ended == "camera ended";
  for (const auto& e : result->expectations) result->passed = result->passed && e.passed;
  for (const auto& c : result->checks) result->passed = result->passed && c.passed;
  WritePlot(trace, Figure6Panels(), fmt::format("MEXI twin - {} (seed {})", scenario.name, options.seed.value_or(scenario.seed)),
            (out / "state.png").string());

  nlohmann::json summary;
  summary["scenario"] = scenario.name;
  summary["file"] = scenario.file;
  summary["seed"] = options.seed.value_or(scenario.seed);
  summary["duration_s"] = scenario.duration_s;
  summary["ticks"] = result->ticks;
  summary["planned_ticks"] = planned_ticks;
  summary["simulated_s"] = result->ticks * loop.tick_s();
  summary["ended"] = ended;
  if (!options.camera.empty()) summary["camera"] = options.camera;
  summary["passed"] = result->passed;
  summary["backend"] = std::string(loop.bus().backend());
  summary["commands_from"] = loop.command_source() == CommandSource::kScript ? "servo_script" : "model_tower";
  summary["wall_s"] = result->wall_s;
  summary["realtime_factor"] = result->wall_s > 0 ? result->ticks * loop.tick_s() / result->wall_s : 0.0;
  const StageTimes& st = result->stage;
  summary["stage_ms"] = {{"render", st.render_ms},   {"perception", st.perception_ms},
                         {"behavior_emotion", st.behavior_emotion_ms}, {"speech", st.speech_ms},
                         {"firmware", st.firmware_ms}, {"physics", st.physics_ms}, {"record", st.record_ms}};
  summary["renderer"] = result->gl_renderer;
  summary["mujoco_warnings"] = result->mujoco_warnings;
  // what the run keeps in memory by design, so that a long run's growth can be told from a leak
  constexpr double kMb = 1024.0 * 1024.0;
  const double speech_mb =
      loop.speech() ? static_cast<double>(loop.speech()->speaker().track().stored_samples() * sizeof(int16_t)) / kMb : 0.0;
  summary["memory_mb"] = {{"peak", result->peak_rss_mb},
                          {"resident_each_minute_and_end", result->rss_mb},
                          {"recorded_in_memory", {{"trace", static_cast<double>(trace.InMemoryBytes()) / kMb},
                                                  {"speech", speech_mb}}}};
  // values and frames refused at the towers' boundaries (NaN votes, black frames): counted, not fatal
  summary["rejected"] = {{"behavior_values", loop.tower().behaviors().rejected_values()},
                         {"eye_frames", loop.perception().rejected_frames()}};
  summary["pwm_frames_checked"] = limits.frames_checked;
  summary["limit_violations"] = limits.violations;
  if (options.viewer) summary["viewer_frames"] = result->viewer_frames;
  summary["outputs"] = {{"trace", "trace.csv"}, {"plot", "state.png"}, {"scene", "scene.xml"}};
  if (loop.speech()) summary["outputs"]["speech"] = "speech.wav";
  summary["said"] = said;
  if (video) {
    summary["outputs"]["video"] = "video.mp4";
    summary["video_frames"] = result->video_frames;
  }
  const auto to_json = [](const std::vector<ExpectationResult>& results) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& e : results) {
      nlohmann::json j = {{"name", e.name}, {"kind", e.kind}, {"passed", e.passed}, {"detail", e.detail}};
      if (e.time_s) j["t"] = *e.time_s;
      list.push_back(j);
    }
    return list;
  };
  summary["expectations"] = to_json(result->expectations);
  summary["checks"] = to_json(result->checks);
  const std::string summary_path = (out / "summary.json").string();
  std::ofstream(summary_path + ".part") << summary.dump(2) << "\n";
  fs::rename(summary_path + ".part", summary_path, ec);
}

}  // namespace

RunResult RunScenario(const Scenario& scenario, const RunConfig& config, const RunOptions& options) {
  RunResult result;
  result.out_dir = options.out_dir.empty() ? (fs::path("out") / scenario.name).string() : options.out_dir;
  std::error_code ec;
  fs::create_directories(result.out_dir, ec);
  if (ec || !fs::is_directory(result.out_dir)) {
    throw InputError(result.out_dir, 0, "cannot create the output folder: " + ec.message());
  }
  if (access(result.out_dir.c_str(), W_OK) != 0) throw InputError(result.out_dir, 0, "the output folder is not writable");
  const fs::path out(result.out_dir);

  // Ctrl-C and SIGTERM end the run at the next tick, with every output written
  const StopSignals stop_signals;
  const int warnings_before = MujocoWarningCount();
  // the viewer outlives the loop: the eyes are rendered in its window's context
  std::unique_ptr<LiveView> live;
  if (options.viewer) live = std::make_unique<LiveView>(*options.viewer);
  ClosedLoop loop(scenario, config, options.bus,
                  options.model_path.empty() ? ProjectRoot() + "/models/mexi.xml" : options.model_path,
                  options.data_dir.empty() ? ProjectRoot() + "/data" : options.data_dir, result.out_dir, options.camera,
                  live ? live->GlFactory() : GlContextFactory{});
  result.gl_renderer = loop.renderer().gl_renderer();
  const int view_camera = loop.world().camera_id(config.video_camera);
  if (view_camera < 0) throw InputError("run config", 0, fmt::format("no camera '{}' in the model", config.video_camera));

  Trace trace;
  TraceLayout layout(loop, &trace);
  CheckExpectationSignals(scenario, trace);
  // in memory only what the expectations and the plot read; the file gets every column
  std::vector<std::string> kept = ExpectationSignals(scenario);
  kept.push_back("t");
  for (const auto& panel : Figure6Panels()) {
    for (const auto& series : panel.series) kept.push_back(series.column);
  }
  trace.KeepInMemoryOnly(kept);
  // room for the scenario's ticks, up to two hours' (a longer or open-ended live run grows)
  trace.ReserveRows(static_cast<std::size_t>(
      std::clamp(std::lround(scenario.duration_s * config.tick_rate_hz) + 1, 1L, std::lround(7200 * config.tick_rate_hz))));
  trace.OpenFile((out / "trace.csv").string());

  std::optional<VideoRecorder> video;
  cv::Mat view, frame, left, right, panel;
  const cv::Size view_size(config.render.view_width_px, config.render.view_height_px);
  const cv::Size eye_size(config.render.eye_width_px, config.render.eye_height_px);
  if (options.record) {
    const cv::Size top = ComposedFrameSize(view_size, eye_size);
    video.emplace((out / "video.mp4").string(), cv::Size(top.width, top.height + 150), config.tick_rate_hz);
  }

  const int ticks = static_cast<int>(std::lround(scenario.duration_s * config.tick_rate_hz));
  const auto wall_start = Clock::now();
  // real time: the simulated time t must not run ahead of the wall clock (the viewer's at its speed)
  WallClockPacer pacer;
  const WallClockPacer* clock = live ? &live->pacer() : options.realtime ? &pacer : nullptr;
  if (clock) loop.set_pacer([clock](double t_s) { clock->WaitUntil(t_s); });
  ProgressBar progress(options.progress && !live && scenario.duration_s >= config.progress_after_s, ticks);
  Clock::duration record_time{};
  std::string ended = "completed";
  SoundCard sound_card;
  const int memory_sample_ticks = static_cast<int>(std::lround(60.0 * config.tick_rate_hz));
  const auto finish = [&] {
    result.wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
    const double per_tick_ms = 1000.0 / std::max(1, result.ticks);
    const LoopTimes& lt = loop.times();
    result.stage = {lt.render_s * per_tick_ms, lt.perception_s * per_tick_ms, lt.model_s * per_tick_ms,
                    lt.speech_s * per_tick_ms, lt.firmware_s * per_tick_ms, lt.physics_s * per_tick_ms,
                    std::chrono::duration<double>(record_time).count() * per_tick_ms};
    if (live) result.viewer_frames = live->frames_shown();
    result.rss_mb.push_back(ResidentMb());
    result.peak_rss_mb = PeakResidentMb();
    WriteOutputs(scenario, options, loop, trace, video, ticks, ended, warnings_before, &result);
  };
  try {
    for (int k = 0; k < ticks; ++k) {
      if (StopSignals::received() != 0) {
        ended = fmt::format("interrupted by {}", StopSignals::received_name());
        result.stop_signal = StopSignals::received();
        break;
      }
      const double t = k * loop.tick_s();
      if (live && !live->AwaitTick(loop, t)) {
        ended = "viewer closed";
        break;
      }
      loop.Tick(k);
      if (loop.camera_ended()) {  // a camera file ran out: the run ends with its last frame
        ended = "camera ended";
        break;
      }
      const auto r0 = Clock::now();
      layout.Fill(loop, t);
      result.ticks = k + 1;
      if (video) {
        // what MEXI saw, with what it made of it drawn on
        loop.left_eye().copyTo(left);
        loop.right_eye().copyTo(right);
        DrawOverlay(left, loop.perception().left());
        DrawOverlay(right, loop.perception().right());
        // the outside view shows the head at the tick's start, like the eyes
        loop.renderer().RenderView(loop.world().data(), view_camera, &view);
        cv::Mat top;
        ComposeFrame(view, left, right, fmt::format("MEXI twin  {}  t = {:6.2f} s", scenario.name, t), &top);
        DrawStatePanel(loop, top.cols, &panel);
        cv::vconcat(top, panel, frame);
        video->Write(frame);
      }
      record_time += Clock::now() - r0;
      // memory once a simulated minute: a long run must stay flat
      if ((k + 1) % memory_sample_ticks == 0) result.rss_mb.push_back(ResidentMb());
      progress.Update(k + 1, t + loop.tick_s());
      if (options.sound) sound_card.PlayNew(loop, out);
      if (live && !live->Show(loop, t)) {
        ended = "viewer closed";
        break;
      }
      if (clock && !live) clock->WaitUntil((k + 1) * loop.tick_s());
    }
  } catch (const std::exception& e) {
    // what was recorded up to here is kept, and the summary says what went wrong
    ended = std::string("error: ") + e.what();
    try {
      finish();
    } catch (const std::exception& nested) {
      spdlog::error("while saving the outputs after an error: {}", nested.what());
    }
    throw;
  }
  finish();
  return result;
}

}  // namespace mexi
