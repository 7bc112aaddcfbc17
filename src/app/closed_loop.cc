#include "app/closed_loop.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <opencv2/imgproc.hpp>
#include <cmath>
#include <numbers>

#include "common/input_error.h"
#include "app/speech_director.h"
#include "hardware/sim_servo_bus.h"

namespace mexi {

namespace {
using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

Eigen::Matrix3d BodyRotation(const mjData* d, int body) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * body);
}
Eigen::Vector3d BodyPosition(const mjData* d, int body) { return Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body); }
}  // namespace

ClosedLoop::ClosedLoop(const Scenario& scenario, const RunConfig& config, const ServoBusOptions& bus_options,
                       const std::string& model_path, const std::string& data_dir, const std::string& out_dir,
                       const std::string& camera, const GlContextFactory& make_gl)
    : scenario_(scenario),
      config_(config),
      tick_s_(1.0 / config.tick_rate_hz),
      source_(scenario.servo_script.empty() ? CommandSource::kModelTower : CommandSource::kScript),
      calibration_(ServoCalibration::LoadFile(config.servo_config)) {
  scene_ = BuildScene(scenario, {model_path, data_dir, out_dir});
  world_ = std::make_unique<MujocoWorld>(LoadModel(scene_.xml_path));
  renderer_ = std::make_unique<OffscreenRenderer>(world_->model(), config.render,
                                                  make_gl ? make_gl(world_->model()) : nullptr);
  steps_per_tick_ = static_cast<int>(std::lround(tick_s_ / world_->timestep_s()));
  frames_per_tick_ = static_cast<int>(std::lround(tick_s_ / config.pwm_frame_s));
  for (const auto& a : scene_.actors) mocap_.push_back(world_->MocapIndex(a.body));
  head_body_ = mj_name2id(world_->model(), mjOBJ_BODY, "head");

  // perception sees through the model's eye cameras and hears through its microphones
  PerceptionConfig perception_config = LoadPerceptionConfig(config.perception_config);
  const double fovy_deg = world_->model()->cam_fovy[world_->eye_camera_id(0)];
  camera_ = {config.render.eye_width_px, config.render.eye_height_px, fovy_deg * std::numbers::pi / 180.0};
  CameraIntrinsics intrinsics{config.render.eye_width_px, config.render.eye_height_px, fovy_deg};
  const Eigen::Matrix3d head_rot = BodyRotation(world_->data(), head_body_);
  const Eigen::Vector3d head_pos = BodyPosition(world_->data(), head_body_);
  for (int side = 0; side < 2; ++side) {
    const Eigen::Vector3d mic = head_rot.transpose() * (world_->SitePosition(world_->mic_site_id(side)) - head_pos);
    auto& m = side == 0 ? perception_config.sound.left_mic_m : perception_config.sound.right_mic_m;
    m = {mic.x(), mic.y(), mic.z()};
  }
  perception_ = std::make_unique<Perception>(perception_config, intrinsics, PerceptionExecution{config.parallel_eyes});
  tower_ = ModelTower::FromFiles(config.behavior_config, config.emotion_config);
  // scripted runs show poses as scripted; the model tower's runs speak
  if (config.speech && source_ == CommandSource::kModelTower) {
    speech_ = std::make_unique<SpeechDirector>(config.speech_config, scenario.duration_s, *tower_);
  }

  // the Action Control: the firmware behind a wire, or a real device, or a mirror
  bus_ = MakeServoBus(calibration_, bus_options);
  sim_bus_ = dynamic_cast<SimServoBus*>(bus_.get());
  if (const BusStatus s = bus_->Configure(); s != BusStatus::kOk) {
    throw InputError(bus_options.backend == "serial" ? bus_options.port : bus_options.backend, 0,
                     fmt::format("cannot configure the {} servo bus: {}", bus_options.backend, ToString(s)));
  }
  bus_->Activate(0.0);
  bus_->Read(0.0, &states_);
  if (!camera.empty()) {
    // a real camera (a device number, a device path or a video file) instead of rendered eyes
    camera_capture_ = std::make_unique<cv::VideoCapture>();
    const bool index = std::all_of(camera.begin(), camera.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (index) camera_capture_->open(std::stoi(camera)); else camera_capture_->open(camera);
    if (!camera_capture_->isOpened()) throw InputError(camera, 0, "cannot open the camera or video");
  }
  sound_.sources.resize(scenario.sounds.size());
  percepts_.percepts.reserve(16);
}

ClosedLoop::~ClosedLoop() = default;

void ClosedLoop::PlaceActors(double t_s) {
  // faces turn towards the head unless their path sets a heading
  for (std::size_t i = 0; i < scene_.actors.size(); ++i) {
    const ActorSpec& spec = scenario_.actors[i];
    const Eigen::Vector3d pos = PositionAt(spec, t_s);
    world_->SetMocapPose(mocap_[i], pos, YawAt(spec, t_s).value_or(std::atan2(-pos.y(), -pos.x())));
  }
}

void ClosedLoop::Hear(double t_s) {
  const Eigen::Matrix3d head_rot = BodyRotation(world_->data(), head_body_);
  const Eigen::Vector3d head_pos = BodyPosition(world_->data(), head_body_);
  for (std::size_t i = 0; i < scenario_.sounds.size(); ++i) {
    const SoundSpec& s = scenario_.sounds[i];
    const Eigen::Vector3d p = head_rot.transpose() * (s.pos_m - head_pos);
    sound_.sources[i] = {{p.x(), p.y(), p.z()}, s.loudness, t_s >= s.t_s && t_s < s.t_s + s.duration_s};
  }
}

void ClosedLoop::ApplyPwmFrame() {
  // each new 20 ms PWM frame sets the servos' set points; pulse 0 = no pulse, the servo holds
  if (sim_bus_ == nullptr || sim_bus_->frame_index() == last_frame_) return;
  last_frame_ = sim_bus_->frame_index();
  ++limit_check_.frames_checked;
  for (std::size_t s = 0; s < kServoCount; ++s) {
    const double pulse = sim_bus_->pulse_us(s);
    if (pulse <= 0) continue;
    const ServoChannelCalibration& c = calibration_.servo(s);
    if (pulse < c.min_us || pulse > c.max_us) {
      if (limit_check_.violations++ == 0) {
        spdlog::error("PWM frame {}: {} pulse {:.2f} us outside [{}, {}] us", last_frame_, c.name, pulse, c.min_us, c.max_us);
      }
    }
    world_->SetServoTarget(s, calibration_.AngleFromPulseUs(s, pulse));
  }
  world_->SetLedLevels(sim_bus_->led_levels());
}

void ClosedLoop::Tick(int k, TickMode mode) {
  const double t = k * tick_s_;
  const auto c0 = Clock::now();
  PlaceActors(t);
  world_->Forward();
  if (mode != TickMode::kFull) {
    // the floors of `mexi bench`: the scene with rendering, or the scene alone
    if (mode == TickMode::kRenderOnly) {
      renderer_->RenderEyes(world_->data(), world_->eye_camera_id(0), world_->eye_camera_id(1), &left_, &right_);
    }
    const auto c1 = Clock::now();
    world_->Step(steps_per_tick_);
    times_.render_s += Seconds(c0, c1);
    times_.physics_s += Seconds(c1, Clock::now());
    return;
  }
  for (std::size_t s = 0; s < kServoCount; ++s) {
    positions_[s] = world_->ServoPosition(s);
    pulses_us_[s] = sim_bus_ ? sim_bus_->pulse_us(s) : calibration_.PulseUsFromAngle(s, states_.position_rad[s]);
  }

  // sense: both eyes, the truth about them, the microphones
  if (camera_capture_) {
    // hardware mode: the real camera's frame, at the eye's size, for both eyes
    if (camera_capture_->read(camera_frame_) && !camera_frame_.empty()) {
      cv::resize(camera_frame_, camera_eye_, cv::Size(config_.render.eye_width_px, config_.render.eye_height_px));
    } else {
      camera_ended_ = true;
      if (camera_eye_.empty()) camera_eye_ = cv::Mat::zeros(config_.render.eye_height_px, config_.render.eye_width_px, CV_8UC3);
    }
    left_ = camera_eye_;
    right_ = camera_eye_;
  } else {
    renderer_->RenderEyes(world_->data(), world_->eye_camera_id(0), world_->eye_camera_id(1), &left_, &right_);
  }
  ComputeGroundTruth(*world_, scene_.actors, camera_, &truth_);
  Hear(t);
  const auto c1 = Clock::now();
  perception_->SetEyePoses({positions_[Index(Servo::kEyeLeftPan)], positions_[Index(Servo::kEyeLeftTilt)]},
                           {positions_[Index(Servo::kEyeRightPan)], positions_[Index(Servo::kEyeRightTilt)]});
  perception_->SetHeadPose({positions_[Index(Servo::kNeckPan)], positions_[Index(Servo::kNeckTilt)]});
  perception_->Process(left_, right_, sound_, &percepts_);
  percepts_.t_s = t;
  const auto c2 = Clock::now();

  // decide: the model tower sees this tick's percepts and the servos as the bus reports them
  const ServoCommands& decided = tower_->Tick(t, k == 0 ? 0.0 : tick_s_, percepts_, states_);
  double speech_s = 0;
  if (source_ == CommandSource::kModelTower) {
    commands_ = decided;
    // timed apart: synthesising an utterance is not the model tower's cost
    if (speech_) {
      const auto s0 = Clock::now();
      speech_->Tick(t, percepts_, *tower_, &commands_);
      speech_s = Seconds(s0, Clock::now());
    }
  } else {
    while (next_script_ < scenario_.servo_script.size() && scenario_.servo_script[next_script_].t_s <= t + 1e-9) {
      const ServoKeyframe& key = scenario_.servo_script[next_script_++];
      for (std::size_t s = 0; s < kServoCount; ++s) {
        if (!key.target_rad[s]) continue;
        commands_.target_rad[s] = *key.target_rad[s];
        commands_.velocity_rad_s[s] = key.velocity_rad_s;
      }
      if (key.led_level) commands_.led_level = *key.led_level;
    }
  }
  const auto c3 = Clock::now();

  // act: the commands go on the wire at t; physics follows the servos PWM frame by PWM frame
  bus_status_ = bus_->Write(t, commands_);
  double firmware_s = Seconds(c3, Clock::now()), physics_s = 0;
  const int steps_per_frame = steps_per_tick_ / frames_per_tick_;
  for (int i = 0; i < steps_per_tick_; ++i) {
    const double t_step = t + i * world_->timestep_s();
    const auto f0 = Clock::now();
    if (sim_bus_ != nullptr) {
      // the firmware in-process: its 20 ms frames set the servos' set points
      sim_bus_->Advance(t_step);
      ApplyPwmFrame();
    } else if (i % steps_per_frame == 0) {
      // mock and serial: the servos follow what the bus reports, once a PWM frame; on a real
      // line that is the firmware's ramp as Get Position reads it back
      if (pacer_) pacer_(t_step);
      const BusStatus read = bus_->Read(t_step, &states_);
      if (read != BusStatus::kOk) bus_status_ = read;
      for (std::size_t s = 0; s < kServoCount; ++s) world_->SetServoTarget(s, states_.position_rad[s]);
      world_->SetLedLevels(commands_.led_level);
    }
    const auto f1 = Clock::now();
    world_->Step(1);
    firmware_s += Seconds(f0, f1);
    physics_s += Seconds(f1, Clock::now());
  }
  if (sim_bus_ != nullptr) {
    const auto f2 = Clock::now();
    bus_->Read(t + tick_s_, &states_);
    firmware_s += Seconds(f2, Clock::now());
  }

  times_.render_s += Seconds(c0, c1);
  times_.perception_s += Seconds(c1, c2);
  times_.model_s += Seconds(c2, c3) - speech_s;
  times_.speech_s += speech_s;
  times_.firmware_s += firmware_s;
  times_.physics_s += physics_s;
}

}  // namespace mexi
