// `mexi bench`'s passes without the command line: the options it takes, and a short pass of
// each kind on the example session.

#include "evaluation/bench_passes.h"

#include <gtest/gtest.h>

#include "common/input_error.h"

namespace mexi {
namespace {

TEST(BenchPassesTest, ARenderOverrideSetsOneSettingOrSaysWhatIsWrong) {
  RenderSettings r;
  ApplyRenderOverride("frustum_culling=false", &r);
  EXPECT_FALSE(r.frustum_culling);
  ApplyRenderOverride("eye_width_px=160", &r);
  EXPECT_EQ(r.eye_width_px, 160);
  EXPECT_THROW(ApplyRenderOverride("shadows=maybe", &r), InputError);
  EXPECT_THROW(ApplyRenderOverride("plane_grid_m=wide", &r), InputError);
  EXPECT_THROW(ApplyRenderOverride("frustum_culling", &r), InputError);
  try {
    ApplyRenderOverride("fog=true", &r);
    FAIL() << "an unknown key was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown render setting 'fog'"), std::string::npos) << e.what();
  }
}

TEST(BenchPassesTest, OnlyTheFourPassesAreKnown) {
  EXPECT_EQ(ParsePasses({"full", "render"}), (std::set<std::string>{"full", "render"}));
  EXPECT_THROW(ParsePasses({"full", "fast"}), InputError);
}

TEST(BenchPassesTest, PhysicsAloneAndRenderBesideTheFullLoopRunTheirTicks) {
  BenchSpec spec;
  spec.seconds = 0.4;  // 10 ticks
  spec.passes = {"physics", "render", "full"};
  const BenchResults r = RunBench(spec, nullptr);
  EXPECT_EQ(r.scenario, "example_session");
  EXPECT_EQ(r.ticks, 10);
  EXPECT_EQ(r.physics.ticks, 10);
  EXPECT_EQ(r.render.ticks, 10);
  EXPECT_EQ(r.full.ticks, 10);
  EXPECT_EQ(r.beside_haar.ticks, 0);  // not asked for
  EXPECT_GT(r.physics.rtf(r.tick_s), 0.0);
  EXPECT_GT(FullOverRender(r), 0.0);
  // the physics-only pass renders no eyes and perceives nothing: its read stage (the actors
  // moved, the truth) and its empty perception stage are a small part of the full loop's
  EXPECT_LT(r.physics.times.render_s, 0.5 * r.full.times.render_s);
  EXPECT_LT(r.physics.times.perception_s, 0.01 * r.full.times.perception_s);
  const nlohmann::json j = BenchJson(r);
  EXPECT_DOUBLE_EQ(j["simulated_s"].get<double>(), 0.4);
  EXPECT_EQ(j["haar_ms"], 0.0);
}

}  // namespace
}  // namespace mexi
