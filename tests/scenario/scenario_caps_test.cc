// The caps on a scenario (docs/scenario-format.md#caps): the first entry over a cap is refused
// at its own line; a photo texture never names a file outside data/faces; a seed is 32 bits.

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "common/input_error.h"
#include "scenario/scenario.h"

namespace mexi {
namespace {

using ::testing::HasSubstr;

InputError ErrorOf(const std::string& yaml) {
  try {
    ParseScenario(yaml, "caps.yaml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for a scenario of " << yaml.size() << " bytes";
  return InputError("", 0, "");
}

// n balls, one a line, the first on line 3
std::string Balls(std::size_t n) {
  std::string yaml = "duration: 1\nactors:\n";
  for (std::size_t i = 0; i < n; ++i)
    yaml += fmt::format("  - {{name: b{}, type: ball, path: [{{t: 0, pos: [1, {}, 0]}}]}}\n", i, i % 40);
  return yaml;
}

TEST(ScenarioCaps, ActorsUpToTheCapLoadAndOneMoreIsRefusedAtItsLine) {
  EXPECT_EQ(ParseScenario(Balls(kMaxActors), "caps.yaml").actors.size(), kMaxActors);
  const InputError e = ErrorOf(Balls(kMaxActors + 1));
  EXPECT_EQ(e.line(), static_cast<int>(kMaxActors) + 3);  // the first actor over the cap
  EXPECT_THAT(e.what(),
              HasSubstr(fmt::format("caps.yaml:{}: actors: more than {} actors", kMaxActors + 3, kMaxActors)));
}

TEST(ScenarioCaps, TenThousandActorsAreRefusedNotBuilt) {
  const InputError e = ErrorOf(Balls(10000));
  EXPECT_EQ(e.line(), static_cast<int>(kMaxActors) + 3);
}

TEST(ScenarioCaps, KeyframesOfOnePathAreCapped) {
  std::string yaml = "duration: 1\nactors:\n  - name: b\n    type: ball\n    path:\n";
  for (std::size_t i = 0; i <= kMaxKeyframes; ++i) yaml += fmt::format("      - {{t: {}, pos: [1, 0, 0]}}\n", i);
  const InputError e = ErrorOf(yaml);
  EXPECT_EQ(e.line(), static_cast<int>(kMaxKeyframes) + 6);
  EXPECT_THAT(e.message(), HasSubstr(fmt::format("actor 'b': path: more than {} keyframes", kMaxKeyframes)));
}

TEST(ScenarioCaps, SoundsServoKeyframesAndExpectationsAreCapped) {
  std::string sounds = "duration: 1\nsounds:\n";
  for (std::size_t i = 0; i <= kMaxSounds; ++i) sounds += "  - {t: 0, pos: [1, 0, 0]}\n";
  EXPECT_EQ(ErrorOf(sounds).line(), static_cast<int>(kMaxSounds) + 3);
  std::string script = "duration: 1\nservo_script:\n";
  for (std::size_t i = 0; i <= kMaxServoKeyframes; ++i) script += "  - {t: 0}\n";
  EXPECT_THAT(ErrorOf(script).message(), HasSubstr("servo_script: more than"));
  std::string expect = "duration: 1\nexpect:\n";
  for (std::size_t i = 0; i <= kMaxExpectations; ++i) expect += fmt::format("  - {{range: t, name: r{}}}\n", i);
  const InputError e = ErrorOf(expect);
  EXPECT_EQ(e.line(), static_cast<int>(kMaxExpectations) + 3);
  EXPECT_THAT(e.message(), HasSubstr(fmt::format("expect: more than {} expectations", kMaxExpectations)));
}

TEST(ScenarioCaps, PhotoTextureOutsideDataIsRefused) {
  for (const char* texture :
       {"photo:../../x", "photo:/etc/passwd", "photo:faces/../../x", "photo:..", "photo:.hidden"}) {
    const InputError e = ErrorOf(fmt::format(
        "duration: 1\nactors:\n  - {{name: v, type: face, texture: '{}', path: [{{t: 0, pos: [1, 0, 0]}}]}}\n",
        texture));
    EXPECT_EQ(e.line(), 3) << texture;
    EXPECT_THAT(e.message(), HasSubstr("nothing outside data/ is read")) << texture;
  }
  EXPECT_NO_THROW(ParseScenario(
      "duration: 1\nactors:\n  - {name: v, type: face, texture: 'photo:astronaut', path: [{t: 0, pos: [1, 0, 0]}]}\n",
      "ok.yaml"));
}

TEST(ScenarioCaps, SeedIsThirtyTwoBits) {
  EXPECT_EQ(ParseScenario("duration: 1\nseed: 4294967295\n", "s.yaml").seed, kMaxSeed);
  EXPECT_EQ(ErrorOf("duration: 1\nseed: 4294967296\n").line(), 2);
  EXPECT_EQ(ErrorOf("duration: 1\nseed: -1\n").line(), 2);
}

}  // namespace
}  // namespace mexi
