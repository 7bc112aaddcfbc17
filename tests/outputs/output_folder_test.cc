// The output folder: written in a staging folder beside it, swapped into place whole (the old
// run's outputs dropped, the folder's other files carried over), locked against a second writer,
// untouched by a start that fails, and cleared of what killed writers left beside it.

#include "outputs/output_folder.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <string>

#include "common/input_error.h"
#include "test_utils/output_folders.h"
#include "test_utils/run_outputs.h"

namespace mexi {
namespace {

namespace fs = std::filesystem;
using testing::ReadBytes;
using testing::Snapshot;

fs::path Fresh(const std::string& name) { return testing::FreshDir("mexi_output_folder", name); }

ino_t Inode(const fs::path& p) {
  struct stat s {};
  return ::stat(p.c_str(), &s) == 0 ? s.st_ino : 0;
}

void Write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

TEST(OutputFolderTest, StagesBesideTheFolderAtTheSameDepthUnderItsLock) {
  const fs::path root = Fresh("stage");
  const OutputFolder folder((root / "run").string(), RunOutputNames());
  EXPECT_EQ(folder.staging().parent_path(), fs::absolute(root));
  EXPECT_EQ(folder.staging().filename().string(), ".run.staging-" + std::to_string(::getpid()));
  EXPECT_TRUE(fs::is_directory(folder.staging()));
  EXPECT_TRUE(fs::exists(root / ".run.lock"));
  EXPECT_FALSE(fs::exists(root / "run")) << "made by the swap only";
}

TEST(OutputFolderTest, AStartThatFailsLeavesNothingBehind) {
  const fs::path root = Fresh("abandon");
  Write(root / "old" / "trace.csv", "t\n0\n");
  const auto before = Snapshot(root);
  fs::path staging;
  {
    const OutputFolder existing((root / "old").string(), RunOutputNames());
    Write(existing.staging() / "scene.xml", "<mujoco/>");
    const OutputFolder fresh((root / "a" / "b" / "run").string(), RunOutputNames());
    EXPECT_TRUE(fs::is_directory(root / "a" / "b"));
    staging = existing.staging();
  }
  EXPECT_FALSE(fs::exists(staging));
  EXPECT_EQ(Snapshot(root), before) << "the parents made for the staging folder and the locks are gone too";
}

TEST(OutputFolderTest, CommitSwapsTheRunInWholeAndCarriesTheFoldersOtherFiles) {
  const fs::path root = Fresh("commit");
  const fs::path dir = root / "run";
  for (const char* stale : {"video.mp4", "speech.wav", "trace.csv.part", "said/000.wav", "assets/old.png"}) {
    Write(dir / stale, "old");
  }
  Write(dir / "run.log", "batch's");
  Write(dir / "notes" / "today.txt", "the user's");
  const ino_t log = Inode(dir / "run.log");
  OutputFolder folder(dir.string(), RunOutputNames());
  folder.Open();
  EXPECT_EQ(ReadBytes(folder.staging() / "run.log"), "batch's") << "there from the start (a report links it)";
  Write(folder.staging() / "assets" / "visitor.png", "png");
  Write(folder.staging() / "scene.xml", "<mujoco/>");
  std::ofstream(dir / "run.log", std::ios::app) << " more";  // written on in place while the run runs
  EXPECT_EQ(ReadBytes(dir / "video.mp4"), "old") << "a reader still sees the run before";
  folder.Commit();
  EXPECT_TRUE(folder.committed());
  EXPECT_FALSE(fs::exists(folder.staging()));
  const std::map<std::string, std::string> want = {{"assets", "<folder>"},      {"assets/visitor.png", "png"},
                                                   {"notes", "<folder>"},       {"notes/today.txt", "the user's"},
                                                   {"run.log", "batch's more"}, {"scene.xml", "<mujoco/>"}};
  EXPECT_EQ(Snapshot(dir), want);
  EXPECT_EQ(Inode(dir / "run.log"), log) << "the same file: a log still open goes on into it";
  EXPECT_FALSE(fs::exists(root / ".run.lock")) << "released";
  EXPECT_EQ(Snapshot(root).size(), want.size() + 1) << "nothing left beside it";
}

TEST(OutputFolderTest, AFileMadeInTheFolderAtTheLastMomentIsCarriedToo) {
  const fs::path root = Fresh("late");
  const fs::path dir = root / "run";
  Write(dir / "trace.csv", "old");
  OutputFolder folder(dir.string(), RunOutputNames());
  folder.Open();
  Write(dir / "late.txt", "made after Open");
  Write(folder.staging() / "trace.csv", "new");
  folder.Commit();
  EXPECT_EQ(ReadBytes(dir / "late.txt"), "made after Open");
  EXPECT_EQ(ReadBytes(dir / "trace.csv"), "new");
}

TEST(OutputFolderTest, ASecondWriterIsRefusedAtOnceNamingTheFirst) {
  const fs::path root = Fresh("second");
  const OutputFolder first((root / "run").string(), RunOutputNames());
  try {
    const OutputFolder second((root / "run").string(), RunOutputNames());
    FAIL() << "not refused";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("in use by pid " + std::to_string(::getpid()) + " ("), std::string::npos) << what;
    EXPECT_NE(what.find((root / ".run.lock").string()), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line";
  }
  EXPECT_EQ(testing::StagingFolders(root / "run").size(), 1u) << "the first one's staging folder is untouched";
}

TEST(OutputFolderTest, SharedLocksKeepOutExclusiveOnes) {
  const fs::path root = Fresh("shared");
  fs::create_directories(root / "batch");
  {
    const FolderLock a(root / "batch", LockKind::kShared);
    const FolderLock b(root / "batch", LockKind::kShared);
    EXPECT_THROW(FolderLock(root / "batch", LockKind::kExclusive), InputError);
    EXPECT_THROW(OutputFolder((root / "batch").string(), RunOutputNames()), InputError);
  }
  EXPECT_FALSE(fs::exists(root / ".batch.lock")) << "the last holder takes it away";
  const FolderLock exclusive(root / "batch", LockKind::kExclusive);
  EXPECT_THROW(FolderLock(root / "batch", LockKind::kShared), InputError);
}

TEST(OutputFolderTest, ALockFileLeftByADeadProcessIsNoLock) {
  const fs::path root = Fresh("stale_lock");
  Write(root / ".run.lock", "999999999 mexi run killed.yaml\n");
  OutputFolder folder((root / "run").string(), RunOutputNames());
  EXPECT_EQ(ReadBytes(root / ".run.lock").rfind(std::to_string(::getpid()) + " ", 0), 0u) << "its own line alone";
}

TEST(OutputFolderTest, WhatKilledWritersLeftBesideItIsRemovedAndListed) {
  const fs::path root = Fresh("leftovers");
  Write(root / ".run.staging-4242" / "trace.csv.part", "t\n0\n");
  Write(root / ".run.old-4243" / "trace.csv", "t\n0\n");
  Write(root / ".other.staging-4244" / "trace.csv.part", "another folder's");
  Write(root / ".run.staging-x.staging-4245" / "trace.csv.part", "the folder run.staging-x's");
  const OutputFolder folder((root / "run").string(), RunOutputNames());
  ASSERT_EQ(folder.removed_leftovers().size(), 2u);
  EXPECT_FALSE(fs::exists(root / ".run.staging-4242"));
  EXPECT_FALSE(fs::exists(root / ".run.old-4243"));
  EXPECT_TRUE(fs::exists(root / ".other.staging-4244"));
  EXPECT_TRUE(fs::exists(root / ".run.staging-x.staging-4245"));
}

class SwapTest : public ::testing::TestWithParam<SwapMethod> {};

TEST_P(SwapTest, TheNewFolderTakesTheOldOnesPlace) {
  const fs::path root = Fresh(GetParam() == SwapMethod::kExchange ? "exchange" : "aside");
  Write(root / "run" / "a", "old");
  Write(root / "staging" / "b", "new");
  const fs::path old = SwapFolders(root / "staging", root / "run", root / "aside", GetParam());
  EXPECT_EQ(ReadBytes(root / "run" / "b"), "new");
  EXPECT_FALSE(fs::exists(root / "run" / "a"));
  EXPECT_EQ(ReadBytes(old / "a"), "old");
  // into no folder at all
  Write(root / "staging2" / "c", "first");
  EXPECT_TRUE(SwapFolders(root / "staging2", root / "fresh", root / "aside2", GetParam()).empty());
  EXPECT_EQ(ReadBytes(root / "fresh" / "c"), "first");
}

INSTANTIATE_TEST_SUITE_P(Methods, SwapTest, ::testing::Values(SwapMethod::kExchange, SwapMethod::kAside),
                         [](const auto& p) {
                           return std::string(p.param == SwapMethod::kExchange ? "Exchange" : "Aside");
                         });

TEST(OutputFolderTest, AnOpenedRunThatIsDroppedIsSwappedInAGalleryIsNot) {
  const fs::path root = Fresh("unfinished");
  Write(root / "run" / "trace.csv", "old");
  Write(root / "gallery" / "joy.png", "old");
  {
    OutputFolder run((root / "run").string(), RunOutputNames(), Unfinished::kSwapIn);
    OutputFolder gallery((root / "gallery").string(), OwnedNames{{"joy.png"}, {}}, Unfinished::kDiscard);
    run.Open();
    gallery.Open();
    Write(run.staging() / "trace.csv", "new");
    Write(gallery.staging() / "joy.png", "new");
  }  // as an exception on the way out would drop them
  EXPECT_EQ(ReadBytes(root / "run" / "trace.csv"), "new");
  EXPECT_EQ(ReadBytes(root / "gallery" / "joy.png"), "old");
  EXPECT_TRUE(testing::StagingFolders(root / "gallery").empty());
}

TEST(OutputFolderTest, ALinkToAFolderStaysALink) {
  const fs::path root = Fresh("link");
  Write(root / "real" / "trace.csv", "old");
  fs::create_directory_symlink(root / "real", root / "link");
  OutputFolder folder((root / "link").string(), RunOutputNames());
  EXPECT_EQ(folder.staging().parent_path(), root);
  Write(folder.staging() / "trace.csv", "new");
  folder.Commit();
  EXPECT_TRUE(fs::is_symlink(root / "link"));
  EXPECT_EQ(ReadBytes(root / "real" / "trace.csv"), "new");
}

TEST(OutputFolderTest, MessagesNameTheFinalPlace) {
  const fs::path root = Fresh("terms");
  const OutputFolder folder((root / "run").string(), RunOutputNames());
  EXPECT_EQ(folder.InFinalTerms("cannot write " + (folder.staging() / "trace.csv").string() + ": full"),
            "cannot write " + (root / "run" / "trace.csv").string() + ": full");
}

TEST(OutputFolderTest, AFileInTheWayIsBadInput) {
  const fs::path root = Fresh("file");
  std::ofstream(root / "run") << "a file";
  EXPECT_THROW(OutputFolder((root / "run").string(), RunOutputNames()), InputError);
  EXPECT_EQ(ReadBytes(root / "run"), "a file");
}

TEST(OutputFolderTest, ATrailingSlashNamesTheSameFolder) {
  const fs::path root = Fresh("slash");
  OutputFolder folder((root / "run").string() + "/", RunOutputNames());
  EXPECT_EQ(folder.dir(), (root / "run").string());
  folder.Commit();
  EXPECT_TRUE(fs::is_directory(root / "run"));
}

TEST(OwnedNamesTest, NamesAndSuffixes) {
  const OwnedNames owned{{"percepts.json"}, {"_annotated.png"}};
  EXPECT_TRUE(owned.Owns("percepts.json"));
  EXPECT_TRUE(owned.Owns("astronaut_annotated.png"));
  EXPECT_FALSE(owned.Owns("_annotated.png.txt"));
  EXPECT_FALSE(owned.Owns("notes.txt"));
  EXPECT_FALSE(RunOutputNames().Owns("run.log"));
}

}  // namespace
}  // namespace mexi
