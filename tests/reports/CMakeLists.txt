# the reports from summary.json files alone: linked against mexi_reports only, so that a report
# that needed the simulation would not link here
mexi_add_test(reports_test
  SOURCES report_test.cc
  DEPS mexi_reports)

# the batch report rendered by headless Chromium from the file system, the JUnit file validated,
# and the explorer of a run's and a batch's page driven with real input through playwright-core
# (installed into the build folder once; label browser; skipped, 77, where chromium, xmllint,
# node or npm is not installed)
add_test(NAME report.browser
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.sh $<TARGET_FILE:mexi> ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR}/npm)
set_tests_properties(report.browser PROPERTIES LABELS browser TIMEOUT 300 SKIP_RETURN_CODE 77)
