# the reports read back from runs' folders (summary.json, trace.csv): the run report, JUnit XML,
# HTML. No simulation: neither MuJoCo nor OpenCV (checked by tests/layering)

# the pages' browser files, compiled in (web_assets.h)
set(web_files UplotJs=${PROJECT_SOURCE_DIR}/third_party/uplot/uPlot.iife.min.js
              UplotCss=${PROJECT_SOURCE_DIR}/third_party/uplot/uPlot.min.css
              ReportJs=${CMAKE_CURRENT_SOURCE_DIR}/web/report.js
              ReportCss=${CMAKE_CURRENT_SOURCE_DIR}/web/report.css)
set(web_inputs ${web_files})
list(TRANSFORM web_inputs REPLACE "^[A-Za-z]+=" "")
list(JOIN web_files "|" web_assets)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cc
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/web_assets.cc "-DASSETS=${web_assets}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/web/embed.cmake
  DEPENDS ${web_inputs} ${CMAKE_CURRENT_SOURCE_DIR}/web/embed.cmake
  COMMENT "Embedding the report pages' browser files"
  VERBATIM)

mexi_add_library(mexi_reports
  SOURCES html_report.cc junit_xml.cc run_report.cc trace_columns.cc ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cc
  DEPS mexi_common nlohmann_json::nlohmann_json)
