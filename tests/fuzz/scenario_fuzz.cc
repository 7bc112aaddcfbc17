// libFuzzer target: the scenario loader. Any InputError is a proper answer to bad input;
// a crash, a sanitizer report, another exception or a scenario that breaks what the loader
// promises (docs/scenario-format.md) is a bug.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "common/input_error.h"
#include "scenario/scenario.h"

namespace {

void Check(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "scenario_fuzz: loaded scenario breaks: %s\n", what);
  std::abort();
}

void CheckScenario(const mexi::Scenario& s) {
  Check(std::isfinite(s.duration_s) && s.duration_s > 0, "duration finite and > 0");
  for (const auto& actor : s.actors) {
    Check(!actor.path.empty(), "every actor has a keyframe");
    for (std::size_t i = 0; i < actor.path.size(); ++i) {
      Check(std::isfinite(actor.path[i].t_s) && actor.path[i].pos_m.allFinite(), "keyframes finite");
      if (i > 0) Check(actor.path[i - 1].t_s <= actor.path[i].t_s, "keyframes sorted by t");
    }
    // interpolation must stay finite at, between and beyond the keyframes
    for (const double t : {-1.0, 0.0, s.duration_s * 0.37, s.duration_s, s.duration_s + 1.0}) {
      Check(mexi::PositionAt(actor, t).allFinite(), "PositionAt finite");
    }
  }
  for (std::size_t i = 1; i < s.servo_script.size(); ++i) {
    Check(s.servo_script[i - 1].t_s <= s.servo_script[i].t_s, "servo script sorted by t");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    CheckScenario(mexi::ParseScenario(text, "fuzz.yaml"));
  } catch (const mexi::InputError&) {
    // the answer bad input should get
  }
  return 0;
}
