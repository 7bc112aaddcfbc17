// SpeechTrack::Window is called once per loop tick (Speaker::MouthOffsets): once its scratch
// buffer has grown to a tick, it allocates nothing, whether the tick is silence, inside an
// utterance or across an utterance's edge. The only source file of speech_test that includes the
// allocation counter (it replaces the global operator new).

#include <gtest/gtest.h>

#include <cstdint>

#include "common/allocation_counter.h"
#include "speech/speech_track.h"

namespace mexi {
namespace {

TEST(SpeechTrackAllocationTest, WindowAllocatesNothingPerTick) {
  constexpr int kRate = 22050;
  constexpr double kPeriod = 0.04;
  SpeechTrack dut(kRate, 60.0);
  Utterance u;
  u.sample_rate_hz = kRate;
  for (int i = 0; i < 3 * kRate; ++i) u.pcm.push_back(static_cast<int16_t>(i % 200 - 100));
  dut.Add(1.01, u);  // edges off the ticks' grid
  dut.Add(2.5, u);   // overlaps: one piece [1.01, 5.5)
  dut.Add(20.0, u);  // on the grid
  dut.Add(59.0, u);  // cut at the end
  ASSERT_EQ(dut.piece_count(), 3u);

  long sum = 0;
  for (const int16_t s : dut.Window(0.0, kPeriod)) sum += s;  // the first call grows the scratch buffer
  testing::CountAllocations counting;
  for (int tick = 0; tick * kPeriod < 61.0; ++tick) {
    for (const int16_t s : dut.Window(tick * kPeriod, kPeriod)) sum += s;
    for (const int16_t s : dut.Window(tick * kPeriod + 0.013, kPeriod)) sum += s;  // off the grid
  }
  EXPECT_EQ(counting.Stop(), 0) << "checksum " << sum;
}

}  // namespace
}  // namespace mexi
