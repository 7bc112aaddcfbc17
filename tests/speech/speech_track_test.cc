// The run's sound track: placement and mixing at simulated times, the WAV round trip, and
// muxing the audio into an MP4.

#include "speech/speech_track.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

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
  ASSERT_EQ(dut.pcm().size(), 2000u);
  EXPECT_DOUBLE_EQ(dut.Add(0.5, Constant(100, 300)), 0.8);
  dut.Add(0.7, Constant(1000, 200));
  EXPECT_EQ(dut.pcm()[499], 0);
  EXPECT_EQ(dut.pcm()[500], 100);
  EXPECT_EQ(dut.pcm()[750], 1100) << "overlap is summed, not replaced";
  EXPECT_EQ(dut.pcm()[850], 1000);
  EXPECT_EQ(dut.pcm()[900], 0);
  EXPECT_TRUE(dut.IsSpeaking(0.6));
  EXPECT_FALSE(dut.IsSpeaking(0.95));
  EXPECT_DOUBLE_EQ(dut.busy_until_s(), 0.9);
  // saturation instead of wrap-around, and the end of the run cuts the utterance
  dut.Add(1.9, Constant(32000, 500));
  dut.Add(1.9, Constant(32000, 500));
  EXPECT_EQ(dut.pcm()[1950], 32767);
  EXPECT_EQ(dut.pcm().size(), 2000u);
  EXPECT_THROW(dut.Add(0.0, Constant(1, 10, 22050)), std::invalid_argument);
}

TEST(SpeechTrackTest, WindowIsOneTickOfTheTrack) {
  SpeechTrack dut(1000, 1.0);
  dut.Add(0.2, Constant(7, 100));
  const auto w = dut.Window(0.2, 0.04);
  ASSERT_EQ(w.size(), 40u);
  EXPECT_EQ(w[0], 7);
  EXPECT_EQ(dut.Window(0.98, 0.04).size(), 20u) << "clipped at the end";
  EXPECT_TRUE(dut.Window(1.5, 0.04).empty());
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
  EXPECT_EQ(back.pcm, dut.pcm());
  EXPECT_THROW(dut.WriteWav((dir / "no/such/dir/x.wav").string()), std::runtime_error);
  EXPECT_THROW(ReadWav((dir / "missing.wav").string()), std::runtime_error);
}

TEST(SpeechTrackTest, MuxGivesAnMp4WithAnAudioStream) {
  if (!ToolInPath("ffmpeg") || !ToolInPath("ffprobe")) GTEST_SKIP() << "ffmpeg/ffprobe not installed";
  const fs::path dir = TempDir("mux");
  const std::string video = (dir / "video.mp4").string(), wav = (dir / "speech.wav").string(),
                    out = (dir / "with_audio.mp4").string(), probe = (dir / "probe.txt").string();
  // a tiny silent test video: 1 s of colour
  const ToolStatus made = RunTool({"ffmpeg", "-nostdin", "-y", "-f", "lavfi", "-i", "color=c=blue:s=64x48:r=25:d=1",
                                   "-c:v", "mpeg4", video});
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
