#pragma once
// The reports of runs as report.html, index.html and the JUnit file show them (reports/), made
// from what a run or a batch's children gave back and left in their folders.

#include <filesystem>
#include <string>
#include <vector>

#include "reports/run_report.h"
#include "run/batch.h"
#include "run/run_result.h"

namespace mexi {

/// Writes report.html into `folder` (the run's staging folder, so that the page is swapped in
/// with the run it reports) from `result` and the summary, trace and video found there, and
/// returns the report with the run's final folder as its out_dir, as the JUnit file names it.
/// @throws WriteError.
RunReport WriteRunReport(const std::string& scenario_file, const std::string& scenario_name, const RunResult& result,
                         const std::filesystem::path& folder);

/// The report of a run that never started (bad input): its scenario file's stem, the message.
RunReport ReportOfBadInput(const std::string& scenario_file, const std::string& message);

/// What each of a batch's children left in its folder; a child without a verdict gets its
/// log's last lines as the message.
std::vector<RunReport> ReportsOfBatch(const std::vector<BatchResult>& results);

}  // namespace mexi
