#include "scenario/scenario.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "common/bad_number_cases.h"
#include "common/input_error.h"

namespace mexi {
namespace {

using ::testing::HasSubstr;

// parses and returns the error it raised
InputError ErrorOf(const std::string& yaml) {
  try {
    ParseScenario(yaml, "bad.yaml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << yaml;
  return InputError("", 0, "");
}

constexpr char kValid[] = R"(
name: demo
duration: 10
seed: 7
actors:
  - name: visitor
    type: face
    texture: photo:astronaut
    path:
      - {t: 0, pos: [3, 0, 0.5]}
      - {t: 10, pos: [1, 0, 0.5]}
  - name: toy
    type: toy
    color: [0.1, 0.8, 0.2]
    interpolation: smooth
    path:
      - {t: 0, pos: [1, 1, 0], yaw: 0.5}
      - {t: 4, pos: [1, -1, 0]}
sounds:
  - {t: 2, pos: [1, 1, 0.5], loudness: 0.8, duration: 1.0}
servo_script:
  - {t: 0, targets: {neck_pan: 0.5}, velocity: 1.0}
  - {t: 1, targets: {mouth_upper_left: -0.2}, leds: [0, 0, 0, 0, 255, 255, 255, 255]}
expect:
  - {event: "truth.visitor.distance < 1.5", name: near}
  - {event: "servo.neck_pan.position > 0.4", name: turned, after: near}
  - {order: [near, turned]}
  - {range: servo.neck_pan.position, min: -1, max: 1, within: [0, 5]}
)";

TEST(ScenarioTest, ParsesEveryField) {
  const Scenario s = ParseScenario(kValid, "demo.yaml");
  EXPECT_EQ(s.name, "demo");
  EXPECT_DOUBLE_EQ(s.duration_s, 10.0);
  EXPECT_EQ(s.seed, 7u);
  ASSERT_EQ(s.actors.size(), 2u);
  EXPECT_EQ(s.actors[0].type, ActorType::kFace);
  EXPECT_EQ(s.actors[0].texture, "photo:astronaut");
  EXPECT_EQ(s.actors[0].line, 6);
  EXPECT_EQ(s.actors[1].type, ActorType::kToy);
  EXPECT_DOUBLE_EQ(s.actors[1].color->y(), 0.8);
  ASSERT_EQ(s.sounds.size(), 1u);
  EXPECT_DOUBLE_EQ(s.sounds[0].loudness, 0.8);
  ASSERT_EQ(s.servo_script.size(), 2u);
  EXPECT_DOUBLE_EQ(*s.servo_script[0].target_rad[Index(Servo::kNeckPan)], 0.5);
  EXPECT_FALSE(s.servo_script[0].target_rad[Index(Servo::kNeckTilt)].has_value());
  EXPECT_EQ((*s.servo_script[1].led_level)[4], 255);
  ASSERT_EQ(s.expectations.size(), 4u);
  ASSERT_NE(s.expectations[1].event(), nullptr);
  EXPECT_EQ(s.expectations[1].event()->after_event, "near");
  EXPECT_EQ(s.expectations[1].kind(), "event");
  const RangeExpectation* range = s.expectations[3].range();
  ASSERT_NE(range, nullptr);
  EXPECT_EQ(s.expectations[3].kind(), "range");
  EXPECT_DOUBLE_EQ(range->within.to_s, 5.0);
}

TEST(ScenarioTest, NameDefaultsToTheFileStem) {
  const Scenario s = ParseScenario("duration: 1\n", "scenarios/quiet_room.yaml");
  EXPECT_EQ(s.name, "quiet_room");
  EXPECT_TRUE(s.actors.empty());
}

TEST(ScenarioTest, LinearInterpolation) {
  const Scenario s = ParseScenario(kValid, "demo.yaml");
  const ActorSpec& v = s.actors[0];
  EXPECT_NEAR(PositionAt(v, 5.0).x(), 2.0, 1e-12);
  EXPECT_NEAR(PositionAt(v, 2.5).x(), 2.5, 1e-12);
  EXPECT_NEAR(PositionAt(v, -1.0).x(), 3.0, 1e-12);  // clamped to the ends
  EXPECT_NEAR(PositionAt(v, 99.0).x(), 1.0, 1e-12);
  EXPECT_FALSE(YawAt(v, 1.0).has_value());  // faces turn to the head
}

TEST(ScenarioTest, SmoothInterpolationEasesInAndOut) {
  const Scenario s = ParseScenario(kValid, "demo.yaml");
  const ActorSpec& toy = s.actors[1];
  EXPECT_NEAR(PositionAt(toy, 2.0).y(), 0.0, 1e-12);  // symmetric at the midpoint
  // a quarter of the way in time is less than a quarter of the way in space (smoothstep)
  const double y = PositionAt(toy, 1.0).y();
  EXPECT_NEAR(y, 1.0 - 2.0 * (0.25 * 0.25 * (3 - 0.5)), 1e-12);
  // the yaw given once holds along the whole path
  EXPECT_DOUBLE_EQ(*YawAt(toy, 3.0), 0.5);
}

struct BadCase {
  const char* what;
  const char* yaml;
  int line;
  const char* message;
};

class BadScenarioTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScenarioTest, NamesLineAndProblem) {
  const BadCase& c = GetParam();
  const InputError e = ErrorOf(c.yaml);
  EXPECT_EQ(e.file(), "bad.yaml");
  EXPECT_EQ(e.line(), c.line) << e.what();
  EXPECT_THAT(e.message(), HasSubstr(c.message));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadScenarioTest,
    ::testing::Values(
        BadCase{"empty", "", 0, "empty"}, BadCase{"syntax", "duration: [1, 2\nseed: 1\n", 2, "YAML syntax error"},
        BadCase{"garbage", "\x01\x02\xff\xfe: [{{{", 1, "YAML syntax error"},
        BadCase{"no duration", "seed: 1\n", 1, "missing field 'duration'"},
        BadCase{"duration type", "duration: long\n", 1, "'long' is not a number"},
        BadCase{"nan", "duration: .nan\n", 1, "not a finite number"},
        BadCase{"huge", "duration: 1e300\n", 1, "outside"},
        BadCase{"unknown key", "duration: 1\nactorz: []\n", 2, "unknown field 'actorz'"},
        BadCase{"unknown type",
                "duration: 1\nactors:\n  - name: a\n    type: robot\n    path: [{t: 0, pos: [1, 0, 0]}]\n", 4,
                "unknown actor type 'robot'"},
        BadCase{"no texture", "duration: 1\nactors:\n  - name: a\n    type: face\n    path: [{t: 0, pos: [1, 0, 0]}]\n",
                3, "missing field 'texture'"},
        BadCase{"bad texture",
                "duration: 1\nactors:\n  - name: a\n    type: face\n    texture: http://x\n    path: [{t: 0, pos: [1, "
                "0, 0]}]\n",
                5, "expected photo:<name>"},
        BadCase{"out of order",
                "duration: 1\nactors:\n  - name: a\n    type: ball\n    path:\n      - {t: 2, pos: [1, 0, 0]}\n"
                "      - {t: 1, pos: [2, 0, 0]}\n",
                7, "keyframes out of order"},
        BadCase{"short pos",
                "duration: 1\nactors:\n  - name: a\n    type: ball\n    path:\n      - {t: 0, pos: [1, 0]}\n", 6,
                "list of 3 numbers"},
        BadCase{"missing path", "duration: 1\nactors:\n  - name: a\n    type: ball\n", 3, "missing field 'path'"},
        BadCase{"twice",
                "duration: 1\nactors:\n  - {name: a, type: ball, path: [{t: 0, pos: [1, 0, 0]}]}\n"
                "  - {name: a, type: ball, path: [{t: 0, pos: [1, 0, 0]}]}\n",
                4, "declared twice"},
        BadCase{"bad name", "duration: 1\nactors:\n  - {name: 'a b', type: ball, path: [{t: 0, pos: [1, 0, 0]}]}\n", 3,
                "letters, digits"},
        BadCase{"unknown servo", "duration: 1\nservo_script:\n  - {t: 0, targets: {nose: 1}}\n", 3,
                "unknown servo 'nose'"},
        BadCase{"leds", "duration: 1\nservo_script:\n  - {t: 0, leds: [1, 2]}\n", 3, "list of 8 numbers"},
        BadCase{"bad condition", "duration: 1\nexpect:\n  - {event: 'emotion.joy == 1'}\n", 3, "operator '=='"},
        BadCase{"unknown after", "duration: 1\nexpect:\n  - {event: 'a > 1', after: nothing}\n", 3, "not an event"},
        BadCase{"unknown order", "duration: 1\nexpect:\n  - {event: 'a > 1', name: e1}\n  - {order: [e1, e2]}\n", 4,
                "'e2' is not an event"},
        BadCase{"kind", "duration: 1\nexpect:\n  - {between: 1}\n", 3, "needs one of"},
        BadCase{"between unknown", "duration: 1\nexpect:\n  - {range: a, between: [e1, e2]}\n", 3, "not an event"},
        BadCase{"between shape",
                "duration: 1\nexpect:\n  - {event: 'a > 1', name: e1}\n  - {range: a, between: [e1]}\n", 4,
                "between: expected [from_event, to_event]"},
        BadCase{"trend", "duration: 1\nexpect:\n  - {range: a, trend: up}\n", 3, "neither 'rising' nor 'falling'"},
        BadCase{"slack alone", "duration: 1\nexpect:\n  - {range: a, slack: 1}\n", 3, "need a trend"},
        BadCase{"map as key", "duration: 1\n{a: 1}: 2\n", 2, "a key must be a plain name"},
        BadCase{"servo map key", "duration: 1\nservo_script:\n  - {t: 0, targets: {[x]: 1}}\n", 3,
                "a servo name must be a plain name"}),
    [](const auto& test) {
      std::string n = test.param.what;
      for (auto& ch : n) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
      return n;
    });

using testing::BadField;

class BadScenarioNumber : public ::testing::TestWithParam<testing::BadNumberCase> {};

TEST_P(BadScenarioNumber, IsAnInputErrorNamingFileLineAndField) {
  testing::ExpectBadNumberError(ErrorOf(testing::Text(GetParam())), "bad.yaml", GetParam());
}

INSTANTIATE_TEST_SUITE_P(
    Fields, BadScenarioNumber,
    testing::BadNumbers(
        {BadField{"duration", "seed: 1\nduration: @\n", 2, "duration"},
         BadField{"keyframe_t", "duration: 1\nactors:\n  - {name: a, type: ball, path: [{t: @, pos: [1, 0, 0]}]}\n", 3,
                  "keyframe t"},
         BadField{"pos",
                  "duration: 1\nactors:\n  - name: a\n    type: ball\n    path:\n      - {t: 0, pos: [1, @, 0]}\n", 6,
                  "keyframe pos"},
         BadField{"size", "duration: 1\nactors:\n  - {name: a, type: ball, size: @, path: [{t: 0, pos: [1, 0, 0]}]}\n",
                  3, "size"},
         BadField{"loudness", "duration: 1\nsounds:\n  - {t: 1, pos: [1, 0, 0], loudness: @}\n", 3, "loudness"},
         BadField{"target", "duration: 1\nservo_script:\n  - t: 0\n    targets: {neck_pan: @}\n", 4, "neck_pan"},
         BadField{"seed", "duration: 1\nseed: @\n", 2, "seed"}}),
    testing::BadNumberCaseName);

TEST(ScenarioTest, BinaryFileIsAnInputError) {
  const std::string binary(
      "\x7f"
      "ELF\x02\x01\x00\x00garbage",
      14);
  try {
    ParseScenario(binary, "bin.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.message(), HasSubstr("not a text file"));
  }
}

TEST(ScenarioTest, MissingFileIsAnInputError) {
  try {
    LoadScenario("/nonexistent/scenario.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/scenario.yaml: cannot open"));
  }
}

TEST(ScenarioTest, ShippedScenariosLoad) {
  for (const char* name : {"walk_up", "tux_crossing", "toy_wave", "servo_tour"}) {
    const Scenario s = LoadScenario(std::string(MEXI_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
    EXPECT_EQ(s.name, name);
    EXPECT_FALSE(s.expectations.empty()) << name;
  }
}

}  // namespace
}  // namespace mexi
