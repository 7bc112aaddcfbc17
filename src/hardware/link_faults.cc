#include "hardware/link_faults.h"

#include <algorithm>

namespace mexi {

FaultyChannel::FaultyChannel(const LinkFaults& faults, std::uint64_t seed) : faults_(faults), rng_(seed) {}

double FaultyChannel::Uniform() { return static_cast<double>(rng_() >> 11) * (1.0 / 9007199254740992.0); }

void FaultyChannel::Push(double t_s, std::span<const std::uint8_t> bytes) {
  for (std::uint8_t byte : bytes) {
    ++stats_.bytes_in;
    if (queue_.size() >= faults_.capacity_bytes) {
      ++stats_.overflowed;
      continue;
    }
    // the byte occupies the wire for 1 / bytes_per_s once the bytes before it have gone
    double wire_done_s = t_s;
    if (faults_.bytes_per_s > 0.0) {
      wire_done_s = std::max(t_s, wire_free_s_) + 1.0 / faults_.bytes_per_s;
      wire_free_s_ = wire_done_s;
    }
    // draw every random number for every byte, so one fault's setting does not shift
    // the others' sequence
    const bool drop = Uniform() < faults_.drop_probability;
    const bool corrupt = Uniform() < faults_.corrupt_probability;
    const auto bit = static_cast<unsigned>(rng_() % 8);
    const double jitter_s = faults_.jitter_s * Uniform();
    if (drop) {
      ++stats_.dropped;  // lost on the wire: it took its wire time all the same
      continue;
    }
    if (corrupt) {
      byte = static_cast<std::uint8_t>(byte ^ (1u << bit));
      ++stats_.corrupted;
    }
    const double deliver_s = std::max(wire_done_s + faults_.delay_s + jitter_s, last_deliver_s_);
    last_deliver_s_ = deliver_s;
    queue_.push_back({byte, t_s, deliver_s});
    stats_.max_in_flight_bytes = std::max(stats_.max_in_flight_bytes, queue_.size());
  }
}

void FaultyChannel::Pop(double t_s, std::vector<std::uint8_t>* out) {
  while (!queue_.empty() && queue_.front().deliver_s <= t_s) {
    const InFlight& b = queue_.front();
    out->push_back(b.byte);
    ++stats_.bytes_out;
    stats_.max_latency_s = std::max(stats_.max_latency_s, t_s - b.entered_s);
    queue_.pop_front();
  }
}

void FaultyChannel::Clear() {
  stats_.dropped += queue_.size();
  queue_.clear();
}

}  // namespace mexi
