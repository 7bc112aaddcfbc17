// The run's sound track: placement and mixing at simulated times, the sparse track against a
// dense reference (samples, windows, WAV bytes) and its memory, the WAV round trip, and muxing
// the audio into an MP4. Window's allocations are counted in speech_track_alloc_test.cc.

#include "speech/speech_track.h"

#include <gtest/gtest.h>
#include <sndfile.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <span>
#include <sstream>
#include <vector>

#include "speech/subprocess.h"

namespace mexi {
namespace {

namespace fs = std::filesystem;

Utterance Constant(int16_t value, std::size_t n, int rate = 1000) {
  Utterance u;
  u.sample_rate_hz = rate;
  u.pcm.assign(n, value);
  return u;
}

fs::path TempDir(const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / ("mexi_speech_" + tag);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(SpeechTrackTest, UtterancesLandAtTheirTimesAndOverlapsMix) {
  SpeechTrack dut(1000, 2.0);
  ASSERT_EQ(dut.sample_count(), 2000u);
  ASSERT_EQ(dut.Samples().size(), 2000u);
  EXPECT_EQ(dut.stored_samples(), 0u) << "silence is not stored";
  EXPECT_DOUBLE_EQ(dut.Add(0.5, Constant(100, 300)), 0.8);
  dut.Add(0.7, Constant(1000, 200));
  std::vector<int16_t> pcm = dut.Samples();
  EXPECT_EQ(pcm[499], 0);
  EXPECT_EQ(pcm[500], 100);
  EXPECT_EQ(pcm[750], 1100) << "overlap is summed, not replaced";
  EXPECT_EQ(pcm[850], 1000);
  EXPECT_EQ(pcm[900], 0);
  EXPECT_EQ(dut.stored_samples(), 400u) << "the overlapping utterances are one piece [0.5, 0.9)";
  EXPECT_EQ(dut.piece_count(), 1u);
  EXPECT_TRUE(dut.IsSpeaking(0.6));
  EXPECT_FALSE(dut.IsSpeaking(0.95));
  EXPECT_DOUBLE_EQ(dut.busy_until_s(), 0.9);
  // saturation instead of wrap-around, and the end of the run cuts the utterance
  dut.Add(1.9, Constant(32000, 500));
  dut.Add(1.9, Constant(32000, 500));
  pcm = dut.Samples();
  EXPECT_EQ(pcm[1950], 32767);
  EXPECT_EQ(pcm.size(), 2000u);
  EXPECT_EQ(dut.sample_count(), 2000u);
  EXPECT_EQ(dut.stored_samples(), 500u) << "cut at the end: 100 samples of [1.9, 2.0)";
  EXPECT_THROW(dut.Add(0.0, Constant(1, 10, 22050)), std::invalid_argument);
  EXPECT_EQ(dut.Samples(), pcm) << "a refused utterance changes nothing";
}

TEST(SpeechTrackTest, WindowIsOneTickOfTheTrack) {
  SpeechTrack dut(1000, 1.0);
  dut.Add(0.2, Constant(7, 100));
  const auto w = dut.Window(0.2, 0.04);
  ASSERT_EQ(w.size(), 40u);
  EXPECT_EQ(w[0], 7);
  EXPECT_EQ(dut.Window(0.98, 0.04).size(), 20u) << "clipped at the end";
  EXPECT_TRUE(dut.Window(1.5, 0.04).empty());
  EXPECT_EQ(dut.Window(0.19, 0.04)[10], 7) << "across the piece's edge (mixed in the scratch buffer)";
  EXPECT_EQ(dut.Window(0.19, 0.04)[9], 0);
  EXPECT_EQ(dut.Window(0.5, 0.04).size(), 40u) << "silence";
  EXPECT_EQ(dut.Window(0.5, 0.04)[0], 0);
}

TEST(SpeechTrackTest, WindowInsideAnUtteranceIsNotACopy) {
  SpeechTrack dut(1000, 1.0);
  dut.Add(0.2, Constant(7, 100));
  // two ticks inside the piece are consecutive in its storage (the scratch buffer would give
  // the same address twice), and a later window elsewhere leaves them valid
  const auto a = dut.Window(0.2, 0.04), b = dut.Window(0.24, 0.04);
  EXPECT_EQ(a.data() + a.size(), b.data());
  const auto silence = dut.Window(0.5, 0.04);
  EXPECT_EQ(silence[0], 0);
  EXPECT_EQ(a[0], 7);
  EXPECT_EQ(b[39], 7);
}

TEST(SpeechTrackTest, ALongTrackCostsOnlyItsUtterances) {
  // one day at espeak's rate would be 1.9 G samples (3.8 GB) dense
  constexpr int kRate = 22050;
  SpeechTrack dut(kRate, 24 * 3600.0);
  EXPECT_EQ(dut.sample_count(), std::size_t{24} * 3600 * kRate);
  EXPECT_DOUBLE_EQ(dut.duration_s(), 24 * 3600.0);
  const Utterance two_s = Constant(1234, 2 * kRate, kRate);
  dut.Add(60.0, two_s);
  dut.Add(3600.0, two_s);
  dut.Add(3601.0, two_s);  // overlaps the previous one: one piece [3600, 3603)
  dut.Add(12 * 3600.0, two_s);
  dut.Add(24 * 3600.0 - 1.0, two_s);  // cut at the end: 1 s stored
  dut.Add(24 * 3600.0 + 5.0, two_s);  // past the end: nothing stored
  EXPECT_EQ(dut.stored_samples(), std::size_t{2 + 3 + 2 + 1} * kRate);
  EXPECT_EQ(dut.piece_count(), 4u);
  EXPECT_EQ(dut.Window(3601.5, 0.04)[0], 2468) << "the overlap is summed";
  EXPECT_EQ(dut.Window(3600.5, 0.04)[0], 1234);
  EXPECT_EQ(dut.Window(6 * 3600.0, 0.04).size(), std::size_t{882});
  EXPECT_EQ(dut.Window(6 * 3600.0, 0.04)[0], 0);
  EXPECT_EQ(dut.Window(24 * 3600.0 - 0.02, 0.04).size(), std::size_t{441}) << "clipped at the end";
  EXPECT_EQ(dut.Samples(24 * 3600.0 - 0.5, 1.0), std::vector<int16_t>(std::size_t{kRate} / 2, 1234));
  EXPECT_EQ(dut.stored_samples(), std::size_t{8} * kRate) << "reading does not store";
}

// The dense track this one replaced, as the reference: one int16 per sample of the run, the same
// sample rounding and the same saturating sum.
class DenseReference {
 public:
  DenseReference(int rate, double duration_s)
      : rate_(rate), pcm_(static_cast<std::size_t>(std::llround(duration_s * rate)), 0), stored_(pcm_.size(), false) {}
  std::size_t SampleAt(double t_s) const {
    if (!(t_s > 0.0)) return 0;
    return std::min(pcm_.size(), static_cast<std::size_t>(std::llround(t_s * rate_)));
  }
  void Add(double start_s, const std::vector<int16_t>& u) {
    const std::size_t first = SampleAt(start_s), n = std::min(u.size(), pcm_.size() - first);
    for (std::size_t i = 0; i < n; ++i) {
      pcm_[first + i] = static_cast<int16_t>(std::clamp(static_cast<int>(pcm_[first + i]) + u[i], -32768, 32767));
      stored_[first + i] = true;
    }
  }
  std::vector<int16_t> Window(double start_s, double period_s) const {
    const std::size_t a = SampleAt(start_s), b = std::max(a, SampleAt(start_s + period_s));
    return {pcm_.begin() + static_cast<std::ptrdiff_t>(a), pcm_.begin() + static_cast<std::ptrdiff_t>(b)};
  }
  // the samples some utterance covers, and the runs they make (touching runs are one)
  std::size_t Covered() const { return static_cast<std::size_t>(std::count(stored_.begin(), stored_.end(), true)); }
  std::size_t Runs() const {
    std::size_t runs = 0;
    for (std::size_t i = 0; i < stored_.size(); ++i) runs += stored_[i] && (i == 0 || !stored_[i - 1]);
    return runs;
  }
  const std::vector<int16_t>& pcm() const { return pcm_; }

 private:
  int rate_;
  std::vector<int16_t> pcm_;
  std::vector<bool> stored_;
};

// what the dense track's WriteWav did: the whole vector in one sf_write_short
void WriteDenseWav(const std::string& path, int rate, std::span<const int16_t> pcm) {
  SF_INFO info{};
  info.samplerate = rate;
  info.channels = 1;
  info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  SNDFILE* file = sf_open(path.c_str(), SFM_WRITE, &info);
  ASSERT_NE(file, nullptr) << sf_strerror(nullptr);
  EXPECT_EQ(sf_write_short(file, pcm.data(), static_cast<sf_count_t>(pcm.size())), static_cast<sf_count_t>(pcm.size()));
  EXPECT_EQ(sf_close(file), 0);
}

std::string FileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

TEST(SpeechTrackTest, SameSamplesAndFilesAsTheDenseTrack) {
  // 22050 Hz over 5 s: 110 250 samples, so the WAV takes more than one 64 Ki chunk
  constexpr int kRate = 22050;
  constexpr double kDuration = 5.0;
  const fs::path dir = TempDir("dense_reference");
  std::mt19937 rng(20240607);
  const auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  const auto sample_time = [&](std::size_t lo, std::size_t hi) {  // a time on a sample, for touching utterances
    return static_cast<double>(std::uniform_int_distribution<std::size_t>(lo, hi)(rng)) / kRate;
  };
  for (int round = 0; round < 12; ++round) {
    SCOPED_TRACE("round " + std::to_string(round));
    SpeechTrack dut(kRate, kDuration);
    DenseReference ref(kRate, kDuration);
    double last_end_s = 0.0;
    for (int add = 0; add < 25; ++add) {
      Utterance u;
      u.sample_rate_hz = kRate;
      const std::size_t n = std::uniform_int_distribution<std::size_t>(0, kRate / 2)(rng);
      const int16_t amplitude = static_cast<int16_t>(std::uniform_int_distribution<int>(100, 32767)(rng));
      for (std::size_t i = 0; i < n; ++i) {
        u.pcm.push_back(static_cast<int16_t>(std::uniform_int_distribution<int>(-amplitude - 1, amplitude)(rng)));
      }
      double start_s = 0.0;
      switch (std::uniform_int_distribution<int>(0, 5)(rng)) {
        case 0: start_s = uniform(-0.5, 0.01); break;                        // before (or at) 0
        case 1: start_s = uniform(kDuration - 0.3, kDuration + 0.2); break;  // at the end, or past it
        case 2: start_s = last_end_s; break;                                 // touching the previous one
        case 3: start_s = sample_time(0, static_cast<std::size_t>(kDuration * kRate)); break;
        default: start_s = uniform(0.0, kDuration); break;
      }
      const double end_s = dut.Add(start_s, u);
      EXPECT_DOUBLE_EQ(end_s, std::max(0.0, start_s) + u.duration_s());
      last_end_s = static_cast<double>(ref.SampleAt(start_s) + n) / kRate;
      ref.Add(start_s, u.pcm);
      EXPECT_TRUE(u.pcm.empty() || start_s >= kDuration || dut.IsSpeaking(std::max(0.0, start_s)));
      EXPECT_GE(dut.busy_until_s(), end_s);
      ASSERT_EQ(dut.stored_samples(), ref.Covered()) << "only the utterances are stored";
      ASSERT_EQ(dut.piece_count(), ref.Runs()) << "overlapping and touching pieces are merged";
      // windows at many places: ticks, across edges, in silence, around both ends
      for (int w = 0; w < 40; ++w) {
        const double t = uniform(-0.1, kDuration + 0.1), period = w % 2 == 0 ? 0.04 : uniform(0.0, 0.3);
        const auto got = dut.Window(t, period);
        ASSERT_EQ(std::vector<int16_t>(got.begin(), got.end()), ref.Window(t, period))
            << "t " << t << " period " << period;
      }
    }
    ASSERT_EQ(dut.Samples(), ref.pcm());
    for (double t = -0.04; t < kDuration + 0.08; t += 0.04) {
      const auto got = dut.Window(t, 0.04);
      ASSERT_EQ(std::vector<int16_t>(got.begin(), got.end()), ref.Window(t, 0.04)) << "tick at " << t;
    }
    // the files: byte for byte what the dense track wrote, whole and in part
    const std::string got = (dir / "sparse.wav").string(), want = (dir / "dense.wav").string();
    dut.WriteWav(got);
    WriteDenseWav(want, kRate, ref.pcm());
    ASSERT_EQ(FileBytes(got), FileBytes(want));
    const double from = uniform(-0.5, kDuration), length = uniform(0.0, 4.0);
    dut.WriteWav(got, from, length);
    WriteDenseWav(want, kRate, ref.Window(from, length));
    ASSERT_EQ(FileBytes(got), FileBytes(want)) << "from " << from << " for " << length;
    EXPECT_EQ(dut.Samples(from, length), ref.Window(from, length));
  }
  // and a silent, empty track
  const std::string got = (dir / "empty.wav").string(), want = (dir / "empty_dense.wav").string();
  SpeechTrack empty(kRate, 0.0);
  empty.WriteWav(got);
  WriteDenseWav(want, kRate, {});
  EXPECT_EQ(FileBytes(got), FileBytes(want));
  EXPECT_TRUE(empty.Window(0.0, 0.04).empty());
}

TEST(SpeechTrackTest, WavRoundTrip) {
  const fs::path dir = TempDir("wav");
  SpeechTrack dut(22050, 1.0);
  Utterance u;
  u.sample_rate_hz = 22050;
  for (int i = 0; i < 5000; ++i) u.pcm.push_back(static_cast<int16_t>((i * 37) % 20000 - 10000));
  dut.Add(0.25, u);
  const std::string path = (dir / "speech.wav").string();
  dut.WriteWav(path);
  const Utterance back = ReadWav(path);
  EXPECT_EQ(back.sample_rate_hz, 22050);
  EXPECT_EQ(back.pcm, dut.Samples());
  EXPECT_THROW(dut.WriteWav((dir / "no/such/dir/x.wav").string()), std::runtime_error);
  EXPECT_THROW(ReadWav((dir / "missing.wav").string()), std::runtime_error);
}

TEST(SpeechTrackTest, MuxGivesAnMp4WithAnAudioStream) {
  if (!ToolInPath("ffmpeg") || !ToolInPath("ffprobe")) GTEST_SKIP() << "ffmpeg/ffprobe not installed";
  const fs::path dir = TempDir("mux");
  const std::string video = (dir / "video.mp4").string(), wav = (dir / "speech.wav").string(),
                    out = (dir / "with_audio.mp4").string(), probe = (dir / "probe.txt").string();
  // a tiny silent test video: 1 s of colour
  const ToolStatus made = RunTool(
      {"ffmpeg", "-nostdin", "-y", "-f", "lavfi", "-i", "color=c=blue:s=64x48:r=25:d=1", "-c:v", "mpeg4", video});
  ASSERT_TRUE(made.ok) << made.message;
  SpeechTrack track(22050, 1.0);
  Utterance beep;
  beep.sample_rate_hz = 22050;
  for (int i = 0; i < 11025; ++i) beep.pcm.push_back(static_cast<int16_t>(i % 50 < 25 ? 8000 : -8000));
  track.Add(0.2, beep);
  track.WriteWav(wav);

  const ToolStatus muxed = MuxAudio(video, wav, out, (dir / "ffmpeg.log").string());
  ASSERT_TRUE(muxed.ok) << muxed.message;
  ASSERT_TRUE(RunTool({"ffprobe", "-v", "error", "-show_streams", out}, probe).ok);
  std::ifstream in(probe);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("codec_type=audio"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("codec_type=video"), std::string::npos);
  EXPECT_NE(text.str().find("codec_name=aac"), std::string::npos);
  // errors are statuses, not exceptions
  EXPECT_FALSE(MuxAudio(video, wav, video).ok);
  const ToolStatus bad = MuxAudio((dir / "missing.mp4").string(), wav, out);
  EXPECT_FALSE(bad.ok);
  EXPECT_TRUE(bad.started);
}

TEST(SubprocessTest, MissingProgramIsAStatusNotAnException) {
  const ToolStatus s = RunTool({"mexi-no-such-tool-xyz", "--help"});
  EXPECT_FALSE(s.ok);
  EXPECT_FALSE(s.started);
  EXPECT_FALSE(s.message.empty());
  EXPECT_FALSE(ToolInPath("mexi-no-such-tool-xyz"));
  const ToolStatus f = RunTool({"false"});
  EXPECT_TRUE(f.started);
  EXPECT_EQ(f.exit_code, 1);
  ToolStatus bg = RunTool({"true"}, "", /*wait=*/false);
  EXPECT_TRUE(bg.ok);
  EXPECT_GT(bg.pid, 0);
  EXPECT_TRUE(WaitTool(bg).ok);
}

TEST(SubprocessTest, ArgumentsAreNotInterpretedByAShell) {
  const fs::path dir = TempDir("noshell");
  const std::string log = (dir / "out.txt").string();
  ASSERT_TRUE(RunTool({"echo", "a; rm -rf /tmp/x $(whoami) *"}, log).ok);
  std::ifstream in(log);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "a; rm -rf /tmp/x $(whoami) *");
}

}  // namespace
}  // namespace mexi
