// `mexi perceive`'s work without the command line: a photograph in, its percepts and the
// annotated picture out.

#include "evaluation/perceive_media.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "common/input_error.h"

namespace mexi {
namespace {

namespace fs = std::filesystem;

TEST(PerceiveMediaTest, ThePhotographsFaceIsInPerceptsJson) {
  const fs::path out = fs::temp_directory_path() / "mexi_perceive_media_test";
  fs::remove_all(out);
  PerceiveSpec spec;
  spec.input = MEXI_SOURCE_DIR "/data/faces/astronaut.png";
  spec.out_dir = out.string();
  ASSERT_EQ(PerceiveMedia(spec, RealImageConfig("", "", false)), 1u);
  EXPECT_TRUE(fs::exists(out / "astronaut_annotated.png"));
  const nlohmann::json frames = nlohmann::json::parse(std::ifstream(out / "percepts.json"));
  ASSERT_EQ(frames.size(), 1u);
  int faces = 0;
  for (const auto& p : frames[0]["percepts"]) faces += p["type"] == "face" ? 1 : 0;
  EXPECT_EQ(faces, 1);
  fs::remove_all(out);
}

TEST(PerceiveMediaTest, TheDetectorNamedOrTheVerifierChooseTheConfig) {
  EXPECT_EQ(RealImageConfig("", "skin_haar", false).face.detector, FaceDetectorKind::kSkinHaar);
  const PerceptionConfig verified = RealImageConfig("", "", true);
  EXPECT_EQ(verified.face.detector, FaceDetectorKind::kRatioTemplate);
  EXPECT_FALSE(verified.face.verifier.model.empty());
}

TEST(PerceiveMediaTest, AFileThatIsNoImageOrVideoIsBadInput) {
  const fs::path bad = fs::temp_directory_path() / "mexi_perceive_not_a_video.mp4";
  std::ofstream(bad) << "not a video";
  PerceiveSpec spec;
  spec.input = bad.string();
  spec.out_dir = (fs::temp_directory_path() / "mexi_perceive_bad").string();
  EXPECT_THROW(PerceiveMedia(spec, RealImageConfig("", "", false)), InputError);
  fs::remove(bad);
}

}  // namespace
}  // namespace mexi
