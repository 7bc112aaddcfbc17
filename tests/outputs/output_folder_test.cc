// The output folder: untouched by a start that fails, cleared of an earlier run's
// outputs by one that succeeds, the staged scene moved in.

#include "outputs/output_folder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include "common/input_error.h"
#include "test_utils/run_outputs.h"

namespace mexi {
namespace {

namespace fs = std::filesystem;

std::string ReadText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// every entry under dir, with a file's bytes
std::map<std::string, std::string> Snapshot(const fs::path& dir) {
  std::map<std::string, std::string> entries;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    entries[fs::relative(e.path(), dir).string()] = e.is_regular_file() ? ReadText(e.path()) : "<folder>";
  }
  return entries;
}

TEST(OutputFolderTest, StagesBesideTheFolderAtTheSameDepth) {
  const fs::path root = testing::FreshDir("mexi_output_folder", "stage");
  const OutputFolder folder((root / "run").string());
  EXPECT_EQ(folder.staging().parent_path(), fs::absolute(root));
  EXPECT_EQ(folder.staging().filename().string().rfind(".run.starting-", 0), 0u) << folder.staging();
  EXPECT_TRUE(fs::is_directory(folder.staging()));
  EXPECT_FALSE(fs::exists(root / "run")) << "made by Open only";
}

TEST(OutputFolderTest, AStartThatFailsLeavesNothingBehind) {
  const fs::path root = testing::FreshDir("mexi_output_folder", "abandon");
  fs::create_directories(root / "old");
  std::ofstream(root / "old" / "trace.csv") << "t\n0\n";
  const auto before = Snapshot(root);
  fs::path staging;
  {
    const OutputFolder existing((root / "old").string());
    std::ofstream(existing.staging() / "scene.xml") << "<mujoco/>";
    const OutputFolder fresh((root / "a" / "b" / "run").string());
    EXPECT_TRUE(fs::is_directory(root / "a" / "b"));
    staging = existing.staging();
  }
  EXPECT_FALSE(fs::exists(staging));
  EXPECT_EQ(Snapshot(root), before) << "the parents made for the staging folder are gone too";
}

TEST(OutputFolderTest, OpenRemovesAnEarlierRunsOutputsAndMovesTheSceneIn) {
  const fs::path root = testing::FreshDir("mexi_output_folder", "open");
  const fs::path dir = root / "run";
  fs::create_directories(dir / "said");
  fs::create_directories(dir / "assets");
  for (const char* stale : {"video.mp4", "speech.wav", "trace.csv.part", "said/000.wav", "assets/old.png"}) {
    std::ofstream(dir / stale) << "old";
  }
  std::ofstream(dir / "run.log") << "batch's";
  std::ofstream(dir / "notes.txt") << "the user's";
  OutputFolder folder(dir.string());
  fs::create_directories(folder.staging() / "assets");
  std::ofstream(folder.staging() / "assets" / "visitor.png") << "png";
  std::ofstream(folder.staging() / "scene.xml") << "<mujoco/>";
  folder.Open();
  EXPECT_TRUE(folder.opened());
  EXPECT_FALSE(fs::exists(folder.staging()));
  const std::map<std::string, std::string> want = {{"assets", "<folder>"},
                                                   {"assets/visitor.png", "png"},
                                                   {"notes.txt", "the user's"},
                                                   {"run.log", "batch's"},
                                                   {"scene.xml", "<mujoco/>"}};
  EXPECT_EQ(Snapshot(dir), want);
}

TEST(OutputFolderTest, AFileInTheWayIsBadInput) {
  const fs::path root = testing::FreshDir("mexi_output_folder", "file");
  std::ofstream(root / "run") << "a file";
  EXPECT_THROW(OutputFolder((root / "run").string()), InputError);
  EXPECT_EQ(ReadText(root / "run"), "a file");
}

TEST(OutputFolderTest, ATrailingSlashNamesTheSameFolder) {
  const fs::path root = testing::FreshDir("mexi_output_folder", "slash");
  OutputFolder folder((root / "run").string() + "/");
  EXPECT_EQ(folder.dir(), (root / "run").string());
  folder.Open();
  EXPECT_TRUE(fs::is_directory(root / "run"));
}

}  // namespace
}  // namespace mexi
