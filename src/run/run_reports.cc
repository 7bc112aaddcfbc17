#include "run/run_reports.h"

#include "common/whole_file.h"
#include "outputs/kill_point.h"
#include "reports/html_report.h"

namespace mexi {

RunReport WriteRunReport(const std::string& scenario_file, const std::string& scenario_name, const RunResult& result,
                         const std::filesystem::path& folder) {
  RunReport report;
  report.scenario = scenario_name;
  report.file = scenario_file;
  report.out_dir = folder;
  report.wall_s = result.wall_s;
  report.ok = result.passed && result.stop_signal == 0;
  report.result = result.stop_signal != 0 ? result.ended() : (result.passed ? "ok" : "FAIL");
  ReadSummary(report);
  KillPoint("report");
  WriteWholeFile(folder / "report.html", RunHtml(report));
  report.out_dir = result.out_dir;
  return report;
}

RunReport ReportOfBadInput(const std::string& scenario_file, const std::string& message) {
  RunReport report;
  report.scenario = std::filesystem::path(scenario_file).stem().string();
  report.file = scenario_file;
  report.result = "bad input";
  report.message = message;
  return report;
}

std::vector<RunReport> ReportsOfBatch(const std::vector<BatchResult>& results) {
  std::vector<RunReport> reports;
  for (const auto& r : results) {
    RunReport report;
    report.scenario = r.run.scenario_name;
    report.file = r.run.scenario_file;
    report.seed = r.run.seed;
    report.out_dir = r.run.out_dir;
    report.result = OutcomeText(r);
    report.ok = r.outcome == RunOutcome::kOk;
    report.wall_s = r.wall_s;
    if (r.has_summary) ReadSummary(report);
    if (report.message.empty() && !report.verdict) report.message = LastLines(report.out_dir / "run.log", 8);
    reports.push_back(std::move(report));
  }
  return reports;
}

}  // namespace mexi
