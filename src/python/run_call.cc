#include "python/run_call.h"

#include "common/whole_file.h"
#include "outputs/output_folder.h"
#include "reports/html_report.h"
#include "reports/run_report.h"
#include "rig/run_config.h"
#include "run/runner.h"
#include "scenario/scenario.h"

namespace mexi::python {

namespace {
// report.html into the staging folder, as cli/commands/run_command.cc writes it
void WriteReport(const RunCall& call, const Scenario& scenario, const RunResult& r, const OutputFolder& folder) {
  RunReport report;
  report.scenario = scenario.name;
  report.file = call.scenario;
  report.out_dir = folder.staging();
  report.wall_s = r.wall_s;
  report.ok = r.passed && r.stop_signal == 0;
  report.result = r.stop_signal != 0 ? r.ended() : (r.passed ? "ok" : "FAIL");
  ReadSummary(report);
  WriteWholeFile(report.out_dir / "report.html", RunHtml(report));
}
}  // namespace

RunResult RunLikeCli(const RunCall& call) {
  RunOptions options;
  options.out_dir = call.out_dir;
  options.record = call.record;
  options.seed = call.seed;
  options.progress = false;  // --quiet
  const Scenario scenario = LoadScenario(call.scenario);
  const RunConfig config = call.config.empty() ? DefaultRunConfig() : LoadRunConfig(call.config);
  OutputFolder folder(RunOutDir(scenario, options), RunOutputNames());
  RunResult result;
  try {
    result = RunScenario(scenario, config, options, folder);
    WriteReport(call, scenario, result, folder);
  } catch (const WriteError& e) {
    throw WriteError(e.code().value(), folder.InFinalTerms(e.what()));
  }
  folder.Commit();
  return result;
}

}  // namespace mexi::python
