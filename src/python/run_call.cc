#include "python/run_call.h"

#include "common/whole_file.h"
#include "outputs/output_folder.h"
#include "rig/run_config.h"
#include "run/run_reports.h"
#include "run/runner.h"
#include "scenario/scenario.h"

namespace mexi::python {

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
    WriteRunReport(call.scenario, scenario.name, result, folder.staging());  // as mexi run writes it
  } catch (const WriteError& e) {
    throw WriteError(e.code().value(), folder.InFinalTerms(e.what()));
  }
  folder.Commit();
  return result;
}

}  // namespace mexi::python
