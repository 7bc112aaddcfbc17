#include "run/run_monitors.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "rig/speech_director.h"
#include "loop/tick_record.h"

namespace mexi {

ProgressBar::ProgressBar(bool enabled, int total_ticks, double tick_s)
    : enabled_(enabled && isatty(STDERR_FILENO)), total_(total_ticks), tick_s_(tick_s) {}

void ProgressBar::OnTick(const TickRecord& record) {
  const int done = record.k + 1;
  if (!enabled_ || (done % 5 != 0 && done != total_)) return;
  const int width = 40, filled = static_cast<int>(width * static_cast<double>(done) / total_);
  std::fprintf(stderr, "\r[%s%s] %5.1f s simulated", std::string(filled, '#').c_str(),
               std::string(width - filled, '.').c_str(), record.t_s + tick_s_);
  if (done == total_) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

void MemorySampler::OnTick(const TickRecord& record) {
  if ((record.k + 1) % ticks_per_sample_ == 0) resident_mb_.push_back(ResidentMb());
}

const std::vector<double>& MemorySampler::Finish() {
  resident_mb_.push_back(ResidentMb());
  return resident_mb_;
}

double ResidentMb() {
  std::ifstream statm("/proc/self/statm");
  long size_pages = 0, resident_pages = 0;
  if (!(statm >> size_pages >> resident_pages)) return 0.0;
  return resident_pages * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

double PeakResidentMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

void SoundCard::OnTick(const TickRecord& /*record*/) {
  const auto& said = speech_.speaker().said();
  for (; played_ < said.size(); ++played_) {
    std::error_code ec;
    std::filesystem::create_directories(out_ / "said", ec);
    const std::string wav = (out_ / "said" / fmt::format("{:03d}.wav", played_)).string();
    speech_.speaker().track().WriteWav(wav, said[played_].t_s, said[played_].duration_s);
    const ToolStatus s = PlayOnSoundCard(wav);
    if (!s.ok && !warned_) {
      spdlog::warn("no sound: {}", s.message);
      warned_ = true;
    }
  }
}

}  // namespace mexi
