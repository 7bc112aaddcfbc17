// The mexi command line: exit codes 0 / 1 / 2 and messages that name the file and line.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct Result {
  int exit_code = -1;
  std::string output;
};

Result Mexi(const std::string& args) {
  const std::string cmd = std::string(MEXI_BINARY_DIR) + "/mexi " + args + " 2>&1";
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 512> buf{};
  while (fgets(buf.data(), buf.size(), p) != nullptr) r.output += buf.data();
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string Write(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p.string();
}

TEST(CliTest, PassingScenarioExitsZero) {
  const auto path = Write("cli_ok.yaml", "duration: 0.4\nexpect:\n  - {event: 't >= 0.2', name: later}\n");
  const Result r = Mexi("run " + path + " --out " + (fs::temp_directory_path() / "cli_ok").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(CliTest, FailedExpectationExitsOne) {
  const auto path = Write("cli_fail.yaml", "duration: 0.4\nexpect:\n  - {event: 't >= 5', name: never}\n");
  const Result r = Mexi("run " + path + " --out " + (fs::temp_directory_path() / "cli_fail").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("FAIL"), std::string::npos);
  EXPECT_TRUE(fs::exists(fs::temp_directory_path() / "cli_fail" / "trace.csv")) << "nothing recorded is lost";
}

TEST(CliTest, BadScenarioExitsTwoWithFileAndLine) {
  const auto path = Write("cli_bad.yaml", "duration: 1\nactors:\n  - name: a\n    type: robot\n    path: []\n");
  const Result r = Mexi("run " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(path + ":4: unknown actor type 'robot'"), std::string::npos) << r.output;
}

TEST(CliTest, MissingTextureExitsTwo) {
  const auto path = Write("cli_tex.yaml", "duration: 1\nactors:\n  - {name: v, type: face, texture: 'photo:nobody', "
                                          "path: [{t: 0, pos: [1, 0, 0.5]}]}\n");
  const Result r = Mexi("run " + path + " --out " + (fs::temp_directory_path() / "cli_tex").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(path + ":3: texture 'photo:nobody'"), std::string::npos) << r.output;
}

TEST(CliTest, UnknownOptionAndUnwritableOutputExitTwo) {
  EXPECT_EQ(Mexi("run x.yaml --frobnicate").exit_code, 2);
  EXPECT_EQ(Mexi("").exit_code, 2);
  const auto path = Write("cli_out.yaml", "duration: 0.2\n");
  const Result r = Mexi("run " + path + " --out /proc/mexi_cannot_write_here");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/proc/mexi_cannot_write_here"), std::string::npos) << r.output;
}

TEST(CliTest, BadRunConfigExitsTwo) {
  const auto scenario = Write("cli_cfg.yaml", "duration: 0.2\n");
  const auto config = Write("cli_cfg_run.yaml", "render:\n  eye_width_px: 3\n");
  const Result r = Mexi("run " + scenario + " --config " + config);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(config + ":2:"), std::string::npos) << r.output;
}

}  // namespace
