// The mouth envelope: silence keeps the mouth shut, the opening follows the audio's level, and
// the pose offsets respect the mouth's limits.

#include "speech/mouth_envelope.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>

#include "speech/speech_synth.h"

namespace mexi {
namespace {

double Pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  const double ma = std::accumulate(a.begin(), a.begin() + n, 0.0) / n;
  const double mb = std::accumulate(b.begin(), b.begin() + n, 0.0) / n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

TEST(MouthEnvelopeTest, SilenceKeepsTheMouthShut) {
  MouthEnvelope dut;
  const std::vector<int16_t> silence(22050 * 2, 0);
  for (double o : dut.Openings(silence, 22050)) EXPECT_EQ(o, 0.0);
  EXPECT_EQ(dut.Update({}), 0.0);
  // noise below the gate is silence too
  std::vector<int16_t> hiss(22050, 0);
  for (std::size_t i = 0; i < hiss.size(); ++i) hiss[i] = (i % 2 ? 60 : -60);
  for (double o : dut.Openings(hiss, 22050)) EXPECT_EQ(o, 0.0);
}

TEST(MouthEnvelopeTest, ToneOpensWithFastAttackAndClosesWithSlowerRelease) {
  EnvelopeParams p;  // 40 ms ticks, attack 20 ms, release 60 ms
  const int rate = 22050;
  // 0.5 s of a loud 200 Hz tone, then 0.5 s of silence
  std::vector<int16_t> pcm(rate, 0);
  for (int i = 0; i < rate / 2; ++i)
    pcm[i] = static_cast<int16_t>(20000 * std::sin(2 * std::numbers::pi * 200 * i / rate));
  const std::vector<double> o = MouthEnvelope(p).Openings(pcm, rate);
  ASSERT_EQ(o.size(), 25u);
  EXPECT_GT(o[0], 0.8) << "attack: 1 - exp(-2) of full opening after one tick";
  EXPECT_NEAR(o[10], 1.0, 1e-6) << "rms 0.43 is above full_open_rms";
  // release: after the tone, each tick keeps exp(-0.04/0.06) of the opening
  EXPECT_NEAR(o[13] / o[12], std::exp(-0.04 / 0.06), 1e-3);
  EXPECT_EQ(o.back(), 0.0) << "closed again before the end";
  for (double v : o) {
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 1.0);
  }
}

TEST(MouthEnvelopeTest, OpeningCorrelatesWithSpeechLevel) {
  SpeechSynth synth;
  const Utterance u = synth.Synthesize("Hello there! Nice to see you. Shall we play with my toy?", VoiceSettings{});
  EnvelopeParams p;
  const std::vector<double> rms = TickRms(u.pcm, u.sample_rate_hz, p.period_s);
  const std::vector<double> open = MouthEnvelope(p).Openings(u.pcm, u.sample_rate_hz);
  ASSERT_EQ(rms.size(), open.size());
  ASSERT_GT(open.size(), 40u);
  const double r = Pearson(rms, open);
  EXPECT_GT(r, 0.8) << "Pearson " << r;
  // the mouth really moves: open during speech, shut in pauses
  EXPECT_GT(*std::max_element(open.begin(), open.end()), 0.6);
  EXPECT_LT(*std::min_element(open.begin(), open.end()), 0.05);
}

TEST(MouthEnvelopeTest, TickRmsOfAFullScaleSquareWaveIsOne) {
  std::vector<int16_t> square(1000);
  for (std::size_t i = 0; i < square.size(); ++i) square[i] = (i / 10) % 2 ? 32767 : -32768;
  const auto rms = TickRms(square, 1000, 0.25);
  ASSERT_EQ(rms.size(), 4u);
  for (double v : rms) EXPECT_NEAR(v, 1.0, 1e-4);
  EXPECT_THROW(TickRms(square, 0, 0.04), std::invalid_argument);
}

TEST(MouthPoseTest, OpeningLiftsUpperAndDropsLowerCorners) {
  const MouthShape shape{0.1, 0.3};
  const MouthAngles shut = MouthPose(0.0, shape);
  for (double v : shut) EXPECT_EQ(v, 0.0);
  const MouthAngles half = MouthPose(0.5, shape);
  EXPECT_DOUBLE_EQ(half[0], 0.05);
  EXPECT_DOUBLE_EQ(half[1], 0.05);
  EXPECT_DOUBLE_EQ(half[2], -0.15);
  EXPECT_DOUBLE_EQ(half[3], -0.15);
  const MouthAngles over = MouthPose(7.0, shape);  // clamped to 1
  EXPECT_DOUBLE_EQ(over[2], -0.3);
  EXPECT_EQ(MouthPose(std::nan(""), shape)[0], 0.0);
}

TEST(MouthPoseTest, OffsetsKeepTheMouthWithinItsLimits) {
  // a smile near the limits: upper corners high, lower corners just below them
  const MouthAngles smile = {0.55, 0.55, 0.5, 0.5};
  const MouthAngles open = ApplyMouthOffsets(smile, MouthPose(1.0, MouthShape{0.2, 0.3}));
  EXPECT_DOUBLE_EQ(open[0], 0.6) << "clamped to the range";
  EXPECT_DOUBLE_EQ(open[2], 0.2);
  // a pose that breaks the coupled limit is repaired: lower at most 0.15 above upper
  const MouthAngles pressed = ApplyMouthOffsets({-0.2, 0.0, 0.3, 0.1}, {0, 0, 0, 0});
  EXPECT_DOUBLE_EQ(pressed[2], -0.05);
  EXPECT_DOUBLE_EQ(pressed[3], 0.1);
  for (double o = 0.0; o <= 1.0; o += 0.1) {
    const MouthAngles a = ApplyMouthOffsets({0.1, 0.1, 0.2, 0.2}, MouthPose(o, MouthShape{0.6, 0.6}));
    for (double v : a) EXPECT_LE(std::abs(v), 0.6);
    EXPECT_LE(a[2] - a[0], 0.15 + 1e-12);
    EXPECT_LE(a[3] - a[1], 0.15 + 1e-12);
  }
}

}  // namespace
}  // namespace mexi
