// mexi perceive IMAGE_OR_VIDEO [--out DIR]: the perception pipeline on a photograph, a video
// file or a camera device (what hardware mode sees); writes the annotated input and
// percepts.json (one entry per frame).

#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands/command.h"
#include "evaluation/perceive_media.h"
#include "perception/faces/face_finder_registry.h"

namespace mexi::cli {

namespace {
struct PerceiveArgs {
  PerceiveSpec spec;
  std::string config;
  std::string detector;  // empty: the config's camera_detector (ratio_template with --verify)
  bool verify = false;   // the face verifier on, where the config has none
};

int Perceive(const PerceiveArgs& a) {
  const std::size_t frames = PerceiveMedia(a.spec, RealImageConfig(a.config, a.detector, a.verify));
  std::printf("%zu frame(s); percepts.json and the annotated input in %s\n", frames, a.spec.out_dir.c_str());
  return kExitOk;
}
}  // namespace

Command AddPerceiveCommand(CLI::App& mexi) {
  auto args = std::make_shared<PerceiveArgs>();
  args->spec.out_dir = "out/perceive";
  auto* c = mexi.add_subcommand("perceive", "run the perception pipeline on a photograph, a video or a camera");
  c->add_option("input", args->spec.input, "image file, video file, camera device path or index")->required();
  c->add_option("--out", args->spec.out_dir, "output folder (default out/perceive)");
  c->add_flag("--debug", args->spec.debug,
              "overlays show the colour regions and every face candidate too; percepts.json lists the candidates");
  c->add_option("--config", args->config, "perception config (default config/perception.yaml)");
  c->add_option("--detector", args->detector,
                "the face detector: skin_hog, skin_haar, ratio_template (the paper's, as in every scenario) or "
                "blazeface (default: the config's camera_detector, skin_hog as shipped)")
      ->check(CLI::IsMember(FaceFinderNames()));
  c->add_flag("--verify", args->verify,
              "the ratio template's faces need the face verifier's word too (config/face_verifier.yaml): fewer "
              "false faces on photographs; implies --detector ratio_template unless another is named");
  c->add_option("--fovy", args->spec.fovy_deg, "the camera's vertical field of view in degrees (for distances)")
      ->check(CLI::Range(5.0, 170.0));
  c->add_option("--max-frames", args->spec.max_frames, "stop after this many frames (0 = all)")
      ->check(CLI::Range(0, 100000000));
  return {c, [args] { return Perceive(*args); }};
}

}  // namespace mexi::cli
