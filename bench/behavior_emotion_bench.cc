// Behavior System and Emotion Engine micro-benchmarks (target: one behaviour +
// emotion tick <= 20 us, no allocation per tick).

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "behavior/accumulator.h"
#include "emotion/model_tower.h"

namespace mexi {
namespace {

constexpr double kDt = 0.04;

// the accumulator alone: 10 behaviours x 15 servos, mixed modes, random votes (seeded)
void BM_Accumulator10x15(benchmark::State& state) {
  constexpr std::size_t kBehaviors = 10;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<BehaviorOutput> outputs(kBehaviors);
  std::vector<double> gains(kBehaviors);
  for (std::size_t b = 0; b < kBehaviors; ++b) {
    gains[b] = unit(rng);
    for (auto& sv : outputs[b].servo) {
      sv = {unit(rng) - 0.5, unit(rng), b % 3 == 0 ? VoteMode::kCompetitive : VoteMode::kCooperative, unit(rng)};
    }
    outputs[b].led_vote = unit(rng);
  }
  MotorAccumulator acc(kBehaviors);
  for (auto _ : state) {
    acc.Accumulate(outputs, gains);
    benchmark::DoNotOptimize(acc.commands());
  }
}
BENCHMARK(BM_Accumulator10x15);

std::unique_ptr<ModelTower> Tower() {
  return ModelTower::FromFiles(MEXI_SOURCE_DIR "/config/behavior.yaml", MEXI_SOURCE_DIR "/config/emotion.yaml");
}

PerceptFrame Frame() {
  PerceptFrame frame;
  frame.percepts.push_back(
      {.type = PerceptType::kFace, .strength = 0.7, .azimuth_rad = 0.2, .elevation_rad = 0.05, .distance_m = 0.9});
  frame.percepts.push_back({.type = PerceptType::kToy, .strength = 0.3, .azimuth_rad = -0.3});
  frame.percepts.push_back({.type = PerceptType::kNoise, .strength = 0.1, .azimuth_rad = 0.5});
  return frame;
}

// the Emotion Engine's Update alone, with the shipped config and a fixed influence vector
void BM_EmotionEngineUpdate(benchmark::State& state) {
  auto tower = Tower();
  EmotionEngine& engine = tower->emotions();
  const PerceptFrame frame = Frame();
  std::vector<double> gains(tower->behaviors().size(), 0.5);
  std::vector<double> influence(gains.size(), 0.0);
  std::vector<double> vote(gains.size(), 0.5);
  influence[1] = 1.0;
  double t_s = 0.0;
  for (auto _ : state) {
    t_s += kDt;
    engine.Update(t_s, kDt, frame, BehaviorFeedback{influence, vote}, gains);
    benchmark::DoNotOptimize(gains.data());
  }
}
BENCHMARK(BM_EmotionEngineUpdate);

// the whole model tower: 10 behaviours, accumulator, Emotion Engine
void BM_BehaviorEmotionTick(benchmark::State& state) {
  auto tower = Tower();
  const PerceptFrame frame = Frame();
  ServoStates states;
  double t_s = 0.0;
  for (auto _ : state) {
    t_s += kDt;
    const ServoCommands& cmd = tower->Tick(t_s, kDt, frame, states);
    benchmark::DoNotOptimize(cmd);
  }
}
BENCHMARK(BM_BehaviorEmotionTick);

}  // namespace
}  // namespace mexi
