#pragma once
// `mexi gallery`: each expression (neutral, joy, sadness, anger, disgust) as the
// expression behaviours pose it (config/behavior.yaml), played through the firmware and the
// servos at their real speed and filmed from the front: <out>/<emotion>.png, a contact sheet
// like the paper's Figure 1, and gallery.mp4 walking through them; gallery.json says where the
// mouth and the brows are in each picture (for tests and for anyone cropping them).

#include <string>

#include "rig/run_config.h"

namespace mexi {

/// Poses every expression in turn and writes the pictures, the contact sheet, gallery.mp4 and
/// gallery.json into `out_dir` (made if missing); returns how many expressions were filmed.
/// `config.speech` is ignored: the gallery is silent. @throws InputError on bad input.
int MakeGallery(RunConfig config, const std::string& out_dir);

}  // namespace mexi
