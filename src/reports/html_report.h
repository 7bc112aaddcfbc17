#pragma once
// The HTML reports (docs/report.md): one page each, with everything it needs inline (the trace in
// a compact form, uPlot, the explorer's script), nothing fetched from the network, so that it
// opens from the file system and from a copied folder as a CI artifact. `mexi run` writes
// DIR/report.html for its run: the trace explorer with the video in step, the expectations and
// checks. `mexi batch` writes DIR/index.html: a table of every run (failures first, each linked
// to its section), one signal of every run on one axis, and each run's plot, video, expectations
// and checks.

#include <filesystem>
#include <string>
#include <vector>

#include "reports/run_report.h"

namespace mexi {

/// The page of one run, to be written into the run's own folder; it reads trace.csv from there
/// (without one: the static page, state.png and no script).
std::string RunHtml(const RunReport& report);

/// The page of a batch, to be written into `dir`, the folder that holds the runs' folders; it reads
/// every run's trace.csv (float32 in the page).
std::string BatchHtml(const std::vector<RunReport>& reports, const std::filesystem::path& dir, double wall_s);

}  // namespace mexi
