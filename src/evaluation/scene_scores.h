#pragma once
// A scenario's faces scored against the simulator's truth (`mexi eval-perception SCENARIO`,
// docs/perception.md, "Evaluation"): our perception on both eyes and the left one, OpenCV's
// Haar cascade on the same left-eye frames.

#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "evaluation/perception_eval.h"
#include "rig/run_config.h"
#include "scenario/scenario.h"

namespace mexi {

// one scenario's face scores: ours on both eyes and the left one, Haar on the left eye
struct ScenarioScores {
  DetectionCounts ours, ours_left, peer;
  int ticks = 0;
  double ms_per_frame = 0, haar_ms = 0;
};

/// Runs the scenario's closed loop (scene files into `out`) and scores every tick's faces.
/// @throws InputError when the Haar cascade cannot be loaded.
ScenarioScores ScoreScenario(const Scenario& scenario, const RunConfig& config, const std::string& out);
/// Recall >= 0.95, precision >= 0.98, distance within 15 % median, the left eye at least as good
/// as Haar on it, and Haar at least 5 times slower.
bool ScenarioTargetsMet(const ScenarioScores& s);
nlohmann::json ScenarioJson(const std::string& name, const ScenarioScores& s, const std::string& counted);
void PrintScenario(std::FILE* out, const std::string& name, const ScenarioScores& s, const std::string& counted);

}  // namespace mexi
