# running scenarios: one run (RunScenario and the end of a run: verdicts, summary.json), the
# expectations, the signals that stop a run, its monitors, and batches of runs as child processes
mexi_add_library(mexi_run
  SOURCES batch.cc expectations.cc gallery.cc run_monitors.cc run_reports.cc run_result.cc run_summary.cc runner.cc
          stop_signals.cc
  DEPS mexi_rig mexi_outputs mexi_reports nlohmann_json::nlohmann_json)
