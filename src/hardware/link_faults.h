#pragma once
// One direction of a faulty serial link, in whatever time the caller passes in: bytes go in
// at t_s and come out later, some lost, some with a bit flipped, delayed, no faster than a
// throughput limit, never more in flight than the link holds. Deterministic for a seed and
// the same calls, so tests in simulated time repeat exactly. Used by FaultyLink (a pty
// relay in real time) and by the fault tests that drive the firmware directly.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <random>
#include <span>
#include <vector>

namespace mexi {

struct LinkFaults {
  double drop_probability{0.0};      // each byte is lost with this probability
  double corrupt_probability{0.0};   // each byte that is not lost gets one random bit flipped
  double delay_s{0.0};               // every byte arrives this much later
  double jitter_s{0.0};              // plus uniform 0..jitter_s, order kept
  double bytes_per_s{0.0};           // throughput of the wire; 0 = unlimited (9600 baud 8N1 = 960)
  std::size_t capacity_bytes{4096};  // bytes in flight the link holds; more are lost (overflow)
};

struct LinkStats {
  std::uint64_t bytes_in{0};    // offered at the near end
  std::uint64_t bytes_out{0};   // delivered at the far end
  std::uint64_t dropped{0};     // lost by drop_probability or by Clear
  std::uint64_t corrupted{0};   // delivered with a flipped bit
  std::uint64_t overflowed{0};  // lost because capacity_bytes were in flight
  std::size_t max_in_flight_bytes{0};
  double max_latency_s{0.0};  // longest time a delivered byte spent in the link
};

class FaultyChannel {
 public:
  explicit FaultyChannel(const LinkFaults& faults = {}, std::uint64_t seed = 1);

  /// Faults for bytes pushed from now on (bytes in flight keep their fate).
  void set_faults(const LinkFaults& faults) { faults_ = faults; }
  const LinkFaults& faults() const { return faults_; }

  /// Bytes enter the link at t_s (t_s never goes backwards).
  void Push(double t_s, std::span<const std::uint8_t> bytes);
  /// Appends to out the bytes that have left the link by t_s, in order.
  void Pop(double t_s, std::vector<std::uint8_t>* out);
  /// When the next byte leaves the link; infinity when none is in flight.
  double next_delivery_s() const {
    return queue_.empty() ? std::numeric_limits<double>::infinity() : queue_.front().deliver_s;
  }
  std::size_t in_flight() const { return queue_.size(); }
  /// The cable is cut: what is in flight is lost (counted as dropped).
  void Clear();

  const LinkStats& stats() const { return stats_; }

 private:
  struct InFlight {
    std::uint8_t byte;
    double entered_s;
    double deliver_s;
  };
  // uniform in [0, 1) from 53 random bits: the same on every standard library
  double Uniform();

  LinkFaults faults_;
  std::mt19937_64 rng_;
  std::deque<InFlight> queue_;
  double wire_free_s_{0.0};     // when the wire has sent every byte so far
  double last_deliver_s_{0.0};  // deliveries never overtake each other
  LinkStats stats_{};
};

}  // namespace mexi
