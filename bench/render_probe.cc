// mexi_render_probe: where the eyes' render time goes. Re-creates OffscreenRenderer::RenderEyes
// step by step on a scenario's scene (the actors at their pose at --t, facing the head) with one
// knob per cost: culling, the floor grid, texture filtering, lights, walls, floor, tessellation,
// one eye or two, one read-back or two, a glFlush between the eyes, glFinish to split the CPU
// submission (MuJoCo + Mesa's vertex work, this thread) from the rasterisation (llvmpipe's
// threads). The defaults are the renderer's defaults. Prints one line of milliseconds per
// frame: wall time per step and the process CPU time (every thread). docs/performance.md.
//
//   build-pt/bench/mexi_render_probe [--frames N] [--scenario F] [--t S] [--w W --h H] [--no-cull]
//     [--floor-grid M] [--trilinear] [--lights N] [--no-headlight] [--no-walls] [--no-floor]
//     [--no-floor-texture] [--slices N --stacks N (0 0: the model's)] [--one-eye] [--per-eye-read] [--flush]
//     [--finish] [--save PNG]

#include <dlfcn.h>
#include <mujoco/mujoco.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "sim/gl_context.h"
#include "sim/mujoco_world.h"
#include "sim/renderer.h"
#include "sim/scene_builder.h"

namespace {

using Clock = std::chrono::steady_clock;
double Ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }
double CpuMs() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return 1e3 * static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-3 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct Options {
  std::string scenario = std::string(MEXI_SOURCE_DIR) + "/scenarios/example_session.yaml";
  double t = 20;  // the example session's visitor stands in front of the head
  int frames = 300, w = 320, h = 240, lights = -1, slices = 14, stacks = 8;  // the eyes' tessellation
  double floor_grid = 0.5;
  bool cull = true, trilinear = false, headlight = true, walls = true, floor = true, floor_texture = true;
  bool one_eye = false, per_eye_read = false, flush = false, finish = false;
  std::string save;
};

int Usage(const char* what) {
  std::fprintf(stderr, "mexi_render_probe: %s (see the comment at the top of bench/render_probe.cc)\n", what);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace mexi;
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&]() -> const char* { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--frames")
      o.frames = std::atoi(next());
    else if (a == "--scenario")
      o.scenario = next();
    else if (a == "--t")
      o.t = std::atof(next());
    else if (a == "--w")
      o.w = std::atoi(next());
    else if (a == "--h")
      o.h = std::atoi(next());
    else if (a == "--no-cull")
      o.cull = false;
    else if (a == "--floor-grid")
      o.floor_grid = std::atof(next());
    else if (a == "--trilinear")
      o.trilinear = true;
    else if (a == "--lights")
      o.lights = std::atoi(next());
    else if (a == "--no-headlight")
      o.headlight = false;
    else if (a == "--no-walls")
      o.walls = false;
    else if (a == "--no-floor")
      o.floor = false;
    else if (a == "--no-floor-texture")
      o.floor_texture = false;
    else if (a == "--slices")
      o.slices = std::atoi(next());
    else if (a == "--stacks")
      o.stacks = std::atoi(next());
    else if (a == "--one-eye")
      o.one_eye = true;
    else if (a == "--per-eye-read")
      o.per_eye_read = true;
    else if (a == "--flush")
      o.flush = true;
    else if (a == "--finish")
      o.finish = true;
    else if (a == "--save")
      o.save = next();
    else
      return Usage(("unknown option " + a).c_str());
  }
  if (o.frames < 1 || o.w < 16 || o.h < 16) return Usage("bad --frames, --w or --h");

  // the scene as ClosedLoop builds it, the actors where the scenario has them at t
  const Scenario s = LoadScenario(o.scenario);
  const std::string out = (std::filesystem::temp_directory_path() / "mexi_render_probe").string();
  const BuiltScene built =
      BuildScene(s, {std::string(MEXI_SOURCE_DIR) + "/models/mexi.xml", std::string(MEXI_SOURCE_DIR) + "/data", out});
  MujocoWorld world(LoadModel(built.xml_path));
  for (std::size_t i = 0; i < s.actors.size(); ++i) {
    const Eigen::Vector3d p = PositionAt(s.actors[i], o.t);
    // as ClosedLoop places them: facing the head unless the path says otherwise
    world.SetMocapPose(world.MocapIndex(built.actors[i].body), p,
                       YawAt(s.actors[i], o.t).value_or(std::atan2(-p.y(), -p.x())));
  }
  world.Forward();
  mjModel* m = world.model();
  mjData* d = world.data();

  auto gl = MakeOsMesaContext();
  const auto gl_finish = reinterpret_cast<void (*)()>(FindGlFunction("glFinish"));
  const auto gl_flush = reinterpret_cast<void (*)()>(FindGlFunction("glFlush"));
  const auto gl_bind = reinterpret_cast<void (*)(unsigned, unsigned)>(FindGlFunction("glBindTexture"));
  const auto gl_tex_parameter = reinterpret_cast<void (*)(unsigned, unsigned, int)>(FindGlFunction("glTexParameteri"));
  if (!gl_finish || !gl_flush || !gl_bind || !gl_tex_parameter) return Usage("GL functions not found");

  m->vis.global.offwidth = std::max(2 * o.w, 640);
  m->vis.global.offheight = std::max(o.h, 480);
  m->vis.quality.offsamples = 0;
  if (o.slices > 0) m->vis.quality.numslices = o.slices;  // 0: the model's (28 x 16)
  if (o.stacks > 0) m->vis.quality.numstacks = o.stacks;
  if (!o.headlight) m->vis.headlight.active = 0;
  const int floor_id = mj_name2id(m, mjOBJ_GEOM, "floor");
  if (floor_id >= 0) {
    m->geom_size[3 * floor_id + 2] = std::max(m->geom_size[3 * floor_id + 2], static_cast<mjtNum>(o.floor_grid));
    if (!o.floor_texture && m->geom_matid[floor_id] >= 0) m->mat_texid[m->geom_matid[floor_id]] = -1;
  }
  std::set<int> hidden;
  if (!o.floor && floor_id >= 0) hidden.insert(floor_id);
  if (!o.walls) {
    for (const char* name : {"wall_back", "wall_left", "wall_right", "wall_behind", "ceiling"}) {
      if (const int id = mj_name2id(m, mjOBJ_GEOM, name); id >= 0) hidden.insert(id);
    }
  }

  mjvScene scn;
  mjrContext con;
  mjvOption opt;
  mjvCamera cam;
  mjv_defaultScene(&scn);
  mjv_defaultOption(&opt);
  mjv_defaultCamera(&cam);
  mjr_defaultContext(&con);
  mjv_makeScene(m, &scn, 2000);
  mjr_makeContext(m, &con, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &con);
  scn.flags[mjRND_SHADOW] = 0;
  scn.flags[mjRND_REFLECTION] = 0;
  cam.type = mjCAMERA_FIXED;
  if (!o.trilinear) {
    // as the renderer does: the planes' textures (the floor's) bilinear from the nearest mipmap
    for (int g = 0; g < m->ngeom; ++g) {
      const int material = m->geom_matid[g];
      if (m->geom_type[g] != mjGEOM_PLANE || material < 0 || m->mat_texid[material] < 0) continue;
      gl_bind(0x0DE1 /*GL_TEXTURE_2D*/, con.texture[m->mat_texid[material]]);
      gl_tex_parameter(0x0DE1, 0x2801 /*MIN_FILTER*/, 0x2701 /*LINEAR_MIPMAP_NEAREST*/);
    }
    gl_bind(0x0DE1, 0);
  }

  int geoms_drawn = 0;
  const auto render = [&](int camera_id, const mjrRect& viewport) {
    cam.fixedcamid = camera_id;
    mjv_updateScene(m, d, &opt, nullptr, &cam, mjCAT_ALL, &scn);
    if (!hidden.empty()) {
      int kept = 0;
      for (int g = 0; g < scn.ngeom; ++g) {
        if (scn.geoms[g].objtype == mjOBJ_GEOM && hidden.count(scn.geoms[g].objid)) continue;
        scn.geoms[kept++] = scn.geoms[g];
      }
      scn.ngeom = kept;
    }
    if (o.lights >= 0) scn.nlight = std::min(scn.nlight, o.lights);
    if (o.cull) CullGeomsOutsideView(m, &scn, viewport);
    geoms_drawn += scn.ngeom;
    mjr_render(viewport, &scn, &con);
  };

  const int w = o.w, h = o.h;
  std::vector<unsigned char> rgb(3 * 2 * w * h);
  double submit = 0, raster = 0, read = 0, cpu0 = 0;
  for (int f = -10; f < o.frames; ++f) {  // 10 frames to warm up (shader compiles)
    if (f == 0) {
      cpu0 = CpuMs();
      geoms_drawn = 0;
    }
    const auto c0 = Clock::now();
    render(world.eye_camera_id(0), {0, 0, w, h});
    if (o.flush) gl_flush();
    if (!o.one_eye) render(world.eye_camera_id(1), {w, 0, w, h});
    const auto c1 = Clock::now();
    if (o.finish) gl_finish();
    const auto c2 = Clock::now();
    if (o.per_eye_read) {
      mjr_readPixels(rgb.data(), nullptr, {0, 0, w, h}, &con);
      if (!o.one_eye) mjr_readPixels(rgb.data() + 3 * w * h, nullptr, {w, 0, w, h}, &con);
    } else {
      mjr_readPixels(rgb.data(), nullptr, {0, 0, o.one_eye ? w : 2 * w, h}, &con);
    }
    const auto c3 = Clock::now();
    if (f >= 0) {
      submit += Ms(c0, c1);
      raster += Ms(c1, c2);
      read += Ms(c2, c3);
    }
  }
  const double n = o.frames;
  const char* lp = std::getenv("LP_NUM_THREADS");
  double load[1] = {-1};
  getloadavg(load, 1);
  std::printf(
      "ms/frame: total %.3f  submit %.3f  finish %.3f  read %.3f  cpu %.3f  | geoms/eye %.1f  lights %d  "
      "LP_NUM_THREADS=%s  load %.2f\n",
      (submit + raster + read) / n, submit / n, raster / n, read / n, (CpuMs() - cpu0) / n,
      geoms_drawn / n / (o.one_eye ? 1 : 2), scn.nlight, lp ? lp : "(unset)", load[0]);
  if (!o.save.empty()) {
    cv::Mat img(h, 2 * w, CV_8UC3, rgb.data()), bgr;
    cv::flip(img, bgr, 0);
    cv::cvtColor(bgr, bgr, cv::COLOR_RGB2BGR);
    cv::imwrite(o.save, bgr);
  }
  mjr_freeContext(&con);
  mjv_freeScene(&scn);
  return 0;
}
