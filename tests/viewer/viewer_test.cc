// The live viewer under a private Xvfb: it draws the head and the eye images, its keys do what
// they say, and it quits on 'q'. The process never loads OSMesa, and MuJoCo off-screen
// rendering in the window's context (what OffscreenRenderer does with SharedGlContext) works
// around Show.

#include "viewer/viewer.h"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "loaded_libraries.h"
#include "sim/gl_context.h"
#include "sim/mujoco_world.h"
#include "xvfb.h"

namespace mexi {
namespace {

using testing::Loaded;

class ViewerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { xvfb_ = new testing::ScopedXvfb(); }
  static void TearDownTestSuite() {
    delete xvfb_;
    xvfb_ = nullptr;
  }
  void SetUp() override {
    if (!xvfb_->ok()) GTEST_SKIP() << "Xvfb is not installed or did not start";
    world_ = std::make_unique<MujocoWorld>(LoadModel(std::string(MEXI_SOURCE_DIR) + "/models/mexi.xml"));
    world_->Forward();
    left_ = cv::Mat(120, 160, CV_8UC3, cv::Scalar(0, 0, 255));   // red (BGR)
    right_ = cv::Mat(120, 160, CV_8UC3, cv::Scalar(0, 255, 0));  // green
  }
  static testing::ScopedXvfb* xvfb_;
  std::unique_ptr<MujocoWorld> world_;
  cv::Mat left_, right_;
};
testing::ScopedXvfb* ViewerTest::xvfb_ = nullptr;

TEST_F(ViewerTest, DrawsTheHeadAndTheEyesAndQuitsOnQ) {
  ViewerOptions options;
  options.width_px = 640;
  options.height_px = 480;
  options.camera = "front";
  Viewer dut(world_->model(), options);
  EXPECT_EQ(dut.camera_id(), mj_name2id(world_->model(), mjOBJ_CAMERA, "front"));
  for (int i = 0; i < 3; ++i) {
    world_->Step(20);
    if (i == 2) dut.CaptureNextFrame();
    ASSERT_TRUE(dut.Show(world_->data(), left_, right_, {"joy 0.80", "sadness 0.00", "communication -0.20"}));
  }
  const cv::Mat& frame = dut.last_frame();
  ASSERT_EQ(frame.size(), cv::Size(640, 480));
  if (const char* path = std::getenv("MEXI_VIEWER_SNAPSHOT")) cv::imwrite(path, frame);
  // the eye images sit in the top corners
  const cv::Vec3b tl = frame.at<cv::Vec3b>(10, 10), tr = frame.at<cv::Vec3b>(10, 630);
  EXPECT_GT(tl[2], 200);
  EXPECT_LT(tl[1], 60);
  EXPECT_GT(tr[1], 200);
  EXPECT_LT(tr[2], 60);
  // the head fills the middle: varied colours there, unlike a blank or uniform image
  cv::Mat grey;
  cv::cvtColor(frame(cv::Rect(200, 140, 240, 200)), grey, cv::COLOR_BGR2GRAY);
  cv::Scalar mean, stddev;
  cv::meanStdDev(grey, mean, stddev);
  EXPECT_GT(stddev[0], 15.0) << "mean " << mean[0];
  EXPECT_GT(mean[0], 10.0);
  EXPECT_LT(mean[0], 245.0);

  dut.HandleKey(GLFW_KEY_Q);
  EXPECT_TRUE(dut.controls().quit);
  EXPECT_FALSE(dut.Show(world_->data(), left_, right_, {}));
  EXPECT_FALSE(Loaded("libOSMesa")) << "a viewer process must not load OSMesa";
  EXPECT_EQ(ClaimedGlPlatform(), GlPlatform::kGlx);
}

TEST_F(ViewerTest, KeysPauseStepChangeSpeedCameraAndOverlays) {
  ViewerOptions options;
  options.width_px = 320;
  options.height_px = 240;
  options.camera = "";
  Viewer dut(world_->model(), options);
  EXPECT_EQ(dut.camera_id(), -1) << "free camera";
  EXPECT_FALSE(dut.controls().paused);
  dut.HandleKey(GLFW_KEY_PERIOD);
  EXPECT_FALSE(dut.ConsumeStepRequest()) << "stepping only while paused";
  dut.HandleKey(GLFW_KEY_SPACE);
  EXPECT_TRUE(dut.controls().paused);
  dut.HandleKey(GLFW_KEY_S);
  EXPECT_TRUE(dut.controls().step_requested);
  EXPECT_TRUE(dut.ConsumeStepRequest());
  EXPECT_FALSE(dut.ConsumeStepRequest()) << "one step per key";
  dut.HandleKey(GLFW_KEY_SPACE);
  EXPECT_FALSE(dut.controls().paused);

  for (int i = 0; i < 6; ++i) dut.HandleKey(GLFW_KEY_MINUS);
  EXPECT_DOUBLE_EQ(dut.controls().speed, 0.125);
  for (int i = 0; i < 8; ++i) dut.HandleKey(GLFW_KEY_EQUAL);
  EXPECT_DOUBLE_EQ(dut.controls().speed, 4.0);
  dut.HandleKey(GLFW_KEY_KP_SUBTRACT);
  EXPECT_DOUBLE_EQ(dut.controls().speed, 2.0);

  const int ncam = world_->model()->ncam;
  ASSERT_GE(ncam, 2);
  for (int i = 0; i < ncam; ++i) {
    dut.HandleKey(GLFW_KEY_C);
    EXPECT_EQ(dut.camera_id(), i);
  }
  dut.HandleKey(GLFW_KEY_C);
  EXPECT_EQ(dut.camera_id(), -1) << "back to the free camera";

  dut.HandleKey(GLFW_KEY_O);
  EXPECT_FALSE(dut.controls().overlays);
  dut.CaptureNextFrame();
  ASSERT_TRUE(dut.Show(world_->data(), left_, right_, {"joy 1.00"}));
  const cv::Vec3b tl = dut.last_frame().at<cv::Vec3b>(5, 5);
  EXPECT_FALSE(tl[2] > 200 && tl[1] < 60) << "overlays off: no eye image in the corner";
  dut.HandleKey(GLFW_KEY_ESCAPE);
  EXPECT_TRUE(dut.ShouldClose());
}

// MuJoCo off-screen rendering of an eye camera in the viewer's context, as OffscreenRenderer
// would do with SharedGlContext(): the same image before and after Show, because Show restores
// the framebuffer bindings it changed
TEST_F(ViewerTest, OffscreenRenderingSharesTheWindowContext) {
  ViewerOptions options;
  options.width_px = 320;
  options.height_px = 240;
  Viewer dut(world_->model(), options);
  std::unique_ptr<GlContext> shared = dut.SharedGlContext();
  EXPECT_EQ(shared->platform(), GlPlatform::kGlx);
  shared->MakeCurrent();
  EXPECT_NE(CurrentGlRenderer().find("OpenGL"), std::string::npos);
  EXPECT_THROW(MakeOsMesaContext(), std::runtime_error) << "OSMesa would break glad's GLX functions";

  mjModel* m = world_->model();
  m->vis.global.offwidth = 160;
  m->vis.global.offheight = 120;
  mjvScene scene;
  mjrContext con;
  mjvOption opt;
  mjvCamera cam;
  mjv_defaultScene(&scene);
  mjr_defaultContext(&con);
  mjv_defaultOption(&opt);
  mjv_defaultCamera(&cam);
  mjv_makeScene(m, &scene, 2000);
  mjr_makeContext(m, &con, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &con);
  ASSERT_EQ(con.currentBuffer, mjFB_OFFSCREEN);
  cam.type = mjCAMERA_FIXED;
  cam.fixedcamid = mj_name2id(m, mjOBJ_CAMERA, "front");
  const mjrRect rect{0, 0, 160, 120};
  auto render = [&] {
    cv::Mat rgb(120, 160, CV_8UC3);
    mjv_updateScene(m, world_->data(), &opt, nullptr, &cam, mjCAT_ALL, &scene);
    mjr_render(rect, &scene, &con);
    mjr_readPixels(rgb.data, nullptr, rect, &con);
    return rgb;
  };
  const cv::Mat before = render();
  ASSERT_TRUE(dut.Show(world_->data(), left_, right_, {"panel"}));
  shared->MakeCurrent();
  const cv::Mat after = render();
  cv::Scalar mean, stddev;
  cv::meanStdDev(before, mean, stddev);
  EXPECT_GT(stddev[0], 15.0) << "the head is in the off-screen image";
  EXPECT_EQ(cv::norm(before, after, cv::NORM_INF), 0.0) << "Show disturbed the off-screen buffer";
  mjr_freeContext(&con);
  mjv_freeScene(&scene);
}

TEST(ViewerNoDisplayTest, ThrowsAClearErrorWithoutDisplay) {
  const char* old = std::getenv("DISPLAY");
  const std::string saved = old ? old : "";
  unsetenv("DISPLAY");
  auto world = std::make_unique<MujocoWorld>(LoadModel(std::string(MEXI_SOURCE_DIR) + "/models/mexi.xml"));
  try {
    Viewer v(world->model());
    FAIL() << "opened a viewer without a display";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("DISPLAY"), std::string::npos) << e.what();
  }
  if (!saved.empty()) setenv("DISPLAY", saved.c_str(), 1);
}

}  // namespace
}  // namespace mexi
