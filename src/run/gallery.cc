#include "run/gallery.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "behavior/behavior_system.h"
#include "common/input_error.h"
#include "common/whole_file.h"
#include "outputs/image_file.h"
#include "outputs/output_folder.h"
#include "outputs/video_recorder.h"
#include "rig/closed_loop.h"

namespace mexi {

namespace {
namespace fs = std::filesystem;

struct Expression {
  const char* emotion;
  const char* behavior;
};
constexpr Expression kExpressions[] = {{"neutral", "Neutral"},
                                       {"joy", "Smile"},
                                       {"sadness", "LookSad"},
                                       {"anger", "LookAngry"},
                                       {"disgust", "LookDisgusted"}};
constexpr double kHold_s = 3.0;  // each expression is held this long

// what a gallery writes into its folder (an earlier gallery's are replaced, other files kept)
OwnedNames GalleryOutputNames() {
  OwnedNames owned{{"contact_sheet.png", "gallery.mp4", "gallery.json", "scene.xml", "assets"},
                   {".part", ".part.png", ".partial.mp4"}};
  for (const Expression& e : kExpressions) owned.names.push_back(fmt::format("{}.png", e.emotion));
  return owned;
}
constexpr double kSettle_s = 2.2;  // ... and photographed once the servos have arrived

// the pose one expression behaviour commands on its own (its gain 1, every other 0)
ServoCommands PoseOf(const BehaviorSystemConfig& config, const char* behavior) {
  BehaviorSystem system(config);
  const auto index = system.Find(behavior);
  if (!index) throw InputError("config/behavior.yaml", 0, fmt::format("no behaviour named {}", behavior));
  for (std::size_t b = 0; b < system.size(); ++b) system.set_gain(b, b == *index ? 1.0 : 0.0);
  PerceptFrame nothing;
  system.Tick(BehaviorInput{0.0, 0.04, &nothing, {}});
  return system.commands();
}

// the box around a face region in a model camera's image: every geom of the bodies (or named
// geoms) whose name starts with `prefix`, each as its bounding sphere projected (pinhole)
std::array<int, 4> RegionBox(const mjModel* m, const mjData* d, int camera, cv::Size image, const std::string& prefix,
                             mjtObj by) {
  const Eigen::Vector3d cam_pos = Eigen::Map<const Eigen::Vector3d>(d->cam_xpos + 3 * camera);
  const Eigen::Matrix3d cam_rot =
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->cam_xmat + 9 * camera);
  const double focal_px = 0.5 * image.height / std::tan(0.5 * m->cam_fovy[camera] * M_PI / 180.0);
  double u0 = image.width, v0 = image.height, u1 = 0, v1 = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    const char* name = by == mjOBJ_BODY ? mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[g]) : mj_id2name(m, mjOBJ_GEOM, g);
    if (name == nullptr || std::string(name).rfind(prefix, 0) != 0) continue;
    // camera frame: x right, y up, looking along -z
    const Eigen::Vector3d p = cam_rot.transpose() * (Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * g) - cam_pos);
    const double depth = -p.z();
    if (depth <= 1e-6) continue;
    const double u = 0.5 * image.width + focal_px * p.x() / depth, v = 0.5 * image.height - focal_px * p.y() / depth;
    const double r = focal_px * m->geom_rbound[g] / depth;
    u0 = std::min(u0, u - r), v0 = std::min(v0, v - r), u1 = std::max(u1, u + r), v1 = std::max(v1, v + r);
  }
  const auto clamp = [](double x, int hi) {
    return static_cast<int>(std::clamp(std::lround(x), 0L, static_cast<long>(hi)));
  };
  return {clamp(u0, image.width), clamp(v0, image.height), clamp(u1, image.width), clamp(v1, image.height)};
}

// a scripted scene: no actors, one expression after the other
Scenario GalleryScenario(const BehaviorSystemConfig& behaviors) {
  Scenario scenario;
  scenario.name = "gallery";
  scenario.file = "mexi gallery";
  scenario.duration_s = kHold_s * std::size(kExpressions);
  for (std::size_t i = 0; i < std::size(kExpressions); ++i) {
    const ServoCommands pose = PoseOf(behaviors, kExpressions[i].behavior);
    ServoKeyframe key;
    key.t_s = kHold_s * i;
    for (std::size_t s = 0; s < kServoCount; ++s) key.target_rad[s] = pose.target_rad[s];
    key.velocity_rad_s = 1.5;  // the expressions change at a calm, visible pace
    key.led_level = pose.led_level;
    scenario.servo_script.push_back(key);
  }
  return scenario;
}

// the contact sheet: the expressions side by side, captioned, like the paper's Figure 1
void WriteContactSheet(const std::vector<cv::Mat>& stills, const std::string& path) {
  std::vector<cv::Mat> tiles;
  for (std::size_t i = 0; i < stills.size(); ++i) {
    cv::Mat tile;
    cv::resize(stills[i], tile, {320, 240});
    cv::putText(tile, kExpressions[i].emotion, {10, 228}, cv::FONT_HERSHEY_SIMPLEX, 0.8, {0, 0, 0}, 3, cv::LINE_AA);
    cv::putText(tile, kExpressions[i].emotion, {10, 228}, cv::FONT_HERSHEY_SIMPLEX, 0.8, {255, 255, 255}, 1,
                cv::LINE_AA);
    tiles.push_back(tile);
  }
  cv::Mat sheet;
  cv::hconcat(tiles, sheet);
  WriteImageFile(path, sheet);
}

// every expression filmed into `out`: the pictures, the video, gallery.json, the contact sheet
int FilmGallery(const Scenario& scenario, const RunConfig& config, ClosedLoop& loop, const fs::path& out) {
  const int front = loop.world().camera_id("front");
  if (front < 0) throw InputError("models/mexi.xml", 0, "the model has no camera named 'front'");
  VideoRecorder video((out / "gallery.mp4").string(), {config.render.view_width_px, config.render.view_height_px},
                      config.tick_rate_hz);
  std::vector<cv::Mat> stills;
  nlohmann::json regions = nlohmann::json::array();
  cv::Mat view;
  const int ticks = static_cast<int>(std::lround(scenario.duration_s * config.tick_rate_hz));
  for (int k = 0; k < ticks; ++k) {
    loop.Tick(k);
    loop.renderer().RenderView(loop.world().data(), front, &view);
    const double t = k * loop.tick_s();
    const std::size_t i = std::min(std::size(kExpressions) - 1, static_cast<std::size_t>(t / kHold_s));
    video.Write(view);
    if (stills.size() == i && t - i * kHold_s >= kSettle_s) {
      stills.push_back(view.clone());
      const std::string file = fmt::format("{}.png", kExpressions[i].emotion);
      WriteImageFile((out / file).string(), view);
      const mjModel* m = loop.world().model();
      const mjData* d = loop.world().data();
      regions.push_back({{"emotion", kExpressions[i].emotion},
                         {"image", file},
                         {"mouth_px", RegionBox(m, d, front, view.size(), "mouth_", mjOBJ_BODY)},
                         {"brows_px", RegionBox(m, d, front, view.size(), "brow_", mjOBJ_GEOM)}});
    }
  }
  video.Close();
  // where the face's regions are: boxes [left, top, right, bottom] in pixels of each picture
  const nlohmann::json index = {{"view_px", {view.cols, view.rows}}, {"camera", "front"}, {"expressions", regions}};
  WriteWholeFile(out / "gallery.json", index.dump(2) + "\n");
  WriteContactSheet(stills, (out / "contact_sheet.png").string());
  return static_cast<int>(stills.size());
}

}  // namespace

int MakeGallery(RunConfig config, const std::string& out_dir) {
  config.speech = false;
  const Scenario scenario = GalleryScenario(LoadBehaviorSystemConfig(config.behavior_config));
  // staged and swapped in whole, and only when every picture is there: a gallery that fails
  // half-way leaves the one before it
  OutputFolder folder(out_dir, GalleryOutputNames(), Unfinished::kDiscard);
  ClosedLoop loop(scenario, config, ServoBusOptions{}, ProjectRoot() + "/models/mexi.xml", ProjectRoot() + "/data",
                  folder.staging().string());
  folder.Open();
  int expressions = 0;
  try {
    expressions = FilmGallery(scenario, config, loop, folder.staging());
  } catch (const WriteError& e) {
    throw WriteError(e.code().value(), folder.InFinalTerms(e.what()));  // the file it would have been
  }
  folder.Commit();
  return expressions;
}

}  // namespace mexi
