#pragma once
// Speech in the loop (paper §1, §4.3): situations the model tower and the percepts show become
// utterances (config/speech.yaml), and the mouth servos move with each tick's audio, so that
// what MEXI says and how its lips move stay in step. The audio track is written beside the
// trace and muxed into the video.

#include <memory>
#include <string>

#include "emotion/model_tower.h"
#include "common/percept.h"
#include "speech/speaker.h"
#include "speech/speech_config.h"
#include "speech/speech_synth.h"

namespace mexi {

class SpeechDirector {
 public:
  /// @throws InputError for a bad speech config, std::runtime_error when espeak-ng is unusable.
  SpeechDirector(const std::string& speech_config_path, double duration_s, const ModelTower& tower);

  /// After the tower decided at t: fires the triggers whose situation just began (rising edges)
  /// and adds the mouth's opening for this tick's audio to the commanded mouth pose.
  void Tick(double t_s, const PerceptFrame& percepts, const ModelTower& tower, ServoCommands* commands);

  const Speaker& speaker() const { return *speaker_; }
  double opening() const { return speaker_->opening(); }

 private:
  // a situation and whether it held in the previous tick
  struct Edge {
    bool before = false;
    bool Rises(bool now) {
      const bool rises = now && !before;
      before = now;
      return rises;
    }
  };

  SpeechConfig config_;
  SpeechSynth synth_;
  std::unique_ptr<Speaker> speaker_;
  std::size_t follow_face_, follow_toy_;
  std::size_t joy_, sadness_, anger_, disgust_;
  double sadness_threshold_, anger_threshold_;
  Edge greet_, toy_, alone_, too_close_, tux_, noise_;
};

}  // namespace mexi
