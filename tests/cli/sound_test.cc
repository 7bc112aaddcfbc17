// `--sound` (implied in hardware mode): each utterance goes to the sound card as it starts, as
// its own WAV in said/, as long as the summary says; a machine without a sound card or aplay
// (like CI) only gets one warning, and the run goes on.

#include <gtest/gtest.h>
#include <sndfile.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "test_utils/run_mexi.h"

namespace {

namespace fs = std::filesystem;

TEST(SoundTest, EachUtteranceIsPlayedAsItsOwnWav) {
  const fs::path out = fs::temp_directory_path() / "mexi_sound";
  fs::remove_all(out);
  const auto r = mexi::testing::RunMexi("run " + std::string(MEXI_SOURCE_DIR) +
                                        "/scenarios/loud_noise.yaml --sound --quiet --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(out / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  const auto& said = summary["said"];
  ASSERT_GE(said.size(), 1u) << "the bang makes MEXI say something";
  for (std::size_t i = 0; i < said.size(); ++i) {
    const fs::path wav = out / "said" / (std::string(i < 10 ? "00" : "0") + std::to_string(i) + ".wav");
    SF_INFO info{};
    SNDFILE* f = sf_open(wav.c_str(), SFM_READ, &info);
    ASSERT_NE(f, nullptr) << wav;
    sf_close(f);
    EXPECT_EQ(info.channels, 1);
    EXPECT_NEAR(static_cast<double>(info.frames) / info.samplerate, said[i]["duration_s"].get<double>(), 0.01) << wav;
  }
}

}  // namespace
