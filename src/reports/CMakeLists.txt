# the reports read back from runs' summary.json files: the run report, JUnit XML, HTML. No
# simulation: neither MuJoCo nor OpenCV (checked by tests/layering)
mexi_add_library(mexi_reports
  SOURCES html_report.cc junit_xml.cc run_report.cc
  DEPS mexi_common nlohmann_json::nlohmann_json)
