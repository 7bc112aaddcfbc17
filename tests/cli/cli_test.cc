// The mexi command line: exit codes 0 / 1 / 2 and messages that name the file and line.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "test_utils/run_mexi.h"

#include <iterator>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>
#include <vector>

namespace {

namespace fs = std::filesystem;

using Result = mexi::testing::MexiResult;
inline Result Mexi(const std::string& args) { return mexi::testing::RunMexi(args); }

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
  const auto path = Write("cli_tex.yaml",
                          "duration: 1\nactors:\n  - {name: v, type: face, texture: 'photo:nobody', "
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

// a number that is NaN, infinite or absurd in any config file: exit 2 with the file and line
struct BadConfigCase {
  const char* name;
  const char* key;   // run.yaml key that points at the broken file; "" = run.yaml itself is broken
  const char* text;  // the broken file
  int line;
  const char* field;
};

class CliBadConfigNumber : public ::testing::TestWithParam<BadConfigCase> {};

TEST_P(CliBadConfigNumber, ExitsTwoNamingFileLineAndField) {
  const BadConfigCase& c = GetParam();
  // every name its own: ctest runs the cases side by side
  const auto scenario = Write(std::string("cli_num_scenario_") + c.name + ".yaml", "duration: 0.2\n");
  const std::string broken = Write(std::string("cli_num_") + c.name + ".yaml", c.text);
  const std::string config =
      *c.key == '\0' ? broken
                     : Write(std::string("cli_num_run_") + c.name + ".yaml", std::string(c.key) + ": " + broken + "\n");
  const Result r = Mexi("run " + scenario + " --no-speech --config " + config + " --out " +
                        (fs::temp_directory_path() / (std::string("cli_num_out_") + c.name)).string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(broken + ":" + std::to_string(c.line) + ": " + c.field + ": "), std::string::npos)
      << r.output;
  EXPECT_TRUE(r.output.find("is not a finite number") != std::string::npos ||
              r.output.find("is outside") != std::string::npos)
      << r.output;
}

INSTANTIATE_TEST_SUITE_P(
    Configs, CliBadConfigNumber,
    ::testing::Values(
        BadConfigCase{"run_nan", "", "tick_rate_hz: .nan\n", 1, "tick_rate_hz"},
        BadConfigCase{"run_inf", "", "speech: false\npwm_frame_s: .inf\n", 2, "pwm_frame_s"},
        BadConfigCase{"run_minus_inf", "", "tick_rate_hz: -.inf\n", 1, "tick_rate_hz"},
        BadConfigCase{"run_overflow", "", "tick_rate_hz: 1e400\n", 1, "tick_rate_hz"},
        BadConfigCase{"run_huge", "", "pwm_frame_s: 1e308\n", 1, "pwm_frame_s"},
        BadConfigCase{"behavior", "behavior_config",
                      "behaviors:\n  - name: Neutral\n    gain: .nan\n    pose: {mouth_upper_left: 0.1}\n", 3, "gain"},
        BadConfigCase{"emotion", "emotion_config", "emotions:\n  - name: joy\n    threshold: .inf\n", 3, "threshold"},
        BadConfigCase{"perception", "perception_config", "camera:\n  fovy_deg: 1e400\n", 2, "fovy_deg"},
        BadConfigCase{"servos", "servo_config", "rad_per_us: .nan\nservos: []\n", 1, "rad_per_us"}),
    [](const auto& test) { return std::string(test.param.name); });

}  // namespace

namespace {

TEST(CliTest, PerceiveFindsTheAstronautsFaceAndWritesPercepts) {
  // the whole photograph as Debian's python3-skimage ships it (512 x 512, the face and the suit)
  const std::string photo = "/usr/lib/python3/dist-packages/skimage/data/astronaut.png";
  if (!fs::exists(photo)) GTEST_SKIP() << "python3-skimage is not installed (tools/setup.sh installs it)";
  const fs::path out = fs::temp_directory_path() / "cli_perceive";
  fs::remove_all(out);
  const Result r = Mexi("perceive " + photo + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(out / "percepts.json");
  const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(json.find("\"type\": \"face\""), std::string::npos) << json.substr(0, 400);
  EXPECT_TRUE(fs::exists(out / "astronaut_annotated.png"));
}

TEST(CliTest, PerceiveDebugListsEveryCandidateWithItsVerdict) {
  // with --debug, percepts.json says why each skin region is or is not a face (here the
  // paper's ratio template's verdicts and scores)
  const std::string photo = "/usr/lib/python3/dist-packages/skimage/data/astronaut.png";
  if (!fs::exists(photo)) GTEST_SKIP() << "python3-skimage is not installed (tools/setup.sh installs it)";
  const fs::path out = fs::temp_directory_path() / "cli_perceive_debug";
  fs::remove_all(out);
  ASSERT_EQ(Mexi("perceive " + photo + " --out " + out.string() + " --debug --detector ratio_template").exit_code, 0);
  std::ifstream in(out / "percepts.json");
  const auto frame = nlohmann::json::parse(in).at(0);
  const auto& face = frame.at("percepts").at(0);
  ASSERT_EQ(face.at("type"), "face");
  int faces = 0, refused = 0;
  for (const auto& c : frame.at("face_candidates")) {
    const std::string verdict = c.at("verdict");
    if (verdict == "face") {
      ++faces;
      EXPECT_EQ(c.at("window"), face.at("box"));  // the percept is the candidate's window
      EXPECT_GE(c.at("score").get<double>(), 0.8);
    }
    refused += verdict == "too_small" || verdict == "bad_shape";
  }
  EXPECT_EQ(faces, 1);
  EXPECT_GT(refused, 0) << "the suit and the hair leave skin regions that are no face";
  // without --debug there is no list
  ASSERT_EQ(Mexi("perceive " + photo + " --out " + out.string()).exit_code, 0);
  std::ifstream plain(out / "percepts.json");
  EXPECT_FALSE(nlohmann::json::parse(plain).at(0).contains("face_candidates"));
}

TEST(CliTest, PerceiveVerifyAndTheCameraDetectorTakeTheFalseFacesOffABookCover) {
  // the letters on the book cover of opencv-doc's left.jpg satisfy the template's relations;
  // the face verifier (--verify) sees no face's shape in most of them and says so in --debug,
  // and the detector that real images use by default (dlib's in the skin, skin_hog) finds no
  // face in them, nor does the Haar cascade there (skin_haar)
  const std::string photo = "/usr/share/doc/opencv-doc/examples/data/left.jpg";
  if (!fs::exists(photo)) GTEST_SKIP() << "opencv-doc is not installed (tools/setup.sh installs it)";
  const auto faces = [&](const std::string& flags, int* unverified) {
    const fs::path out = fs::temp_directory_path() / "cli_perceive_verify";
    fs::remove_all(out);
    const Result r = Mexi("perceive " + photo + " --out " + out.string() + " --debug " + flags);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(out / "percepts.json");
    const auto frame = nlohmann::json::parse(in).at(0);
    *unverified = 0;
    for (const auto& c : frame.at("face_candidates")) *unverified += c.at("verdict") == "unverified";
    int n = 0;
    for (const auto& p : frame.at("percepts")) n += p.at("type") == "face";
    return n;
  };
  int unverified = 0;
  EXPECT_GE(faces("--detector ratio_template", &unverified), 3);
  EXPECT_EQ(unverified, 0);
  EXPECT_LE(faces("--verify", &unverified), 1);  // an 18 px window on the letters stays
  EXPECT_GE(unverified, 2);
  EXPECT_EQ(faces("", &unverified), 0);
  EXPECT_EQ(unverified, 0);
  EXPECT_EQ(faces("--detector skin_haar", &unverified), 0);
}

// ticks of a run's trace.csv with a face percept
int TicksWithAFace(const fs::path& trace) {
  std::ifstream in(trace);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream cells(line); std::getline(cells, line, ',');) header.push_back(line);
  const auto column = std::find(header.begin(), header.end(), "percept.face.strength") - header.begin();
  int ticks = 0;
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::string cell;
    for (long i = 0; i <= column && std::getline(cells, cell, ','); ++i) {
    }
    ticks += !cell.empty() && std::stod(cell) > 0;
  }
  return ticks;
}

TEST(CliTest, LiveOnACameraUsesTheCameraDetector) {
  // hardware mode's camera is a real image: a clip of the book cover of left.jpg, whose letters
  // the ratio template takes for faces, gives no face with the real images' detector
  const std::string photo = "/usr/share/doc/opencv-doc/examples/data/left.jpg";
  if (!fs::exists(photo)) GTEST_SKIP() << "opencv-doc is not installed (tools/setup.sh installs it)";
  const fs::path clip = fs::temp_directory_path() / "cli_live_book_cover.mp4";
  {
    cv::Mat frame;
    cv::resize(cv::imread(photo, cv::IMREAD_COLOR), frame, cv::Size(320, 240), 0, 0, cv::INTER_AREA);
    cv::VideoWriter writer(clip.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), 25.0,
                           frame.size());
    for (int i = 0; i < 25; ++i) writer.write(frame);
  }
  const auto live = [&](const std::string& flags) {
    const fs::path out = fs::temp_directory_path() / "cli_live_camera";
    fs::remove_all(out);
    const Result r =
        Mexi("live --camera " + clip.string() + " --backend mock --no-speech --out " + out.string() + flags);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return TicksWithAFace(out / "trace.csv");
  };
  EXPECT_EQ(live(""), 0);
  // the same clip with the template as the camera's detector
  const auto perception = Write("cli_live_template.yaml", "face:\n  camera_detector: ratio_template\n");
  const auto run = Write("cli_live_run.yaml", "perception_config: " + perception + "\n");
  EXPECT_GE(live(" --config " + run), 20);
}

TEST(CliTest, EvalPerceptionPhotosScoresAnnotatedPhotographs) {
  // a user's own photographs in tests/data/photos.yaml's format, scored as mexi perceive sees them
  const std::string astronaut = "/usr/lib/python3/dist-packages/skimage/data/astronaut.png";
  const std::string coffee = "/usr/lib/python3/dist-packages/skimage/data/coffee.png";
  if (!fs::exists(astronaut) || !fs::exists(coffee)) GTEST_SKIP() << "python3-skimage is not installed";
  const auto eval = [&](const std::string& face_box, const std::string& flags, int* exit_code) {
    const auto photos =
        Write("cli_photos.yaml", "photos:\n  - {file: " + astronaut + ", objects: [face], faces: [{box: " + face_box +
                                     "}]}\n  - {file: " + coffee +
                                     ", objects: []}\n  - {file: /nonexistent/p.jpg, objects: []}\n");
    const Result r = Mexi("eval-perception --photos " + photos + " --json --check" + flags);
    *exit_code = r.exit_code;
    return nlohmann::json::parse(r.output.substr(r.output.find('{')));
  };
  int code = -1;
  const auto right = eval("[178, 70, 90, 115]", "", &code);
  EXPECT_EQ(code, 0) << right;
  EXPECT_EQ(right["detector"], "skin_hog");
  EXPECT_EQ(right["looked_at"], 2) << "the missing photograph is skipped";
  EXPECT_EQ(right["faces_counted"], 1);
  EXPECT_EQ(right["faces_found"], 1);
  EXPECT_EQ(right["false_faces"], 0);
  EXPECT_TRUE(right["targets_met"].get<bool>());
  // a box where her face is not: the face there is missed and hers is a false one
  const auto wrong = eval("[10, 300, 90, 115]", " --detector ratio_template", &code);
  EXPECT_EQ(code, 1);
  EXPECT_EQ(wrong["detector"], "ratio_template");
  EXPECT_EQ(wrong["faces_found"], 0);
  EXPECT_EQ(wrong["false_faces"], 1);
  EXPECT_EQ(wrong["photos"][0]["missed"].size(), 1u);
  // a malformed file: its line
  const auto bad = Write("cli_photos_bad.yaml", "photos:\n  - {file: a.png, objects: [cat]}\n");
  const Result r = Mexi("eval-perception --photos " + bad);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("cli_photos_bad.yaml:2"), std::string::npos) << r.output;
}

TEST(CliTest, PerceiveUnreadableInputExitsTwo) {
  const auto garbage = Write("cli_garbage.png", "this is not a PNG");
  Result r = Mexi("perceive " + garbage + " --out " + (fs::temp_directory_path() / "cli_perceive_bad").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(garbage + ": cannot read the image"), std::string::npos) << r.output;
  r = Mexi("perceive /nonexistent/video.mp4 --out " + (fs::temp_directory_path() / "cli_perceive_bad").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/nonexistent/video.mp4: cannot open the video"), std::string::npos) << r.output;
}

TEST(CliTest, FaceProtocolWorstFaceAndPrecision) {
  // the reduced face protocol (LFW faces 0, 10, ..., 90 at 0.5-2.0 m, centred and at the
  // border, standing and walking) holds the protocol's targets: every face >= 0.90, mean >= 0.98,
  // precision >= 0.99 (measured 2026-12-23: worst 0.974, face 20; mean 0.992;
  // docs/perception.md#the-face-protocol)
  const fs::path out = fs::temp_directory_path() / "cli_face_protocol";
  const Result r = Mexi("eval-perception --faces --face-stride 10 --no-haar --json --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  ASSERT_EQ(j["faces"].size(), 10u);
  EXPECT_EQ(j["frames"], 960);
  double worst = 1;
  for (const auto& face : j["faces"]) {
    worst = std::min(worst, face["recall"].get<double>());
    EXPECT_GE(face["expected"].get<int>(), 140) << "face " << face["face"] << " is in view in most eye images";
    // up to 1.0 m every face is found in all but the frame that leaves the image
    EXPECT_GE(face["by_distance"][0]["recall"].get<double>(), 0.97) << "face " << face["face"] << " at 0.5 m";
    EXPECT_GE(face["by_distance"][1]["recall"].get<double>(), 0.97) << "face " << face["face"] << " at 1.0 m";
  }
  EXPECT_GE(worst, 0.90);
  EXPECT_DOUBLE_EQ(j["all"]["worst_recall"].get<double>(), worst);
  EXPECT_GE(j["all"]["mean_recall"].get<double>(), 0.98);
  EXPECT_GE(j["all"]["precision"].get<double>(), 0.99);
  EXPECT_EQ(j["all"]["median_distance_rel_error_by_distance"].size(), 4u);
}

TEST(CliTest, FaceProtocolDistanceFromTheSkinWithinTheWindowsBounds) {
  // distance_from: skin_within_window holds the median distance error <= 15 % at every
  // distance, and with it every target of the protocol (faces 0, 20, ..., 80; measured
  // 2026-12-23 on the whole protocol: 4.0 %, against 19 % with the window's distance)
  std::ifstream shipped(std::string(MEXI_SOURCE_DIR) + "/config/perception.yaml");
  std::string perception((std::istreambuf_iterator<char>(shipped)), std::istreambuf_iterator<char>());
  const std::string line = "\n  distance_from: window ";
  ASSERT_NE(perception.find(line), std::string::npos);
  perception.replace(perception.find(line), line.size(), "\n  distance_from: skin_within_window ");
  const std::string perception_path = Write("cli_skin_within_window.yaml", perception);
  const std::string run_path = Write("cli_skin_within_window_run.yaml", "perception_config: " + perception_path + "\n");
  const fs::path out = fs::temp_directory_path() / "cli_face_protocol_skin";
  const Result r =
      Mexi("eval-perception --faces --face-stride 20 --no-haar --json --config " + run_path + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  ASSERT_EQ(j["faces"].size(), 5u);
  const auto& by_distance = j["all"]["median_distance_rel_error_by_distance"];
  ASSERT_EQ(by_distance.size(), 4u);
  for (const auto& error : by_distance) EXPECT_LE(error.get<double>(), 0.15);
  EXPECT_TRUE(j["targets_met"].get<bool>());
}

TEST(CliTest, FaceProtocolOnDlibsFaceSetFindsDarkAndLightSkin) {
  // dlib's face chips, which nothing was tuned on: the darkest of John Salley's chips (6) and
  // one of John Savage's (19); before the skin class took in darker skin face 6 scored 0.07
  if (!fs::exists(std::string(MEXI_SOURCE_DIR) + "/data/faces/dlib_54.png")) {
    GTEST_SKIP() << "no dlib face chips in data/faces (tools/setup.sh extracts them from libdlib19.1)";
  }
  const fs::path out = fs::temp_directory_path() / "cli_face_protocol_dlib";
  const Result r =
      Mexi("eval-perception --faces --face-set dlib --face 6 --face 19 --no-haar --json --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  ASSERT_EQ(j["faces"].size(), 2u);
  EXPECT_EQ(j["tuned"]["faces"], 0) << "no dlib face was tuned on";
  for (const auto& face : j["faces"]) {
    EXPECT_FALSE(face["tuned"].get<bool>());
    EXPECT_GE(face["recall"].get<double>(), 0.85) << "face " << face["face"];
  }
  EXPECT_GE(j["all"]["precision"].get<double>(), 0.99);
  // a face the set does not have
  const Result bad = Mexi("eval-perception --faces --face-set dlib --face 60 --no-haar --out " + out.string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("face 60 is not in the set (0-54)"), std::string::npos) << bad.output;
}

TEST(CliTest, EvalPerceptionMeetsFloorsOnAShortWalk) {
  // the astronaut walks from 2 m to 0.7 m: floors below the targets, so that the test
  // guards against regressions without tracking tuning (docs/perception.md has the figures)
  const auto path = Write("cli_eval.yaml", R"(
duration: 6
actors:
  - name: visitor
    type: face
    texture: "photo:astronaut"
    path:
      - {t: 0, pos: [2.0, 0.1, 0.47]}
      - {t: 6, pos: [0.7, 0.0, 0.47]}
)");
  const Result r =
      Mexi("eval-perception " + path + " --json --out " + (fs::temp_directory_path() / "cli_eval").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  EXPECT_EQ(j["frames"], 150);
  EXPECT_GT(j["face"]["expected"].get<int>(), 200) << "both eyes see the face in most frames";
  EXPECT_GE(j["face"]["recall"].get<double>(), 0.8);
  EXPECT_GE(j["face"]["precision"].get<double>(), 0.95);
  EXPECT_LE(j["face"]["distance_rel_error"].get<double>(), 0.25);
  EXPECT_GT(j["haar_ms_per_frame"].get<double>(), j["ms_per_frame"].get<double>()) << "ours is faster than Haar";
}

}  // namespace

namespace {

TEST(CliTest, PerceiveFindsMessiButNotTheCrowd) {
  // opencv-doc's messi5.jpg: Haar on the whole photograph also reports a face in the crowd; ours
  // must report only his, with the real images' detector (dlib's in the skin regions), the Haar
  // cascade there and the template
  const std::string photo = "/usr/share/doc/opencv-doc/examples/data/messi5.jpg";
  if (!fs::exists(photo)) GTEST_SKIP() << "opencv-doc is not installed (tools/setup.sh installs it)";
  for (const std::string flags : {"", " --detector skin_haar", " --detector ratio_template"}) {
    SCOPED_TRACE(flags);
    const fs::path out = fs::temp_directory_path() / "cli_messi";
    fs::remove_all(out);
    const Result r = Mexi("perceive " + photo + " --out " + out.string() + flags);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(out / "percepts.json");
    const auto frames = nlohmann::json::parse(in);
    ASSERT_EQ(frames.size(), 1u);
    int faces = 0;
    for (const auto& p : frames[0]["percepts"]) {
      if (p["type"] != "face") continue;
      ++faces;
      // the face's centre lies in Haar's box of his face (226, 94, 37, 37)
      const double cx = p["box"][0].get<double>() + 0.5 * p["box"][2].get<double>();
      const double cy = p["box"][1].get<double>() + 0.5 * p["box"][3].get<double>();
      EXPECT_GE(cx, 226);
      EXPECT_LE(cx, 263);
      EXPECT_GE(cy, 94);
      EXPECT_LE(cy, 131);
    }
    EXPECT_EQ(faces, 1);
  }
}

}  // namespace

namespace {

TEST(CliTest, GalleryRendersFiveDistinctExpressions) {
  const fs::path out = fs::temp_directory_path() / "cli_gallery";
  fs::remove_all(out);
  const Result r = Mexi("gallery --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const char* emotions[] = {"neutral", "joy", "sadness", "anger", "disgust"};
  std::vector<cv::Mat> faces;
  for (const char* e : emotions) {
    cv::Mat img = cv::imread((out / (std::string(e) + ".png")).string());
    ASSERT_FALSE(img.empty()) << e;
    // the head's face: the middle of the front view
    faces.push_back(img(cv::Rect(img.cols / 4, img.rows / 6, img.cols / 2, img.rows / 2)).clone());
  }
  for (std::size_t a = 0; a < faces.size(); ++a) {
    for (std::size_t b = a + 1; b < faces.size(); ++b) {
      cv::Mat diff;
      cv::absdiff(faces[a], faces[b], diff);
      EXPECT_GT(cv::mean(diff)[0] + cv::mean(diff)[1] + cv::mean(diff)[2], 3.0)
          << emotions[a] << " and " << emotions[b] << " look the same";
    }
  }
  const cv::Mat sheet = cv::imread((out / "contact_sheet.png").string());
  EXPECT_EQ(sheet.cols, 5 * 320);
  EXPECT_TRUE(fs::exists(out / "gallery.mp4"));
}

}  // namespace
