// mexi gallery [--out DIR]: each expression (neutral, joy, sadness, anger, disgust) as the
// expression behaviours pose it (config/behavior.yaml), played through the firmware and the
// servos at their real speed and filmed from the front: DIR/<emotion>.png, a contact sheet
// like the paper's Figure 1, and gallery.mp4 walking through them; gallery.json says where the
// mouth and the brows are in each picture (for tests and for anyone cropping them).

#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands/command.h"
#include "rig/run_config.h"
#include "run/gallery.h"

namespace mexi::cli {

namespace {
struct GalleryArgs {
  std::string out_dir = "out/gallery", config;
};

int Gallery(const GalleryArgs& a) {
  const RunConfig config = a.config.empty() ? DefaultRunConfig() : LoadRunConfig(a.config);
  const int expressions = MakeGallery(config, a.out_dir);
  std::printf("gallery: %d expressions, contact_sheet.png and gallery.mp4 in %s\n", expressions, a.out_dir.c_str());
  return kExitOk;
}
}  // namespace

Command AddGalleryCommand(CLI::App& mexi) {
  auto args = std::make_shared<GalleryArgs>();
  auto* c = mexi.add_subcommand("gallery", "render each expression from the front, a contact sheet and a video");
  c->add_option("--out", args->out_dir, "output folder (default out/gallery)");
  c->add_option("--config", args->config, "run settings (YAML)");
  return {c, [args] { return Gallery(*args); }};
}

}  // namespace mexi::cli
