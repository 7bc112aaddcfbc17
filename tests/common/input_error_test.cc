// Bounded input files (common/input_error.h): only a regular file of at most the cap is read;
// a device, a FIFO, a directory or a file over the cap is refused at once with its own message.

#include "common/input_error.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/yaml_fields.h"

namespace mexi {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string MessageOf(const std::string& path, std::size_t max_bytes = kMaxInputFileBytes) {
  try {
    ReadInputFile(path, max_bytes);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 0);
    return e.message();
  }
  ADD_FAILURE() << path << " was read";
  return "";
}

TEST(InputFile, ARegularFileIsReadWhole) {
  const fs::path p = fs::temp_directory_path() / "input_error_ok.yaml";
  std::ofstream(p) << "duration: 1\n";
  EXPECT_EQ(ReadInputFile(p.string()), "duration: 1\n");
  EXPECT_NO_THROW(CheckInputFile(p.string()));
}

TEST(InputFile, DevicesAreRefusedWithoutReading) {
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(MessageOf("/dev/urandom"), "is a character device, not a regular file");
  EXPECT_EQ(MessageOf("/dev/zero"), "is a character device, not a regular file");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
}

TEST(InputFile, AFifoIsRefusedWithoutBlocking) {
  const fs::path p = fs::temp_directory_path() / "input_error_fifo";
  fs::remove(p);
  ASSERT_EQ(::mkfifo(p.c_str(), 0600), 0);
  // no writer ever comes: opening it for reading would block forever
  EXPECT_EQ(MessageOf(p.string()), "is a FIFO (named pipe), not a regular file");
  fs::remove(p);
}

TEST(InputFile, DirectoryMissingAndOversizedFilesHaveTheirOwnMessages) {
  EXPECT_EQ(MessageOf(fs::temp_directory_path().string()), "is a directory, not a file");
  EXPECT_EQ(MessageOf("/nonexistent/input.yaml"), "cannot open the file (missing)");
  const fs::path big = fs::temp_directory_path() / "input_error_50mb.yaml";
  { std::ofstream(big) << "duration: 1\n"; }
  fs::resize_file(big, 50u << 20);  // sparse: 50 MB of size, no time to write it
  EXPECT_EQ(MessageOf(big.string()), "is 50.0 MiB, over the 2.0 MiB an input file may have");
  EXPECT_THAT(MessageOf(big.string(), 1024), HasSubstr("over the 1 KiB"));
  fs::remove(big);
}

TEST(InputFile, YamlTextOverTheCapIsRefused) {
  try {
    yaml::LoadText(std::string(kMaxInputFileBytes + 1, '#'), "big.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("big.yaml: is 2097153 bytes, over the 2 MiB"));
  }
}

}  // namespace
}  // namespace mexi
