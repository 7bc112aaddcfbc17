#include "behavior/behaviors/speak.h"

#include <fmt/format.h>

#include "common/input_error.h"

namespace mexi {

namespace {
// a percept this strong is worth a remark unless the cue says otherwise
constexpr double kDefaultPerceptStrength = 0.5;
// rounding slack for "influence is 1" and "at/above a level"
constexpr double kEps = 1e-9;

std::optional<PerceptType> PerceptByName(std::string_view name) {
  for (int t = 0; t < kPerceptTypeCount; ++t) {
    if (Name(static_cast<PerceptType>(t)) == name) return static_cast<PerceptType>(t);
  }
  return std::nullopt;
}

// a `when:`, its keys kept as nodes: which kind it is decides what the others may be
struct WhenKeys {
  std::optional<YAML::Node> behavior_wins, emotion_above, level, percept, strength;
};

// {behavior_wins | emotion_above [+ level] | percept [+ strength]}
void ReadWhen(const yaml::Slot& s, SpeechCue* cue) {
  const yaml::Key<WhenKeys> keys[] = {
      yaml::Optional("behavior_wins", &WhenKeys::behavior_wins),
      yaml::Optional("emotion_above", &WhenKeys::emotion_above), yaml::Optional("level", &WhenKeys::level),
      yaml::Optional("percept", &WhenKeys::percept), yaml::Optional("strength", &WhenKeys::strength)};
  WhenKeys w;
  yaml::Read({s.file, s.value, "when"}, keys, &w);
  const std::string& file = s.file;
  const int kinds = (w.behavior_wins ? 1 : 0) + (w.emotion_above ? 1 : 0) + (w.percept ? 1 : 0);
  if (kinds != 1) yaml::Fail(file, s.value, "when: name exactly one of behavior_wins, emotion_above, percept");
  if (w.behavior_wins) {
    cue->when = SpeechCue::When::kBehaviorWins;
    cue->subject = yaml::String(file, *w.behavior_wins, "behavior_wins");
    if (w.level || w.strength) yaml::Fail(file, s.value, "when: behavior_wins takes no level or strength");
  } else if (w.emotion_above) {
    cue->when = SpeechCue::When::kEmotionAbove;
    cue->subject = yaml::String(file, *w.emotion_above, "emotion_above");
    if (w.strength) yaml::Fail(file, *w.strength, "when: emotion_above takes a level, not a strength");
    if (w.level) cue->level = yaml::NumberIn(file, *w.level, "level", 0.0, 1.0);
  } else {
    cue->when = SpeechCue::When::kPercept;
    const std::string name = yaml::String(file, *w.percept, "percept");
    const auto type = PerceptByName(name);
    if (!type) yaml::Fail(file, *w.percept, fmt::format("percept: unknown type '{}' (face, toy, tux, noise)", name));
    cue->percept = *type;
    if (w.level) yaml::Fail(file, *w.level, "when: a percept takes a strength, not a level");
    if (w.strength) cue->level = yaml::NumberIn(file, *w.strength, "strength", 0.0, 1.0);
  }
}

// one `says:` entry: {utterance, when}
SpeechCue ReadCue(const std::string& file, const YAML::Node& node) {
  const yaml::Key<SpeechCue> keys[] = {yaml::Required("utterance", &SpeechCue::utterance),
                                       yaml::Required<SpeechCue>("when", ReadWhen)};
  SpeechCue cue;
  cue.line = yaml::LineOf(node);
  yaml::Read({file, node, "says entry"}, keys, &cue);
  return cue;
}
}  // namespace

Speak::Speak(const BehaviorSpec& spec) : Behavior(spec.name), file_(spec.file) {
  const yaml::Key<Speak> keys[] = {
      yaml::Optional("vote", &Speak::vote_, 0.0, 1.0), yaml::Optional("upper_vote", &Speak::upper_vote_, 0.0, 1.0),
      VoteModeKey("mode", &Speak::mode_), yaml::Optional("min_gap_s", &Speak::min_gap_s_, 0.0, 3600.0),
      yaml::Optional<Speak>("says", [](const yaml::Slot& s, Speak* speak) {
        for (const auto& entry : yaml::List(s.file, s.value, s.what)) speak->cues_.push_back(ReadCue(s.file, entry));
      })};
  ReadBehaviorKeys(spec, keys, this);
}

std::vector<std::string> Speak::utterances() const {
  std::vector<std::string> names;
  for (const SpeechCue& cue : cues_) names.push_back(cue.utterance);
  return names;
}

void Speak::Connect(SpeechPort* port) {
  port_ = nullptr;  // connected only once every cue is resolved
  speaking_cue_ = -1;
  voicing_ = false;
  opening_ = 0.0;
  last_start_s_.reset();
  if (port == nullptr) return;
  for (SpeechCue& cue : cues_) {
    cue.before = false;
    switch (cue.when) {
      case SpeechCue::When::kBehaviorWins: {
        const auto b = port->BehaviorIndex(cue.subject);
        if (!b) throw InputError(file_, cue.line, fmt::format("behavior_wins: unknown behaviour '{}'", cue.subject));
        cue.index = *b;
        cue.resolved_level = 1.0;
        break;
      }
      case SpeechCue::When::kEmotionAbove: {
        const auto e = port->EmotionIndex(cue.subject);
        if (!e) throw InputError(file_, cue.line, fmt::format("emotion_above: unknown emotion '{}'", cue.subject));
        cue.index = *e;
        cue.resolved_level = cue.level.value_or(port->EmotionThreshold(*e));
        break;
      }
      case SpeechCue::When::kPercept: cue.resolved_level = cue.level.value_or(kDefaultPerceptStrength); break;
    }
  }
  port_ = port;
}

bool Speak::Holds(const SpeechCue& cue, const PerceptFrame& percepts) const {
  switch (cue.when) {
    case SpeechCue::When::kBehaviorWins: return port_->Influence(cue.index) >= cue.resolved_level - kEps;
    case SpeechCue::When::kEmotionAbove: return port_->Emotion(cue.index) >= cue.resolved_level - kEps;
    case SpeechCue::When::kPercept: {
      const Percept* p = percepts.Strongest(cue.percept);
      return p != nullptr && p->strength >= cue.resolved_level - kEps;
    }
  }
  return false;
}

void Speak::StartUtterances(const BehaviorInput& in) {
  for (std::size_t k = 0; k < cues_.size(); ++k) {
    SpeechCue& cue = cues_[k];
    const bool now = Holds(cue, *in.percepts);
    const bool rises = now && !cue.before;
    cue.before = now;
    if (!rises) continue;
    // a situation that begins while MEXI speaks or within the gap is dropped, not queued
    if (port_->Speaking(in.t_s)) continue;
    if (last_start_s_ && in.t_s - *last_start_s_ < min_gap_s_ - kEps) continue;
    // the port also refuses an utterance that is still cooling down
    if (!port_->Say(cue.utterance, in.t_s)) continue;
    last_start_s_ = in.t_s;
    speaking_cue_ = static_cast<int>(k);
    if (!voicing_) {
      // the lips open from the pose last commanded, so that only the sound moves the command
      rest_rad_ = port_->LastMouthCommand();
      voicing_ = true;
    }
  }
}

void Speak::Compute(const BehaviorInput& in, BehaviorOutput* out) {
  if (port_ == nullptr) return;
  StartUtterances(in);
  // the envelope advances every tick, so that it sees the same audio as the sound track
  const MouthPoseRad pose = port_->Mouth(in.t_s, rest_rad_, &opening_);
  if (voicing_ && !port_->Speaking(in.t_s) && opening_ <= 0.0) {
    voicing_ = false;  // the sound ended and the lips have closed: the expressions have the mouth again
    speaking_cue_ = -1;
  }
  if (!voicing_) return;
  for (std::size_t i = 0; i < kMouthServos.size(); ++i) {
    ServoVote& v = out->servo[Index(kMouthServos[i])];
    v.nominal_rad = pose[i];
    const bool upper = kMouthServos[i] == Servo::kMouthUpperLeft || kMouthServos[i] == Servo::kMouthUpperRight;
    v.vote = upper ? upper_vote_.value_or(vote_) : vote_;
    v.mode = mode_;
    v.velocity_rad_s = 0.0;  // speech moves the lips at once: the servos' own speed is the limit
  }
}

}  // namespace mexi
