#include "emotion/emotion_engine.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "behavior/behavior_system.h"
#include "common/input_error.h"
#include "common/yaml_fields.h"

namespace mexi {
namespace {

constexpr double kDt = 0.04;
constexpr double kTol = 1e-12;

// behaviours: 0 LookAround (coop), 1 FollowFace (comp), 2 FollowToy (comp), 3 Smile (coop),
// 4 LookSad (coop)
const std::vector<BehaviorInfo> kBehaviors = {{"LookAround", VoteMode::kCooperative},
                                              {"FollowFace", VoteMode::kCompetitive},
                                              {"FollowToy", VoteMode::kCompetitive},
                                              {"Smile", VoteMode::kCooperative},
                                              {"LookSad", VoteMode::kCooperative}};

// the engine with scripted influences, votes and percepts
struct Rig {
  explicit Rig(const std::string& yaml)
      : dut(ParseEmotionParams(yaml::LoadText(yaml, "t.yaml"), "t.yaml"), kBehaviors) {}

  void Step(int ticks = 1) {
    for (int k = 0; k < ticks; ++k) {
      t_s += kDt;
      dut.Update(t_s, kDt, frame, BehaviorFeedback{influence, vote}, gains);
    }
  }

  EmotionEngine dut;
  double t_s = 0.0;
  std::vector<double> gains = std::vector<double>(5, 0.5);
  std::vector<double> influence = std::vector<double>(5, 0.0);
  std::vector<double> vote = std::vector<double>(5, 0.0);
  PerceptFrame frame;
};

const char* kOneDrive = R"(
emotions: [{name: joy, threshold: 1.0, decay_per_s: 0.1, gain_fall_per_s: 0.25, behaviors: [Smile]}]
drives:
  - {name: communication, initial: 0.0, excitation_per_s: 0.02, satisfaction_per_s: 0.1,
     upper_threshold: 0.0, lower_threshold: 0.0, gain_rise_per_s: 0.1, gain_fall_per_s: 0.2,
     priority: 1, satisfied_by: [FollowFace]}
exploration: {behaviors: [LookAround], gain: 1.0}
stimuli:
  - {emotion: joy, on: dominance_start, behavior: FollowFace, set_to: 1.0}
)";

GTEST_TEST(EmotionEngine, DriveExcitationAndSatisfaction) {
  Rig rig(kOneDrive);
  EXPECT_EQ(rig.dut.drive(0), 0.0);
  rig.Step(10);
  EXPECT_NEAR(rig.dut.drive(0), 10 * 0.02 * kDt, kTol);
  EXPECT_EQ(rig.dut.exploration(), 1.0);
  EXPECT_EQ(rig.gains[0], 1.0);  // exploration keeps LookAround at its gain
  // competitive: an influence just under 1 does not dominate
  rig.influence[1] = 0.999;
  rig.Step(5);
  EXPECT_NEAR(rig.dut.drive(0), 15 * 0.02 * kDt, kTol);
  EXPECT_FALSE(rig.dut.state().dominates[1]);
  // influence 1: drive falls by (0.1 - 0.02) per second
  rig.influence[1] = 1.0;
  rig.Step(5);
  EXPECT_NEAR(rig.dut.drive(0), 15 * 0.02 * kDt - 5 * 0.08 * kDt, kTol);
  EXPECT_TRUE(rig.dut.state().drive_satisfied[0]);
  EXPECT_EQ(rig.dut.exploration(), 0.0);
  // clamped at -1
  rig.Step(2000);
  EXPECT_EQ(rig.dut.drive(0), -1.0);
}

GTEST_TEST(EmotionEngine, GainsFollowTheDriveThresholds) {
  Rig rig(kOneDrive);
  rig.Step();  // drive 0.0008 >= upper 0: rises by 0.1 * 0.04
  EXPECT_NEAR(rig.gains[1], 0.5 + 0.004, kTol);
  EXPECT_EQ(rig.dut.state().trend[0], GainTrend::kRising);
  rig.Step(200);
  EXPECT_EQ(rig.gains[1], 1.0);  // clamped
  // satisfied until below 0: then falls by 0.2 * 0.04 per tick
  rig.influence[1] = 1.0;
  const double d0 = rig.dut.drive(0);
  const int ticks_to_zero = static_cast<int>(std::floor(d0 / (0.08 * kDt))) + 1;
  rig.Step(ticks_to_zero);
  EXPECT_LT(rig.dut.drive(0), 0.0);
  EXPECT_NEAR(rig.gains[1], 1.0 - 0.2 * kDt, kTol);
  EXPECT_EQ(rig.dut.state().trend[0], GainTrend::kFalling);
  rig.Step(1000);
  EXPECT_EQ(rig.gains[1], 0.0);
}

GTEST_TEST(EmotionEngine, HysteresisBandHoldsTheGain) {
  Rig rig(R"(
emotions: []
drives:
  - {name: communication, initial: -0.1, excitation_per_s: 0.0, upper_threshold: 0.2,
     lower_threshold: -0.2, priority: 1, satisfied_by: [FollowFace]}
)");
  rig.Step(10);
  EXPECT_EQ(rig.gains[1], 0.5);
  EXPECT_EQ(rig.dut.state().trend[0], GainTrend::kHolding);
}

const char* kTwoDrives = R"(
emotions: []
drives:
  - {name: communication, initial: 0.5, excitation_per_s: 0.0, gain_rise_per_s: 0.1,
     gain_fall_per_s: 0.3, priority: 1, satisfied_by: [FollowFace]}
  - {name: playing, initial: 0.5, excitation_per_s: 0.0, gain_rise_per_s: 0.1,
     gain_fall_per_s: 0.3, priority: 2, satisfied_by: [FollowToy]}
)";

GTEST_TEST(EmotionEngine, PriorityResolvesConflictsBetweenDrives) {
  Rig rig(kTwoDrives);
  // no face, a toy: no conflict, playing's gain rises, communication's too (nothing to do)
  rig.vote[2] = 0.7;
  rig.Step();
  EXPECT_NEAR(rig.gains[1], 0.504, kTol);
  EXPECT_NEAR(rig.gains[2], 0.504, kTol);
  // face and toy: both needy and actionable -> communication (priority 1) rises, playing yields
  rig.vote[1] = 0.6;
  rig.Step();
  EXPECT_NEAR(rig.gains[1], 0.508, kTol);
  EXPECT_NEAR(rig.gains[2], 0.504 - 0.3 * kDt, kTol);
  EXPECT_EQ(rig.dut.state().trend[1], GainTrend::kFalling);
  EXPECT_EQ(rig.dut.state().trend[0], GainTrend::kRising);
}

GTEST_TEST(EmotionEngine, SwappedPrioritiesSwapTheWinner) {
  std::string yaml = kTwoDrives;
  yaml.replace(yaml.find("priority: 1"), 11, "priority: 3");
  Rig rig(yaml);
  rig.vote[1] = 0.6;
  rig.vote[2] = 0.7;
  rig.Step();
  EXPECT_NEAR(rig.gains[1], 0.5 - 0.3 * kDt, kTol);
  EXPECT_NEAR(rig.gains[2], 0.504, kTol);
}

GTEST_TEST(EmotionEngine, JoyIsSetWhenFollowFaceStartsToDominate) {
  Rig rig(kOneDrive);
  rig.gains[3] = 0.0;
  rig.Step();
  EXPECT_EQ(rig.dut.emotion(0), 0.0);
  EXPECT_EQ(rig.gains[3], 0.0);
  rig.influence[1] = 1.0;
  rig.Step();
  EXPECT_EQ(rig.dut.emotion(0), 1.0);  // threshold 1 reached: Smile's gain set to 1
  EXPECT_EQ(rig.gains[3], 1.0);
  // Smile does not dominate yet: no decay
  rig.Step(3);
  EXPECT_EQ(rig.dut.emotion(0), 1.0);
  EXPECT_EQ(rig.gains[3], 1.0);
  // Smile dominates (cooperative, influence >= 0.5): decay is switched on at once
  rig.influence[3] = 0.5;
  rig.Step();
  EXPECT_NEAR(rig.dut.emotion(0), 1.0 - 0.1 * kDt, kTol);
  EXPECT_NEAR(rig.gains[3], 1.0 - 0.25 * kDt, kTol);
  // switched on for the following ticks even when Smile no longer dominates
  rig.influence[3] = 0.3;
  rig.Step(4);
  EXPECT_NEAR(rig.dut.emotion(0), 1.0 - 5 * 0.1 * kDt, kTol);
  EXPECT_NEAR(rig.gains[3], 1.0 - 5 * 0.25 * kDt, kTol);
  EXPECT_TRUE(rig.dut.state().decay_on[0]);
  // FollowFace keeps dominating: no new event; when it starts again, joy is set again
  rig.Step(10);
  rig.influence[1] = 0.0;
  rig.Step();
  rig.influence[1] = 1.0;
  rig.Step();
  EXPECT_EQ(rig.dut.emotion(0), 1.0);
  EXPECT_FALSE(rig.dut.state().decay_on[0]);
  EXPECT_EQ(rig.gains[3], 1.0);
}

GTEST_TEST(EmotionEngine, DominanceStartRearmsAfterAGap) {
  std::string yaml = kOneDrive;
  yaml.replace(yaml.find("set_to: 1.0"), 11, "rearm_s: 0.2, set_to: 0.9");
  Rig rig(yaml);
  rig.influence[1] = 1.0;
  rig.Step();
  EXPECT_EQ(rig.dut.emotion(0), 0.9);  // the first start always counts
  rig.influence[3] = 1.0;              // Smile shows: decay on
  rig.Step(5);
  const double decayed = 0.9 - 5 * 0.1 * kDt;
  EXPECT_NEAR(rig.dut.emotion(0), decayed, kTol);
  // a dropout of 3 ticks: 4 ticks (0.16 s) from the last dominating tick to the next
  rig.influence[1] = 0.0;
  rig.Step(3);
  rig.influence[1] = 1.0;
  rig.Step();  // gap 4 ticks = 0.16 s < 0.2 s: no new encounter
  EXPECT_NEAR(rig.dut.emotion(0), decayed - 4 * 0.1 * kDt, kTol);
  rig.influence[1] = 0.0;
  rig.Step(4);
  rig.influence[1] = 1.0;
  rig.Step();  // gap 5 ticks = 0.2 s: joy set again
  EXPECT_EQ(rig.dut.emotion(0), 0.9);
  EXPECT_NEAR(rig.dut.state().dominance_gap_s[1], 5 * kDt, 1e-9);
}

GTEST_TEST(EmotionEngine, PerceptStimuliWithHoldTimeAndDistance) {
  Rig rig(R"(
emotions:
  - {name: disgust, decay_per_s: 0.2, base_decay_per_s: 0.01}
  - {name: anger}
  - {name: sadness}
stimuli:
  - {emotion: disgust, on: percept, percept: tux, min_strength: 0.2, after_s: 0.2, rate_per_s: 0.5}
  - {emotion: anger, on: percept, percept: face, min_strength: 0.5, max_distance_m: 0.4, rate_per_s: 0.3}
  - {emotion: sadness, on: percept_absent, percept: face, min_strength: 0.05, after_s: 1.0, rate_per_s: 0.25}
)");
  rig.frame.percepts.push_back({.type = PerceptType::kTux, .strength = 0.1});
  rig.Step(10);
  EXPECT_EQ(rig.dut.emotion(0), 0.0);  // too weak: only the base decay (clamped at 0)
  rig.frame.percepts[0].strength = 0.6;
  // held since the first tick (t) -> active from t + 0.2 s, i.e. the 6th tick on
  rig.Step(5);
  EXPECT_EQ(rig.dut.emotion(0), 0.0);
  rig.Step(5);
  EXPECT_NEAR(rig.dut.emotion(0), 5 * (0.5 - 0.01) * kDt, kTol);

  // sadness: no face for 1 s (since the first tick at 0.04 s) -> rises from t = 1.04 s on
  EXPECT_EQ(rig.dut.emotion(2), 0.0);  // 20 ticks: t = 0.8 s
  rig.Step(6);                         // 26 ticks: t = 1.04
  EXPECT_NEAR(rig.dut.emotion(2), 0.25 * kDt, kTol);

  // anger: a strong face without a distance does not count; one at 0.3 m does
  rig.frame.percepts.push_back({.type = PerceptType::kFace, .strength = 0.9});
  rig.Step(2);
  EXPECT_EQ(rig.dut.emotion(1), 0.0);
  EXPECT_NEAR(rig.dut.emotion(2), 0.25 * kDt, kTol);  // a face is there: sadness stops
  rig.frame.percepts[1].distance_m = 0.3;
  rig.Step(2);
  EXPECT_NEAR(rig.dut.emotion(1), 2 * 0.3 * kDt, kTol);
  rig.frame.percepts[1].distance_m = 0.5;
  rig.Step(2);
  EXPECT_NEAR(rig.dut.emotion(1), 2 * 0.3 * kDt, kTol);
}

GTEST_TEST(EmotionEngine, InterdependencyNetworkReadsStartOfTickStrengths) {
  Rig rig(R"(
emotions:
  - {name: joy, initial: 1.0}
  - {name: sadness, initial: 0.5}
  - {name: anger, initial: 0.4}
  - {name: disgust, initial: 0.0}
interdependencies:
  - {from: joy, to: sadness, rate_per_s: -0.5}
  - {from: sadness, to: joy, rate_per_s: -0.25}
  - {from: anger, to: disgust, rate_per_s: 0.1}
)");
  rig.Step();
  EXPECT_NEAR(rig.dut.emotion(0), 1.0 - 0.25 * 0.5 * kDt, kTol);
  EXPECT_NEAR(rig.dut.emotion(1), 0.5 - 0.5 * 1.0 * kDt, kTol);
  EXPECT_NEAR(rig.dut.emotion(3), 0.1 * 0.4 * kDt, kTol);
  EXPECT_NEAR(rig.dut.emotion(2), 0.4, kTol);
  EXPECT_NEAR(rig.dut.Strength("disgust"), 0.1 * 0.4 * kDt, kTol);
  EXPECT_TRUE(std::isnan(rig.dut.Strength("boredom")));
}

GTEST_TEST(EmotionEngine, ThresholdCrossingSetsAndReleasesTheGain) {
  Rig rig(R"(
emotions:
  - {name: sadness, threshold: 0.6, gain_fall_per_s: 0.5, behaviors: [LookSad]}
stimuli:
  - {emotion: sadness, on: percept_absent, percept: face, rate_per_s: 1.0}
)");
  rig.gains[4] = 0.0;
  rig.Step(14);  // 0.56
  EXPECT_NEAR(rig.dut.emotion(0), 0.56, 1e-12);
  EXPECT_EQ(rig.gains[4], 0.0);
  rig.Step();  // 0.60: at the threshold
  EXPECT_EQ(rig.gains[4], 1.0);
  rig.frame.percepts.push_back({.type = PerceptType::kFace, .strength = 0.5});
  rig.influence[4] = 0.8;  // shown: decay on, but decay_per_s defaults to 0.1
  rig.Step();
  EXPECT_NEAR(rig.dut.emotion(0), 0.6 - 0.1 * kDt, 1e-12);
  EXPECT_NEAR(rig.gains[4], 1.0 - 0.5 * kDt, 1e-12);
}

GTEST_TEST(EmotionEngine, DriveStimuliRaiseEmotions) {
  // a lonely communication drive makes MEXI sad; an over-satisfied one (<= -0.5) sets joy
  Rig rig(R"(
emotions: [{name: joy}, {name: sadness}]
drives:
  - {name: communication, initial: 0.79, excitation_per_s: 0.25, satisfaction_per_s: 30.0,
     priority: 1, satisfied_by: [FollowFace]}
stimuli:
  - {emotion: sadness, on: drive_above, drive: communication, level: 0.8, rate_per_s: 0.5}
  - {emotion: joy, on: drive_below, drive: communication, level: -0.5, set_to: 0.7}
)");
  rig.Step();  // the condition reads the start-of-tick drive 0.79
  EXPECT_EQ(rig.dut.emotion(1), 0.0);
  EXPECT_NEAR(rig.dut.drive(0), 0.8, kTol);
  rig.Step(2);
  EXPECT_NEAR(rig.dut.emotion(1), 2 * 0.5 * kDt, kTol);
  rig.influence[1] = 1.0;  // satisfied hard: 0.82 - 1.19 = -0.37, then -1
  rig.Step(2);
  EXPECT_EQ(rig.dut.emotion(0), 0.0);
  EXPECT_EQ(rig.dut.drive(0), -1.0);
  rig.Step();
  EXPECT_EQ(rig.dut.emotion(0), 0.7);
  rig.Step();
  EXPECT_EQ(rig.dut.emotion(0), 0.7);  // set once, not every tick
}

// a third drive, declared in config alone, takes part: it gets its behaviours in every
// component, its excitation shows, it wins the conflict by its priority, and its satisfier
// lowers it
GTEST_TEST(EmotionEngine, ANewDriveFromConfigAloneTakesPart) {
  std::string yaml = kTwoDrives;
  yaml += R"(  - {name: curiosity, initial: 0.5, excitation_per_s: 0.05, satisfaction_per_s: 0.4,
     gain_rise_per_s: 0.2, gain_fall_per_s: 0.3, priority: 0, satisfied_by: [LookSad]}
)";
  // priority 0 is out of range: the config reader says so
  EXPECT_THROW(Rig bad(yaml), InputError);
  yaml.replace(yaml.find("priority: 0"), 11, "priority: 3");
  yaml.replace(yaml.find("priority: 1"), 11, "priority: 4");  // communication now last
  Rig rig(yaml);
  EXPECT_GE(rig.dut.excitation().Find("excite.curiosity"), 0);
  EXPECT_GE(rig.dut.evaluation().Find("satisfy.curiosity"), 0);
  EXPECT_GE(rig.dut.conflict().Find("claim.curiosity"), 0);
  EXPECT_GE(rig.dut.configuration().Find("raises.curiosity.LookSad"), 0);
  ASSERT_EQ(rig.dut.drive_count(), 3u);
  EXPECT_EQ(rig.dut.drive_name(2), "curiosity");
  // excitation: 0.5 + 0.05 dt
  rig.Step();
  EXPECT_NEAR(rig.dut.drive(2), 0.5 + 0.05 * kDt, kTol);
  // a face and LookSad vote: curiosity (3) beats communication (4): its gain rises, the other yields
  rig.vote[1] = 0.6;
  rig.vote[4] = 0.6;
  const double g_face = rig.gains[1], g_sad = rig.gains[4];
  rig.Step();
  EXPECT_NEAR(rig.gains[4], g_sad + 0.2 * kDt, kTol);
  EXPECT_NEAR(rig.gains[1], g_face - 0.3 * kDt, kTol);
  EXPECT_EQ(rig.dut.conflict().accumulator.top(0), rig.dut.conflict().Find("claim.curiosity"));
  // LookSad (cooperative) dominating satisfies it: -0.4 + 0.05 per second
  rig.influence[4] = 0.8;
  const double before = rig.dut.drive(2);
  rig.Step();
  EXPECT_NEAR(rig.dut.drive(2), before + (0.05 - 0.4) * kDt, kTol);
  EXPECT_TRUE(rig.dut.state().drive_satisfied[2]);
  // and the trace has it
  const auto& names = rig.dut.signal_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "drive.curiosity"), names.end());
}

GTEST_TEST(EmotionEngine, ADisabledStimulusIsCheckedButHasNoEffect) {
  const char* yaml = R"(
emotions: [{name: anger}]
stimuli:
  - {emotion: anger, on: percept, percept: face, min_strength: 0.5, rate_per_s: 1.0, enabled: false}
  - {emotion: anger, on: percept, percept: face, min_strength: 0.5, rate_per_s: 0.5, gain: 0.5}
)";
  Rig rig(yaml);
  rig.frame.percepts.push_back({.type = PerceptType::kFace, .strength = 0.9});
  rig.Step(10);
  // only the enabled rule, weighed by its gain
  EXPECT_NEAR(rig.dut.emotion(0), 10 * 0.5 * 0.5 * kDt, kTol);
  EXPECT_EQ(rig.dut.evaluation().Find("stimulus0.anger.percept"), -1);
  EXPECT_GE(rig.dut.evaluation().Find("stimulus1.anger.percept"), 0);
  // an unknown emotion in a disabled rule is still an error
  std::string bad = yaml;
  bad.replace(bad.find("{emotion: anger, on: percept, percept: face, min_strength: 0.5, rate_per_s: 1.0"), 16,
              "{emotion: angr, ");
  EXPECT_THROW(Rig r(bad), InputError);
}

GTEST_TEST(EmotionEngine, AnOversatisfiedDriveWithTheFaceStillThereRaisesAnger) {
  Rig rig(R"(
emotions: [{name: anger}]
drives:
  - {name: communication, initial: -0.5, excitation_per_s: 0.0, priority: 1, satisfied_by: [FollowFace]}
stimuli:
  - {emotion: anger, on: drive_below, drive: communication, level: -0.25, percept: face,
     min_strength: 0.95, rate_per_s: 0.6}
)");
  rig.frame.percepts.push_back({.type = PerceptType::kFace, .strength = 0.9});  // not forced: too weak
  rig.Step(5);
  EXPECT_EQ(rig.dut.emotion(0), 0.0);
  rig.frame = PerceptFrame{};
  rig.frame.percepts.push_back({.type = PerceptType::kFace, .strength = 0.97});
  rig.Step(5);
  EXPECT_NEAR(rig.dut.emotion(0), 5 * 0.6 * kDt, kTol);
}

GTEST_TEST(EmotionEngine, ResetRestoresTheInitialState) {
  Rig rig(kOneDrive);
  rig.influence[1] = 1.0;
  rig.Step(20);
  rig.dut.Reset();
  EXPECT_EQ(rig.dut.drive(0), 0.0);
  EXPECT_EQ(rig.dut.emotion(0), 0.0);
  std::vector<double> signals(rig.dut.signal_names().size());
  rig.dut.ReadSignals(signals);
  EXPECT_EQ(signals, std::vector<double>({0.0, 0.0, 0.0}));
}

}  // namespace
}  // namespace mexi

namespace mexi {
namespace {

// the shipped config/emotion.yaml with scripted influences: each of the three drive rules
// raises its emotion, and the percept-only rules that are switched off do not
struct ShippedRig {
  ShippedRig()
      : behaviors(LoadBehaviorSystemConfig(MEXI_SOURCE_DIR "/config/behavior.yaml")),
        dut(LoadEmotionParams(MEXI_SOURCE_DIR "/config/emotion.yaml"), behaviors) {
    gains.assign(behaviors.gains().begin(), behaviors.gains().end());
    influence.assign(behaviors.size(), 0.0);
    vote.assign(behaviors.size(), 0.0);
  }
  std::size_t B(const char* name) const { return *behaviors.Find(name); }
  double E(const char* name) const { return dut.Strength(name); }
  void Step(int ticks = 1) {
    for (int k = 0; k < ticks; ++k) {
      t_s += kDt;
      dut.Update(t_s, kDt, frame, BehaviorFeedback{influence, vote}, gains);
    }
  }
  void Face(double strength) {
    frame = PerceptFrame{};
    frame.percepts.push_back({.type = PerceptType::kFace, .strength = strength});
    vote[B("FollowFace")] = strength;
  }
  BehaviorSystem behaviors;
  EmotionEngine dut;
  double t_s = 0.0;
  std::vector<double> gains, influence, vote;
  PerceptFrame frame;
};

GTEST_TEST(ShippedEmotionConfig, UnsatisfiedCommunicationMakesSad) {
  ShippedRig rig;
  rig.Step(static_cast<int>(29.9 / kDt));
  EXPECT_EQ(rig.E("sadness"), 0.0);
  EXPECT_GT(rig.E("communication"), 0.5);
  rig.Step(static_cast<int>(1.0 / kDt));
  EXPECT_GT(rig.E("sadness"), 0.02);
}

GTEST_TEST(ShippedEmotionConfig, FulfilledCommunicationSetsJoyAgain) {
  ShippedRig rig;
  rig.Step(static_cast<int>(5.0 / kDt));  // drive 0.1
  rig.Face(0.8);
  rig.influence[rig.B("FollowFace")] = 1.0;
  rig.Step();
  EXPECT_EQ(rig.E("joy"), 1.0);         // paper §6: FollowFace starts to satisfy the drive
  rig.influence[rig.B("Smile")] = 0.6;  // Smile shows it: decay switched on
  rig.Step(static_cast<int>(1.0 / kDt));
  EXPECT_LT(rig.E("joy"), 0.95);
  EXPECT_GT(rig.E("communication"), 0.0);
  while (rig.E("communication") > -0.01 - 1e-9) rig.Step();
  EXPECT_LT(rig.E("joy"), 0.95);  // the rule reads the start-of-tick drive
  rig.Step();
  EXPECT_EQ(rig.E("joy"), 1.0);  // back to homeostasis: fulfilled
}

GTEST_TEST(ShippedEmotionConfig, OversatisfiedCommunicationWithTheFaceForcedMakesAngry) {
  for (const double strength : {0.9, 0.97}) {
    ShippedRig rig;
    rig.Face(strength);
    rig.influence[rig.B("FollowFace")] = 1.0;
    rig.Step(static_cast<int>(6.0 / kDt));  // 0 - 0.08 * 6 = -0.48
    EXPECT_LT(rig.E("communication"), -0.4);
    if (strength < 0.95) {
      EXPECT_EQ(rig.E("anger"), 0.0) << "a face that is not forced on MEXI makes no anger";
    } else {
      EXPECT_GT(rig.E("anger"), 0.3);
    }
  }
}

}  // namespace
}  // namespace mexi
