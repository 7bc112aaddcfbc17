#include "emotion/model_tower.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <spdlog/spdlog.h>

#include "behavior/faulty_behavior.h"
#include "common/allocation_counter.h"
#include "common/yaml_fields.h"

namespace mexi {
namespace {

constexpr double kDt = 0.04;  // 25 Hz

std::unique_ptr<ModelTower> ShippedTower() {
  return ModelTower::FromFiles(MEXI_SOURCE_DIR "/config/behavior.yaml", MEXI_SOURCE_DIR "/config/emotion.yaml");
}

// a face at a fixed direction of the neck base, seen head-relative; servos follow their
// targets at the commanded speed (no physics, no rendering)
struct Scene {
  double face_azimuth_rad = 0.3;
  double face_elevation_rad = 0.05;
  double t0_s = 2.0;     // the person starts walking up
  double ramp_s = 10.0;  // ... and stands in front of MEXI after this long
  double held_strength = 0.8;

  double Strength(double t_s) const {
    if (t_s <= t0_s) return 0.0;
    return held_strength * std::min(1.0, (t_s - t0_s) / ramp_s);
  }

  void Perceive(double t_s, const ServoStates& states, PerceptFrame* frame) const {
    frame->t_s = t_s;
    frame->percepts.clear();
    const double strength = Strength(t_s);
    if (strength <= 0.0) return;
    Percept p;
    p.type = PerceptType::kFace;
    p.strength = strength;
    p.azimuth_rad = face_azimuth_rad - states.position_rad[Index(Servo::kNeckPan)];
    p.elevation_rad = face_elevation_rad - states.position_rad[Index(Servo::kNeckTilt)];
    frame->percepts.push_back(p);
  }

  static void MoveServos(const ServoCommands& cmd, ServoStates* states) {
    for (std::size_t s = 0; s < kServoCount; ++s) {
      const double step = (cmd.velocity_rad_s[s] > 0.0 ? cmd.velocity_rad_s[s] : 10.0) * kDt;
      double& x = states->position_rad[s];
      x += std::clamp(cmd.target_rad[s] - x, -step, step);
    }
    states->led_level = cmd.led_level;
  }
};

struct Sample {
  double t_s, ff_weight, la_weight, ff_influence, ff_gain, smile_gain, drive, joy;
};

std::vector<Sample> RunSession(const Scene& scene, double duration_s) {
  auto tower = ShippedTower();
  const BehaviorSystem& bs = tower->behaviors();
  const std::size_t ff = *bs.Find("FollowFace");
  const std::size_t la = *bs.Find("LookAround");
  const std::size_t smile = *bs.Find("Smile");
  ServoStates states;
  PerceptFrame frame;
  frame.percepts.reserve(8);
  std::vector<Sample> trace;
  const int ticks = static_cast<int>(std::lround(duration_s / kDt));
  for (int k = 1; k <= ticks; ++k) {
    const double t_s = k * kDt;
    scene.Perceive(t_s, states, &frame);
    const ServoCommands& cmd = tower->Tick(t_s, kDt, frame, states);
    Scene::MoveServos(cmd, &states);
    trace.push_back({t_s, bs.max_weight()[ff], bs.max_weight()[la], bs.influence()[ff], bs.gain(ff), bs.gain(smile),
                     tower->emotions().Strength("communication"), tower->emotions().Strength("joy")});
  }
  return trace;
}

// the first index >= from where pred holds, or -1
template <class P>
int First(const std::vector<Sample>& trace, int from, P pred) {
  for (int k = std::max(from, 0); k < static_cast<int>(trace.size()); ++k) {
    if (pred(trace[k])) return k;
  }
  return -1;
}

class Figure6 : public ::testing::TestWithParam<Scene> {};

std::string SessionName(const ::testing::TestParamInfo<Scene>& param) {
  static const char* const kNames[] = {"PaperLike", "SlowFromTheRight", "QuickAndClose"};
  return kNames[param.index];
}

// paper §6 / SPEC §6: the event order t1 < t2 < t3 < t4 < t5 in the closed loop
TEST_P(Figure6, EventsHappenInOrder) {
  const std::vector<Sample> trace = RunSession(GetParam(), 60.0);
  const int n = static_cast<int>(trace.size());
  const int one_s = static_cast<int>(std::lround(1.0 / kDt));

  // before anyone comes: LookAround rules, FollowFace has no vote
  EXPECT_EQ(trace[10].ff_weight, 0.0);
  EXPECT_EQ(trace[10].la_weight, 0.5);

  // t1: FollowFace outweighs LookAround and wins (influence 1); joy 1, Smile's gain 1
  const int t1 = First(trace, 0, [](const Sample& s) { return s.ff_weight > s.la_weight && s.ff_influence == 1.0; });
  ASSERT_GE(t1, 0);
  EXPECT_EQ(trace[t1].joy, 1.0);
  EXPECT_EQ(trace[t1].smile_gain, 1.0);
  ASSERT_LT(t1 + one_s, n);
  EXPECT_LT(trace[t1 + one_s].drive, trace[t1].drive);  // the communication drive falls
  // t2: the drive goes below its lower threshold 0 and FollowFace's gain starts falling
  const int t2 = First(trace, t1, [](const Sample& s) { return s.drive < 0.0; });
  ASSERT_GT(t2, t1);
  ASSERT_LT(t2 + 1, n);
  EXPECT_LT(trace[t2 + 1].ff_gain, trace[t2 - 1].ff_gain);
  // t3: LookAround's weight is the highest again
  const int t3 = First(trace, t2, [](const Sample& s) { return s.la_weight > s.ff_weight; });
  ASSERT_GT(t3, t2);
  EXPECT_EQ(trace[t3].ff_influence, 0.0);
  EXPECT_LT(trace[t3].drive, 0.0);
  // t4: the drive is above its upper threshold 0 again and FollowFace's gain rises
  const int t4 = First(trace, t3, [](const Sample& s) { return s.drive > 0.0; });
  ASSERT_GT(t4, t3);
  ASSERT_LT(t4 + 1, n);
  EXPECT_GT(trace[t4 + 1].ff_gain, trace[t4].ff_gain);
  // t5: FollowFace wins again; joy is set again, Smile's gain is 1 again
  const int t5 = First(trace, t4, [](const Sample& s) { return s.ff_weight > s.la_weight && s.ff_influence == 1.0; });
  ASSERT_GT(t5, t4);
  EXPECT_EQ(trace[t5].joy, 1.0);
  EXPECT_EQ(trace[t5].smile_gain, 1.0);

  // between t1 and t3 FollowFace keeps winning; between t3 and t5 LookAround does
  for (int k = t1; k < t3; ++k) ASSERT_EQ(trace[k].ff_influence, 1.0) << trace[k].t_s;
  for (int k = t3; k < t5; ++k) ASSERT_LT(trace[k].ff_weight, trace[k].la_weight) << trace[k].t_s;
  RecordProperty("t1_s", std::to_string(trace[t1].t_s));
  RecordProperty("t5_s", std::to_string(trace[t5].t_s));
  std::printf("t1 %.2f  t2 %.2f  t3 %.2f  t4 %.2f  t5 %.2f s\n", trace[t1].t_s, trace[t2].t_s, trace[t3].t_s,
              trace[t4].t_s, trace[t5].t_s);
}

INSTANTIATE_TEST_SUITE_P(Sessions, Figure6,
                         ::testing::Values(Scene{},                            // paper-like
                                           Scene{-0.4, 0.0, 5.0, 20.0, 0.8},   // slower, right
                                           Scene{0.1, -0.1, 1.0, 4.0, 0.95}),  // quick, close
                         SessionName);

// runs two towers side by side for 60 s in the walk-up scene; check(k, a's, b's commands)
// after every tick; returns the heap allocations of a's ticks
template <class Check>
long SideBySide(ModelTower* a, ModelTower* b, Check check) {
  Scene scene;
  ServoStates sa, sb;
  PerceptFrame frame;
  frame.percepts.reserve(8);
  long allocations = 0;
  for (int k = 1; k <= 1500; ++k) {
    const double t_s = k * kDt;
    scene.Perceive(t_s, sa, &frame);
    testing::CountAllocations counting;
    const ServoCommands& ca = a->Tick(t_s, kDt, frame, sa);
    allocations += counting.Stop();
    scene.Perceive(t_s, sb, &frame);
    const ServoCommands& cb = b->Tick(t_s, kDt, frame, sb);
    check(k, ca, cb);
    Scene::MoveServos(ca, &sa);
    Scene::MoveServos(cb, &sb);
  }
  return allocations;
}

GTEST_TEST(ModelTower, TickAllocatesNothingAndIsDeterministic) {
  auto a = ShippedTower();
  auto b = ShippedTower();
  const long allocations = SideBySide(a.get(), b.get(), [](int k, const ServoCommands& ca, const ServoCommands& cb) {
    for (std::size_t s = 0; s < kServoCount; ++s) {
      ASSERT_EQ(ca.target_rad[s], cb.target_rad[s]) << "tick " << k;
      ASSERT_EQ(ca.velocity_rad_s[s], cb.velocity_rad_s[s]) << "tick " << k;
    }
  });
  EXPECT_EQ(allocations, 0);
}

// numbers that go wrong (docs/reliability.md, "Summary"): the shipped tower plus a behaviour
// that votes for NaN on the neck for the first 40 s: the commands stay finite, the tower moves
// exactly as the one without it, the counter counts, and the tick still allocates nothing (its
// log included); then it votes sanely and wins
GTEST_TEST(ModelTower, ABehaviourEmittingNaNIsDroppedAndAllocatesNothing) {
  spdlog::set_pattern("%^%l%$: %v");  // as mexi's main sets it (a time stamp pattern caches the zone once)
  const auto tower = [](bool with_faulty) {
    BehaviorSystemConfig behaviors = LoadBehaviorSystemConfig(MEXI_SOURCE_DIR "/config/behavior.yaml");
    if (with_faulty) {
      BehaviorSpec spec;
      spec.file = "test.yaml";
      spec.node = yaml::LoadText(
          "{servos: [neck_pan, neck_tilt], field: nominal, value: nan, vote: 1.0,"
          " nominal_rad: 0.3, bad_until_s: 40}",
          "test.yaml");
      spec.name = "Broken";
      spec.type = "Faulty";
      behaviors.behaviors.push_back(spec);
    }
    return std::make_unique<ModelTower>(behaviors, LoadEmotionParams(MEXI_SOURCE_DIR "/config/emotion.yaml"),
                                        testing::FactoryWithFaulty());
  };
  auto a = tower(true);
  auto b = tower(false);  // the same without it
  const int bad_until = 40 * 25;
  const long allocations = SideBySide(a.get(), b.get(), [&](int k, const ServoCommands& ca, const ServoCommands& cb) {
    for (std::size_t s = 0; s < kServoCount; ++s) {
      ASSERT_TRUE(std::isfinite(ca.target_rad[s]) && std::isfinite(ca.velocity_rad_s[s])) << "tick " << k;
      if (k < bad_until) {
        ASSERT_EQ(ca.target_rad[s], cb.target_rad[s]) << "tick " << k;
      }
    }
    if (k > bad_until) {
      ASSERT_EQ(ca.target_rad[Index(Servo::kNeckPan)], 0.3) << "tick " << k;
    }
  });
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(a->behaviors().rejected_values(), 2u * (bad_until - 1));
  EXPECT_EQ(b->behaviors().rejected_values(), 0u);
}

GTEST_TEST(ModelTower, TraceSignalsAreReadable) {
  auto tower = ShippedTower();
  const auto& names = tower->signal_names();
  ASSERT_EQ(names.size(), 4 * tower->behaviors().size() + 7);
  EXPECT_EQ(names[0], "behavior.LookAround.vote");
  EXPECT_EQ(names[7], "behavior.FollowFace.influence");
  EXPECT_EQ(names.back(), "drive.exploration");
  PerceptFrame frame;
  frame.percepts.push_back({.type = PerceptType::kFace, .strength = 0.7});
  tower->Tick(kDt, kDt, frame, ServoStates{});
  std::vector<double> values(names.size(), -1.0);
  tower->ReadSignals(values);
  EXPECT_EQ(values[0], 0.5);                 // LookAround vote
  EXPECT_EQ(values[1], 1.0);                 // gain
  EXPECT_EQ(values[4], 0.7);                 // FollowFace vote
  EXPECT_EQ(values[6], 0.7);                 // weight
  EXPECT_EQ(values[7], 1.0);                 // influence
  EXPECT_EQ(values[names.size() - 7], 1.0);  // emotion.joy: FollowFace started to dominate
}

// a synthetic world: actors at fixed directions from the neck base, seen by the eye camera
// within +-half_fov_rad of its axis; sounds are always heard
struct Actor {
  PerceptType type = PerceptType::kFace;
  double azimuth_rad = 0.0;
  double elevation_rad = 0.0;
  double distance_m = std::numeric_limits<double>::quiet_NaN();
  double from_s = 0.0;
  double until_s = 1e9;
  double strength = 0.0;
};

struct World {
  std::vector<Actor> actors;
  double half_fov_rad = 0.6;

  void Perceive(double t_s, const ServoStates& states, PerceptFrame* frame) const {
    frame->t_s = t_s;
    frame->percepts.clear();
    const double eye_pan = states.position_rad[Index(Servo::kEyeLeftPan)];
    for (const Actor& a : actors) {
      if (t_s < a.from_s || t_s >= a.until_s) continue;
      Percept p;
      p.type = a.type;
      p.strength = a.strength;
      p.azimuth_rad = a.azimuth_rad - states.position_rad[Index(Servo::kNeckPan)];
      p.elevation_rad = a.elevation_rad - states.position_rad[Index(Servo::kNeckTilt)];
      p.distance_m = a.distance_m;
      if (a.type != PerceptType::kNoise && std::abs(p.azimuth_rad - eye_pan) > half_fov_rad) continue;
      frame->percepts.push_back(p);
    }
  }
};

// runs the shipped tower in `world` and calls probe(t_s, tower, frame) after every tick
template <class Probe>
void RunWorld(const World& world, double duration_s, Probe probe) {
  auto tower = ShippedTower();
  ServoStates states;
  PerceptFrame frame;
  const int ticks = static_cast<int>(std::lround(duration_s / kDt));
  for (int k = 1; k <= ticks; ++k) {
    const double t_s = k * kDt;
    world.Perceive(t_s, states, &frame);
    Scene::MoveServos(tower->Tick(t_s, kDt, frame, states), &states);
    probe(t_s, *tower, frame);
  }
}

constexpr double kNever = -1.0;

void Mark(double* at, bool condition, double t_s) {
  if (*at == kNever && condition) *at = t_s;
}

GTEST_TEST(ClosedLoop, TheToySatisfiesThePlayingDriveWithJoy) {
  World world;
  world.actors.push_back({.type = PerceptType::kToy, .azimuth_rad = 0.2, .from_s = 3.0, .strength = 0.7});
  double t_follow = kNever, t_joy = kNever, t_sated = kNever;
  RunWorld(world, 30.0, [&](double t_s, const ModelTower& m, const PerceptFrame&) {
    const auto& bs = m.behaviors();
    const std::size_t toy = *bs.Find("FollowToy");
    Mark(&t_follow, bs.influence()[toy] == 1.0, t_s);
    Mark(&t_joy, m.emotions().Strength("joy") == 1.0 && bs.gain(*bs.Find("Smile")) == 1.0, t_s);
    Mark(&t_sated, m.emotions().Strength("playing") < 0.0, t_s);
  });
  std::printf("follow toy %.2f  playing sated %.2f s\n", t_follow, t_sated);
  EXPECT_GE(t_follow, 3.0);
  EXPECT_EQ(t_joy, t_follow);
  EXPECT_GT(t_sated, t_follow);
  EXPECT_LT(t_sated, 10.0);
}

GTEST_TEST(ClosedLoop, TuxCausesDisgustAndMexiTurnsAway) {
  World world;
  world.actors.push_back({.type = PerceptType::kTux, .azimuth_rad = 0.1, .from_s = 1.0, .strength = 0.6});
  double t_disgust = kNever, t_avoid = kNever, t_gone = kNever, t_relief = kNever;
  std::uint8_t disgusted_led = 0;
  RunWorld(world, 40.0, [&](double t_s, const ModelTower& m, const PerceptFrame& frame) {
    const auto& bs = m.behaviors();
    const double disgust = m.emotions().Strength("disgust");
    Mark(&t_disgust,
         disgust >= 0.5 && bs.gain(*bs.Find("AvoidTux")) == 1.0 && bs.gain(*bs.Find("LookDisgusted")) == 1.0, t_s);
    if (t_disgust != kNever) {
      Mark(&t_avoid, bs.accumulator().top(Index(Servo::kNeckPan)) == static_cast<int>(*bs.Find("AvoidTux")), t_s);
      if (t_avoid != kNever && disgusted_led == 0) disgusted_led = m.commands().led_level[7];
    }
    if (t_avoid != kNever) Mark(&t_gone, frame.Strongest(PerceptType::kTux) == nullptr, t_s);
    if (t_gone != kNever) Mark(&t_relief, disgust < 0.5, t_s);
  });
  ASSERT_NE(t_disgust, kNever);
  EXPECT_GT(t_disgust, 1.5);  // after_s 0.5, then 0.5 per second
  EXPECT_GT(t_avoid, 0.0);
  EXPECT_GT(t_gone, t_avoid);
  EXPECT_GT(t_relief, t_gone);
  EXPECT_EQ(disgusted_led, 255);  // LookDisgusted's right outer block
  std::printf("disgust %.2f  avoid %.2f  gone %.2f  relief %.2f s\n", t_disgust, t_avoid, t_gone, t_relief);
}

GTEST_TEST(ClosedLoop, NobodyForALongTimeMakesMexiSadAndAFaceCheersItUp) {
  World world;
  world.actors.push_back({.type = PerceptType::kFace, .azimuth_rad = 0.0, .from_s = 50.0, .strength = 0.8});
  world.half_fov_rad = 3.2;
  double t_sad = kNever, t_shown = kNever, peak = 0.0, after_face = 1.0;
  RunWorld(world, 56.0, [&](double t_s, const ModelTower& m, const PerceptFrame&) {
    const auto& bs = m.behaviors();
    const double sadness = m.emotions().Strength("sadness");
    if (t_s < 30.0) {
      ASSERT_EQ(sadness, 0.0) << t_s;
    }
    Mark(&t_sad, sadness >= 0.6 && bs.gain(*bs.Find("LookSad")) == 1.0, t_s);
    Mark(&t_shown, m.commands().target_rad[Index(Servo::kEarLeftTilt)] == 0.7, t_s);
    if (t_s < 50.0) peak = std::max(peak, sadness);
    if (t_s > 55.0) after_face = std::min(after_face, sadness);
  });
  std::printf("sad %.2f  peak %.3f  after the face %.3f\n", t_sad, peak, after_face);
  EXPECT_GT(t_sad, 40.0);
  EXPECT_LT(t_sad, 50.0);
  EXPECT_EQ(t_shown, t_sad + kDt);    // the drooping ears from the next tick
  EXPECT_LT(after_face, peak - 0.2);  // joy inhibits sadness
}

GTEST_TEST(ClosedLoop, AFaceTooCloseForTooLongMakesMexiAngry) {
  World world;
  world.actors.push_back(
      {.type = PerceptType::kFace, .azimuth_rad = 0.0, .distance_m = 0.25, .from_s = 1.0, .strength = 0.97});
  world.half_fov_rad = 3.2;
  double t_angry = kNever;
  bool angry_brows = false;
  RunWorld(world, 40.0, [&](double t_s, const ModelTower& m, const PerceptFrame&) {
    const auto& bs = m.behaviors();
    // config/emotion.yaml: anger starts after the face has been this close for after_s = 2 s
    if (t_s < 3.0) {
      ASSERT_EQ(m.emotions().Strength("anger"), 0.0) << t_s;
    }
    Mark(&t_angry, m.emotions().Strength("anger") >= 0.6 && bs.gain(*bs.Find("LookAngry")) == 1.0, t_s);
    angry_brows = angry_brows || m.commands().led_level == bs.output(*bs.Find("LookAngry")).led_level;
  });
  std::printf("angry %.2f s\n", t_angry);
  EXPECT_GT(t_angry, 3.0);
  EXPECT_LT(t_angry, 40.0);
  EXPECT_TRUE(angry_brows);
}

}  // namespace
}  // namespace mexi
