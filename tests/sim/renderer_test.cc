// Off-screen rendering: the eyes see the scene where the ground truth says, the cameras move
// with the eyes, and the eyebrow LEDs change the rendered image.

#include "sim/renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <vector>
#include <opencv2/imgproc.hpp>

#include "sim/ground_truth.h"
#include "sim_fixture.h"

namespace mexi {
namespace {

using testing::SceneFixture;

constexpr char kFaceAhead[] = R"(
duration: 1
actors:
  - {name: visitor, type: face, texture: "drawn:alice", path: [{t: 0, pos: [0.8, 0.05, 0.5]}]}
)";

constexpr char kBallAhead[] = R"(
duration: 1
actors:
  - {name: ball, type: ball, color: [0.1, 0.3, 0.9], path: [{t: 0, pos: [0.8, 0.04, 0.46]}]}
)";

CameraModel EyeCamera(const MujocoWorld& w, const RenderSettings& r) {
  return {r.eye_width_px, r.eye_height_px, w.model()->cam_fovy[w.eye_camera_id(0)] * std::numbers::pi / 180.0};
}

// bounding box of the pixels that differ between two renders
cv::Rect Difference(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat diff, grey, mask;
  cv::absdiff(a, b, diff);
  cv::cvtColor(diff, grey, cv::COLOR_BGR2GRAY);
  cv::threshold(grey, mask, 25, 255, cv::THRESH_BINARY);
  return cv::boundingRect(mask);
}

TEST(RendererTest, EyeImagesAreUprightBgrOfTheConfiguredSize) {
  SceneFixture f(kBallAhead, "render_size");
  RenderSettings settings;
  settings.eye_width_px = 160;
  settings.eye_height_px = 120;
  OffscreenRenderer renderer(f.world->model(), settings);
  cv::Mat left, right;
  renderer.RenderEyes(f.world->data(), f.world->eye_camera_id(0), f.world->eye_camera_id(1), &left, &right);
  ASSERT_EQ(left.size(), cv::Size(160, 120));
  ASSERT_EQ(right.size(), cv::Size(160, 120));
  EXPECT_EQ(left.type(), CV_8UC3);
  // upright: the floor (dark checker) is at the bottom, the wall (light) above it
  const double top = cv::mean(left.rowRange(20, 40))[1], bottom = cv::mean(left.rowRange(100, 120))[1];
  EXPECT_GT(top, bottom + 20) << "the image seems upside down";
  // BGR: the blue ball is blue in channel 0
  const cv::Vec3b centre = left.at<cv::Vec3b>(static_cast<int>(60), static_cast<int>(80));
  EXPECT_GT(centre[0], centre[2] + 60) << "centre pixel " << centre;
  EXPECT_NE(renderer.gl_renderer().find("OpenGL"), std::string::npos);
}

TEST(RendererTest, FaceAppearsWhereTheGroundTruthSays) {
  SceneFixture f(kFaceAhead, "render_face");
  RenderSettings settings;
  OffscreenRenderer renderer(f.world->model(), settings);
  std::vector<ActorTruth> truth;
  ComputeGroundTruth(*f.world, f.scene.actors, EyeCamera(*f.world, settings), &truth);
  ASSERT_EQ(truth.size(), 1u);
  cv::Mat left, right;
  renderer.RenderEyes(f.world->data(), f.world->eye_camera_id(0), f.world->eye_camera_id(1), &left, &right);
  const cv::Mat with_left = left.clone(), with_right = right.clone();
  // the same view without the visitor: it steps away under the floor
  f.world->SetMocapPose(f.world->MocapIndex("actor_visitor"), {0.8, 0.05, -5.0}, 0.0);
  f.world->Forward();
  renderer.RenderEyes(f.world->data(), f.world->eye_camera_id(0), f.world->eye_camera_id(1), &left, &right);
  for (int eye = 0; eye < 2; ++eye) {
    const EyeTruth& t = truth[0].eye[eye];
    ASSERT_TRUE(t.visible);
    // what changed in the image above the board's lower edge (the body below is wider)
    const cv::Rect rows(0, 0, left.cols, static_cast<int>(t.box_y1_px) - 2);
    const cv::Rect seen = Difference((eye == 0 ? with_left : with_right)(rows), (eye == 0 ? left : right)(rows));
    EXPECT_NEAR(seen.x, t.box_x0_px, 3.0) << "eye " << eye << " seen " << seen << " truth " << t.box_x0_px << ","
                                          << t.box_y0_px << " " << t.box_x1_px << "," << t.box_y1_px;
    EXPECT_NEAR(seen.x + seen.width, t.box_x1_px, 3.0) << "eye " << eye;
    EXPECT_NEAR(seen.y, t.box_y0_px, 3.0) << "eye " << eye;
    EXPECT_NEAR(0.5 * (t.box_x0_px + t.box_x1_px), t.u_px, 1.0);
  }
  // 0.15 m at about 0.7 m: f * w / z pixels across
  EXPECT_NEAR(truth[0].eye[0].box_x1_px - truth[0].eye[0].box_x0_px,
              EyeCamera(*f.world, settings).focal_px() * kFaceWidth_m / truth[0].distance_m, 3.0);
  // the left eye sits at +y: an actor straight ahead of the head is right of its centre
  EXPECT_GT(truth[0].eye[0].u_px, truth[0].eye[1].u_px);
}

// centre of the blue pixels in an image
cv::Point2d BlueCentroid(const cv::Mat& bgr) {
  cv::Mat mask;
  cv::inRange(bgr, cv::Scalar(150, 0, 0), cv::Scalar(255, 140, 100), mask);
  const cv::Moments mo = cv::moments(mask, true);
  return mo.m00 > 0 ? cv::Point2d(mo.m10 / mo.m00, mo.m01 / mo.m00) : cv::Point2d(-1, -1);
}

TEST(RendererTest, CameraTurnsWithTheEye) {
  SceneFixture f(kBallAhead, "render_pan");
  RenderSettings settings;
  OffscreenRenderer renderer(f.world->model(), settings);
  const CameraModel camera = EyeCamera(*f.world, settings);
  cv::Mat left, right;
  renderer.RenderEyes(f.world->data(), f.world->eye_camera_id(0), f.world->eye_camera_id(1), &left, &right);
  const cv::Point2d before = BlueCentroid(left);
  ASSERT_GT(before.x, 0);
  std::vector<ActorTruth> truth_before, truth_after;
  ComputeGroundTruth(*f.world, f.scene.actors, camera, &truth_before);

  // the left eye turns left (+pan): what was ahead moves to the right of its image
  f.world->SetServoTarget(Index(Servo::kEyeLeftPan), 0.3);
  f.world->Step(500);
  ASSERT_NEAR(f.world->ServoPosition(Index(Servo::kEyeLeftPan)), 0.3, 0.02);
  renderer.RenderEyes(f.world->data(), f.world->eye_camera_id(0), f.world->eye_camera_id(1), &left, &right);
  const cv::Point2d after = BlueCentroid(left);
  ComputeGroundTruth(*f.world, f.scene.actors, camera, &truth_after);
  EXPECT_GT(after.x - before.x, 40.0) << "about f * tan(0.3) = 64 px";
  EXPECT_NEAR(after.x, truth_after[0].eye[0].u_px, 3.0);
  EXPECT_NEAR(before.x, truth_before[0].eye[0].u_px, 3.0);
  // the right eye did not move
  EXPECT_NEAR(truth_after[0].eye[1].u_px, truth_before[0].eye[1].u_px, 1.0);
}

TEST(RendererTest, LedLevelsChangeTheRenderedBrows) {
  SceneFixture f("duration: 1\n", "render_led");
  RenderSettings settings;
  OffscreenRenderer renderer(f.world->model(), settings);
  const int front = f.world->camera_id("front");
  ASSERT_GE(front, 0);
  cv::Mat dark;
  renderer.RenderView(f.world->data(), front, &dark);
  const cv::Mat off = dark.clone();
  // pixels that change against the all-off image
  const auto changed = [&](const LedLevels& levels) {
    f.world->SetLedLevels(levels);
    cv::Mat view;
    renderer.RenderView(f.world->data(), front, &view);
    return Difference(view, off);
  };
  EXPECT_EQ(changed(LedLevels{}).area(), 0) << "rendering is repeatable";
  LedLevels left_on{};
  for (std::size_t i = 0; i < kBrowBlocks; ++i) left_on[i] = 255;
  const cv::Rect left = changed(left_on);
  LedLevels all_on;
  all_on.fill(255);
  const cv::Rect both = changed(all_on);
  EXPECT_GT(left.area(), 100);
  EXPECT_GT(both.width, left.width + 20) << "the other brow lights too";
  // the front camera looks at the head: the head's left brow is on the image's right half
  EXPECT_GT(left.x, off.cols / 2 - 40);
  EXPECT_LT(both.y, off.rows / 2) << "the brows are in the upper half of the face view";
}

// both eyes and the outside view, in three poses of the eyes
std::vector<cv::Mat> RenderPoses(testing::SceneFixture& f, const RenderSettings& settings, int* geoms_drawn) {
  OffscreenRenderer renderer(f.world->model(), settings);
  std::vector<cv::Mat> images;
  *geoms_drawn = 0;
  for (const double pan : {0.0, 0.45, -0.45}) {
    f.world->SetServoTarget(Index(Servo::kEyeLeftPan), pan);
    f.world->SetServoTarget(Index(Servo::kEyeRightPan), -pan);
    f.world->Step(400);
    cv::Mat left, right, view;
    renderer.RenderEyes(f.world->data(), f.world->eye_camera_id(0), f.world->eye_camera_id(1), &left, &right);
    *geoms_drawn += renderer.geoms_drawn();
    images.push_back(left.clone());
    images.push_back(right.clone());
    renderer.RenderView(f.world->data(), f.world->camera_id("three_quarter"), &view);
    images.push_back(view.clone());
  }
  return images;
}

constexpr char kCrowd[] = R"(
duration: 1
actors:
  - {name: visitor, type: face, texture: "drawn:alice", path: [{t: 0, pos: [0.9, 0.0, 0.5]}]}
  - {name: edge, type: face, texture: "drawn:bob", path: [{t: 0, pos: [0.7, 0.42, 0.5]}]}
  - {name: tux, type: tux, path: [{t: 0, pos: [1.6, -0.6, 0.42]}]}
  - {name: toy, type: toy, path: [{t: 0, pos: [0.5, -0.3, 0.3]}]}
  - {name: aside, type: ball, path: [{t: 0, pos: [0.2, 1.2, 0.46]}]}
  - {name: behind, type: ball, path: [{t: 0, pos: [-1.0, 0.0, 0.46]}]}
)";

TEST(RendererTest, FrustumCullingLeavesEveryPixelAsItWas) {
  RenderSettings culled, all;
  all.frustum_culling = false;
  int drawn_culled = 0, drawn_all = 0;
  std::vector<cv::Mat> a, b;
  {
    testing::SceneFixture f(kCrowd, "render_cull_on");
    a = RenderPoses(f, culled, &drawn_culled);
  }
  {
    testing::SceneFixture f(kCrowd, "render_cull_off");
    b = RenderPoses(f, all, &drawn_all);
  }
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    cv::Mat diff;
    cv::absdiff(a[i], b[i], diff);
    EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0) << "image " << i << " (eye, eye, view per pose)";
  }
  // the eyes see few of the head's own geoms: most are not drawn
  EXPECT_LT(drawn_culled, drawn_all / 2) << drawn_culled << " of " << drawn_all;
}

// the same scene and poses rendered with the defaults and with `other`
struct Comparison {
  double max_diff = 0, mean_diff = 0;  // over all images, per channel value
};
Comparison CompareWithDefaults(const RenderSettings& other, const std::string& tag) {
  int drawn = 0;
  std::vector<cv::Mat> a, b;
  {
    testing::SceneFixture f(kCrowd, tag + "_defaults");
    a = RenderPoses(f, RenderSettings{}, &drawn);
  }
  {
    testing::SceneFixture f(kCrowd, tag + "_other");
    b = RenderPoses(f, other, &drawn);
  }
  Comparison c;
  for (std::size_t i = 0; i < a.size(); ++i) {
    cv::Mat diff;
    cv::absdiff(a[i], b[i], diff);
    double max_diff = 0;
    cv::minMaxLoc(diff.reshape(1), nullptr, &max_diff);
    c.max_diff = std::max(c.max_diff, max_diff);
    const cv::Scalar m = cv::mean(diff);
    c.mean_diff += (m[0] + m[1] + m[2]) / 3.0 / static_cast<double>(a.size());
  }
  return c;
}

TEST(RendererTest, CoarserFloorGridKeepsTheLook) {
  RenderSettings model_grid;
  model_grid.plane_grid_m = 0;
  const Comparison c = CompareWithDefaults(model_grid, "render_grid");
  // only the floor's lighting gradient changes, interpolated over coarser quads
  EXPECT_GT(c.max_diff, 0) << "the setting has no effect";
  EXPECT_LE(c.max_diff, 12);
  EXPECT_LT(c.mean_diff, 1.0);
}

TEST(RendererTest, BilinearFloorKeepsTheLook) {
  RenderSettings trilinear;
  trilinear.plane_textures_trilinear = true;
  const Comparison c = CompareWithDefaults(trilinear, "render_filter");
  // edges of the floor's far checkers, nothing else
  EXPECT_GT(c.max_diff, 0) << "the setting has no effect";
  EXPECT_LT(c.mean_diff, 0.2);
}

TEST(RendererTest, CoarserEyeTessellationKeepsTheLookAndTheViewKeepsTheModels) {
  RenderSettings model_tessellation;
  model_tessellation.eye_geom_slices = 0;
  model_tessellation.eye_geom_stacks = 0;
  int drawn = 0;
  std::vector<cv::Mat> a, b;
  {
    testing::SceneFixture f(kCrowd, "render_tess_defaults");
    a = RenderPoses(f, RenderSettings{}, &drawn);
  }
  {
    testing::SceneFixture f(kCrowd, "render_tess_model");
    b = RenderPoses(f, model_tessellation, &drawn);
  }
  double eyes_max = 0, eyes_mean = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    cv::Mat diff;
    cv::absdiff(a[i], b[i], diff);
    if (i % 3 == 2) {
      EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0) << "the outside view (image " << i << ") keeps the model's";
      continue;
    }
    double max_diff = 0;
    cv::minMaxLoc(diff.reshape(1), nullptr, &max_diff);
    eyes_max = std::max(eyes_max, max_diff);
    const cv::Scalar m = cv::mean(diff);
    eyes_mean = std::max(eyes_mean, (m[0] + m[1] + m[2]) / 3.0);
  }
  EXPECT_GT(eyes_max, 0) << "the setting has no effect";
  EXPECT_LT(eyes_mean, 0.2) << "only the rims and shading of round geoms change";
}

TEST(RendererTest, UploadingATextureKeepsItsFilter) {
  testing::SceneFixture f(kFaceAhead, "render_upload");
  OffscreenRenderer renderer(f.world->model(), RenderSettings{});
  cv::Mat left, right;
  renderer.RenderEyes(f.world->data(), f.world->eye_camera_id(0), f.world->eye_camera_id(1), &left, &right);
  const cv::Mat before = left.clone();
  // the same pixels uploaded again (as a changed texture would be): MuJoCo resets the filter
  const int tex = mj_name2id(f.world->model(), mjOBJ_TEXTURE, "floor");
  ASSERT_GE(tex, 0);
  renderer.UploadTexture(tex);
  renderer.RenderEyes(f.world->data(), f.world->eye_camera_id(0), f.world->eye_camera_id(1), &left, &right);
  cv::Mat diff;
  cv::absdiff(before, left, diff);
  EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0);
}

TEST(RendererTest, TheModelsDrawingFieldsArePutBackAfterEachContextBuild) {
  // the builds change the buffer size, the planes' grid and the textures' sizes for MuJoCo
  testing::SceneFixture f(kFaceAhead, "render_fields");
  const mjModel* m = f.world->model();
  const std::vector<int> width(m->tex_width, m->tex_width + m->ntex), height(m->tex_height, m->tex_height + m->ntex);
  const std::vector<mjtNum> size(m->geom_size, m->geom_size + 3 * m->ngeom);
  const int offwidth = m->vis.global.offwidth, shadowsize = m->vis.quality.shadowsize;
  OffscreenRenderer renderer(f.world->model(), RenderSettings{});
  cv::Mat view;
  renderer.RenderView(f.world->data(), f.world->eye_camera_id(0), &view);  // the view's context
  renderer.UploadTexture(mj_name2id(m, mjOBJ_TEXTURE, "floor"));
  EXPECT_EQ(std::vector<int>(m->tex_width, m->tex_width + m->ntex), width);
  EXPECT_EQ(std::vector<int>(m->tex_height, m->tex_height + m->ntex), height);
  EXPECT_EQ(std::vector<mjtNum>(m->geom_size, m->geom_size + 3 * m->ngeom), size);
  EXPECT_EQ(m->vis.global.offwidth, offwidth);
  EXPECT_EQ(m->vis.quality.shadowsize, shadowsize);
  EXPECT_GT(*std::min_element(width.begin(), width.end()), 1) << "the textures' own sizes";
}

TEST(RendererTest, TwoRenderersInOneProcessEachDrawTheirOwnScene) {
  // mexi bench keeps a loop (and a renderer, each with its own GL context) per pass. The two
  // scenes differ only in the face's texture, which lives in each context under the same name
  SceneFixture alice(kFaceAhead, "render_two_alice");
  std::string bob_yaml = kFaceAhead;
  bob_yaml.replace(bob_yaml.find("drawn:alice"), 11, "drawn:bob");
  SceneFixture bob(bob_yaml, "render_two_bob");
  const auto eyes = [](OffscreenRenderer& r, SceneFixture& f) {
    cv::Mat left, right;
    r.RenderEyes(f.world->data(), f.world->eye_camera_id(0), f.world->eye_camera_id(1), &left, &right);
    return left.clone();
  };
  cv::Mat alice_alone;
  {
    OffscreenRenderer a(alice.world->model(), RenderSettings{});
    alice_alone = eyes(a, alice);
  }
  OffscreenRenderer a(alice.world->model(), RenderSettings{});
  OffscreenRenderer b(bob.world->model(), RenderSettings{});  // its context is current now
  const cv::Mat alice_then = eyes(a, alice);
  const cv::Mat bob_then = eyes(b, bob);
  const cv::Mat alice_again = eyes(a, alice);
  const auto differing = [](const cv::Mat& x, const cv::Mat& y) {
    cv::Mat diff;
    cv::absdiff(x, y, diff);
    return cv::countNonZero(diff.reshape(1));
  };
  EXPECT_EQ(differing(alice_alone, alice_then), 0) << "drawn in the other renderer's context";
  EXPECT_EQ(differing(alice_alone, alice_again), 0);
  EXPECT_GT(differing(alice_alone, bob_then), 100) << "the two faces differ";
}

TEST(GroundTruthTest, AnActorBehindAnotherIsNotVisible) {
  SceneFixture f(R"(
duration: 1
actors:
  - {name: tux, type: tux, path: [{t: 0, pos: [1.0, 0.0, 0.42]}]}
  - {name: ball, type: ball, path: [{t: 0, pos: [2.5, 0.0, 0.46]}]}
  - {name: aside, type: ball, path: [{t: 0, pos: [2.5, 1.0, 0.46]}]}
  - {name: behind_head, type: ball, path: [{t: 0, pos: [-1.0, 0.0, 0.46]}]}
)",
                 "truth_occlusion");
  std::vector<ActorTruth> truth;
  ComputeGroundTruth(*f.world, f.scene.actors, CameraModel{}, &truth);
  EXPECT_TRUE(truth[0].visible());
  EXPECT_FALSE(truth[1].visible()) << "hidden behind Tux";
  EXPECT_TRUE(truth[2].visible());
  EXPECT_FALSE(truth[3].visible()) << "behind the head";
  EXPECT_NEAR(truth[2].azimuth_rad, std::atan2(1.0, 2.5 - f.world->HeadCentre().x()), 0.01);
  EXPECT_NEAR(truth[0].distance_m, 1.0 - f.world->HeadCentre().x(), 0.05);
}

}  // namespace
}  // namespace mexi
