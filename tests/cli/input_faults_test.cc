// Input faults through the `mexi` binary (docs/reliability.md#input-faults-and-what-each-does):
// each is refused with exit 2 and one line naming the file, at once (a device, a FIFO and a
// 50 MB file are never read).

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "test_utils/run_mexi.h"

namespace {

namespace fs = std::filesystem;

struct Timed {
  int exit_code = -1;
  std::string output;  // stdout and stderr
  double wall_s = 0;
  int lines() const { return static_cast<int>(std::count(output.begin(), output.end(), '\n')); }
};

// `mexi ARGS` and its wall time; one that hangs is ended by the test's ctest TIMEOUT (60 s)
Timed Mexi(const std::string& args) {
  const auto start = std::chrono::steady_clock::now();
  const mexi::testing::MexiResult r = mexi::testing::RunMexi(args);
  return {r.exit_code, r.output, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}

fs::path Dir() {
  const fs::path d = fs::temp_directory_path() / "input_faults";
  fs::create_directories(d);
  return d;
}

std::string Write(const std::string& name, const std::string& text) {
  const fs::path p = Dir() / name;
  std::ofstream(p) << text;
  return p.string();
}

std::string Out(const std::string& name) { return " --out " + (Dir() / name).string(); }

// what starting `mexi` takes on this machine now (loading MuJoCo, OpenCV, Mesa: 0.5 s at a load
// of 8 on 2 cores): a refused file must cost less than a second on top of that
double StartupSeconds() {
  static const double startup_s = Mexi("frobnicate").wall_s;
  return startup_s;
}

TEST(InputFaults, DevUrandomAndDevZeroExitTwoWithinASecond) {
  for (const std::string dev : {"/dev/urandom", "/dev/zero"}) {
    const Timed r = Mexi("run " + dev + Out("dev"));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_EQ(r.output, "error: " + dev + ": is a character device, not a regular file\n");
    EXPECT_LT(r.wall_s - StartupSeconds(), 1.0) << dev << ": " << r.wall_s << " s";
  }
}

TEST(InputFaults, AFifoExitsTwoWithoutHanging) {
  const fs::path fifo = Dir() / "scenario_fifo.yaml";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // no writer: a reader that opened it would wait forever (ctest's TIMEOUT ends the test then)
  const Timed r = Mexi("run " + fifo.string() + Out("fifo"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output, "error: " + fifo.string() + ": is a FIFO (named pipe), not a regular file\n");
  EXPECT_LT(r.wall_s - StartupSeconds(), 1.0) << r.wall_s << " s";
  fs::remove(fifo);
}

TEST(InputFaults, FiftyMegabyteScenarioIsRefusedUnread) {
  const std::string big = Write("big.yaml", "duration: 1\n");
  fs::resize_file(big, 50u << 20);
  const Timed r = Mexi("run " + big + Out("big"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output, "error: " + big + ": is 50.0 MiB, over the 2.0 MiB an input file may have\n");
  EXPECT_LT(r.wall_s - StartupSeconds(), 1.0) << r.wall_s << " s";
}

TEST(InputFaults, TenThousandActorsAreRefusedAtTheFirstOverTheCap) {
  std::string yaml = "duration: 1\nactors:\n";
  for (int i = 0; i < 10000; ++i)
    yaml += fmt::format("  - {{name: b{}, type: ball, path: [{{t: 0, pos: [1, 0, 0]}}]}}\n", i);
  const std::string path = Write("crowd.yaml", yaml);
  const Timed r = Mexi("run " + path + Out("crowd"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(path + ":103: actors: more than 100 actors"), std::string::npos) << r.output;
  EXPECT_EQ(r.lines(), 1) << r.output;
}

TEST(InputFaults, SeedOutOfRangeExitsTwoWithOneLine) {
  const std::string path = Write("seed.yaml", "duration: 0.2\n");
  for (const std::string seed : {"-1", "99999999999999999999", "4294967296"}) {
    const Timed r = Mexi("run " + path + " --seed " + seed + Out("seed"));
    EXPECT_EQ(r.exit_code, 2) << seed << ": " << r.output;
    EXPECT_EQ(r.lines(), 1) << r.output;
    EXPECT_NE(r.output.find("--seed: Value " + seed + " not in range 0 to 4294967295"), std::string::npos) << r.output;
  }
}

TEST(InputFaults, CorruptTextureSaysCannotDecodeNotNotFound) {
  const fs::path data = Dir() / "corrupt_data";
  fs::create_directories(data / "faces");
  std::ofstream(data / "faces" / "astronaut.png") << "\x89PNG\r\n\x1a\n this is not a PNG any more";
  const std::string path = Write("corrupt.yaml",
                                 "duration: 0.2\nactors:\n  - {name: v, type: face, texture: 'photo:astronaut', "
                                 "path: [{t: 0, pos: [1, 0, 0.5]}]}\n");
  const Timed r = Mexi("run " + path + " --data " + data.string() + Out("corrupt"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(path + ":3: texture 'photo:astronaut' of actor 'v': cannot decode " +
                          (data / "faces" / "astronaut.png").string() + " (corrupt or not an image)"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("not found"), std::string::npos) << r.output;
  EXPECT_EQ(r.lines(), 1) << r.output;
}

TEST(InputFaults, PerceiveOfATextFilePrintsExactlyOneLine) {
  const Timed r = Mexi("perceive README.md" + Out("perceive_readme"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.lines(), 1) << r.output;
  EXPECT_EQ(r.output.rfind("error: README.md: ", 0), 0u) << r.output;
}

TEST(InputFaults, PerceiveOfACorruptPngPrintsExactlyOneLine) {
  // a PNG signature, then garbage: libpng itself would print "libpng error: ..." first
  const std::string png = Write("corrupt.png", "\x89PNG\r\n\x1a\n this is not a PNG any more");
  const Timed r = Mexi("perceive " + png + Out("perceive_png"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output, "error: " + png + ": cannot read the image: cannot decode it (corrupt or not an image)\n");
}

TEST(InputFaults, BadModelIsOneLineNamingTheModelFile) {
  const std::string model = Write("broken_model.xml", "<mujoco>\n  <worldbody>\n    <body>\n</mujoco>\n");
  const std::string path = Write("model.yaml", "duration: 0.2\n");
  const Timed r = Mexi("run " + path + " --model " + model + Out("model"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.lines(), 1) << r.output;
  EXPECT_EQ(r.output.rfind("error: " + model + ":", 0), 0u) << r.output;
}

TEST(InputFaults, UnknownSubcommandNamesItselfAndTheSubcommands) {
  const Timed r = Mexi("frobnicate");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.lines(), 1) << r.output;
  EXPECT_NE(r.output.find("unknown subcommand 'frobnicate'"), std::string::npos) << r.output;
  for (const char* name : {"run", "firmware", "batch", "perceive", "eval-perception", "bench", "live", "gallery"}) {
    EXPECT_NE(r.output.find(name), std::string::npos) << name << ": " << r.output;
  }
}

TEST(InputFaults, PhotoTextureOutsideDataIsRefused) {
  const std::string path = Write("escape.yaml",
                                 "duration: 0.2\nactors:\n  - {name: v, type: face, texture: 'photo:../../x', "
                                 "path: [{t: 0, pos: [1, 0, 0.5]}]}\n");
  const Timed r = Mexi("run " + path + Out("escape"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(path + ":3: texture 'photo:../../x': a photo is a file of data/faces"), std::string::npos)
      << r.output;
}

}  // namespace
