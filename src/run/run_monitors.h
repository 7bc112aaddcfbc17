#pragma once
// The small observers of a run: the progress bar, the memory sampler and the sound card.

#include <filesystem>
#include <vector>

#include "loop/tick_observer.h"

namespace mexi {

class SpeechDirector;

/// A progress bar on stderr when it is a terminal, redrawn every 5 ticks.
class ProgressBar final : public TickObserver {
 public:
  ProgressBar(bool enabled, int total_ticks, double tick_s);
  void OnTick(const TickRecord& record) override;

 private:
  bool enabled_;
  int total_;
  double tick_s_;
};

/// Resident memory once a simulated minute (a long run must stay flat), and at the end.
class MemorySampler final : public TickObserver {
 public:
  explicit MemorySampler(int ticks_per_sample) : ticks_per_sample_(ticks_per_sample) {}
  void OnTick(const TickRecord& record) override;
  /// Takes the last sample; returns every sample, MB.
  const std::vector<double>& Finish();

 private:
  int ticks_per_sample_;
  std::vector<double> resident_mb_;
};

/// Resident memory now (MB), from /proc/self/statm; 0 where there is none.
double ResidentMb();
/// The process's peak resident memory so far (MB).
double PeakResidentMb();

/// Hardware mode: each utterance goes to the sound card as it starts, as its own WAV in said/
/// (aplay in the background, so the loop keeps its pace); no card or no aplay is said once.
class SoundCard final : public TickObserver {
 public:
  SoundCard(const SpeechDirector& speech, std::filesystem::path out_dir) : speech_(speech), out_(std::move(out_dir)) {}
  void OnTick(const TickRecord& record) override;

 private:
  const SpeechDirector& speech_;
  std::filesystem::path out_;
  std::size_t played_ = 0;
  bool warned_ = false;
};

}  // namespace mexi
