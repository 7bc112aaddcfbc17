#pragma once
// A test-only behaviour (registered by name, as a test double) that emits NaN or an
// infinity in one field of its output, on the servos it is given, between two times;
// outside that window it votes `vote` for `nominal_rad` like a well-behaved one.
//
//   - {name: Bad, type: Faulty, servos: [neck_pan], field: nominal, value: nan,
//      mode: competitive, vote: 1.0, nominal_rad: 0.3, bad_from_s: 0, bad_until_s: 1e9}
// field: vote | nominal | velocity | led_vote; value: nan | inf | -inf

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "behavior/behavior_factory.h"
#include "common/yaml_keys.h"

namespace mexi::testing {

class FaultyBehavior final : public Behavior {
 public:
  explicit FaultyBehavior(const BehaviorSpec& spec) : Behavior(spec.name) {
    using F = FaultyBehavior;
    const yaml::Key<F> keys[] = {
        yaml::Always<F>("servos",
                        [](const yaml::Slot& s, F* f) {
                          for (const auto& servo : yaml::List(s.file, s.Require("Faulty"), s.what, 1)) {
                            f->servos_.push_back(ReadServo(s.file, servo));
                          }
                        }),
        yaml::Optional("field", &F::field_),
        yaml::Optional<F>("value",
                          [](const yaml::Slot& s, F* f) {
                            const std::string value = yaml::String(s.file, s.value, s.what);
                            f->bad_ = value == "inf"    ? std::numeric_limits<double>::infinity()
                                      : value == "-inf" ? -std::numeric_limits<double>::infinity()
                                                        : std::numeric_limits<double>::quiet_NaN();
                          }),
        VoteModeKey("mode", &F::mode_),
        yaml::Optional("vote", &F::vote_, 0.0, 1.0),
        yaml::Optional("nominal_rad", &F::nominal_rad_, -3.2, 3.2),
        yaml::Optional("velocity_rad_s", &F::velocity_rad_s_, 0.0, 100.0),
        yaml::Optional("bad_from_s", &F::bad_from_s_, 0.0, 1e9),
        yaml::Optional("bad_until_s", &F::bad_until_s_, 0.0, 1e9)};
    ReadBehaviorKeys(spec, keys, this);
  }
  VoteMode primary_mode() const override { return mode_; }

 protected:
  void Compute(const BehaviorInput& in, BehaviorOutput* out) override {
    const bool bad = in.t_s >= bad_from_s_ && in.t_s < bad_until_s_;
    for (std::size_t s : servos_) {
      ServoVote& sv = out->servo[s];
      sv = {nominal_rad_, vote_, mode_, velocity_rad_s_};
      if (!bad) continue;
      if (field_ == "vote") sv.vote = bad_;
      if (field_ == "nominal") sv.nominal_rad = bad_;
      if (field_ == "velocity") sv.velocity_rad_s = bad_;
    }
    if (field_ == "led_vote") {
      out->led_vote = bad ? bad_ : vote_;
      out->led_level.fill(77);
    }
  }

 private:
  std::vector<std::size_t> servos_;
  std::string field_ = "nominal";
  double bad_ = std::numeric_limits<double>::quiet_NaN();  // value: nan unless inf or -inf
  VoteMode mode_ = VoteMode::kCompetitive;
  double vote_ = 1.0;
  double nominal_rad_ = 0.3;
  double velocity_rad_s_ = 1.0;
  double bad_from_s_ = 0.0;
  double bad_until_s_ = 1e9;
};

/// The default factory plus "Faulty".
inline BehaviorFactory FactoryWithFaulty() {
  BehaviorFactory f = MakeDefaultBehaviorFactory();
  f.Register<FaultyBehavior>("Faulty");
  return f;
}

}  // namespace mexi::testing
