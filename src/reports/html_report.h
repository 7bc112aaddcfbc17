#pragma once
// The HTML report: one static page, no script, no framework, nothing fetched from the network, so
// that it opens from the file system as a CI artifact (docs/outputs.md). `mexi run` writes
// DIR/report.html for its run; `mexi batch` writes DIR/index.html with a table of every run
// (failures first, each linked to its section) and each run's plot, video, expectations and checks.

#include <filesystem>
#include <string>
#include <vector>

#include "reports/run_report.h"

namespace mexi {

/// The page of one run, to be written into the run's own folder.
std::string RunHtml(const RunReport& report);

/// The page of a batch, to be written into `dir`, the folder that holds the runs' folders.
std::string BatchHtml(const std::vector<RunReport>& reports, const std::filesystem::path& dir, double wall_s);

}  // namespace mexi
