// The JUnit XML and HTML reports, from run reports made here: counts, failures and errors where
// the runs had them, escaping, failures first; the JUnit document valid against the common schema
// (tests/reports/data/junit.xsd, checked with xmllint where it is installed).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "reports/html_report.h"
#include "reports/junit_xml.h"
#include "common/whole_file.h"

namespace mexi {
namespace {

namespace fs = std::filesystem;

nlohmann::json Summary(const std::string& ended, bool event_passed) {
  return {{"scenario", "walk_up"},
          {"seed", 3},
          {"ended", ended},
          {"wall_s", 2.5},
          {"realtime_factor", 8.0},
          {"expectations",
           {{{"kind", "event"}, {"name", "close"}, {"passed", true}, {"detail", "at t = 4.20 s"}, {"t", 4.2}},
            {{"kind", "event"}, {"name", "turned <left>"}, {"passed", event_passed}, {"detail", "never & nowhere"}}}},
          {"checks", {{{"kind", "limits"}, {"name", "servo limits"}, {"passed", true}, {"detail", "0 outside"}}}}};
}

RunReport Report(const std::string& result, bool ok, std::optional<nlohmann::json> summary) {
  RunReport r;
  r.scenario = "walk_up";
  r.file = "scenarios/walk_up.yaml";
  r.seed = 3;
  r.out_dir = "/tmp/x/walk_up_s3";
  r.result = result;
  r.ok = ok;
  r.wall_s = 2.5;
  if (summary) {
    r.summary = summary;
    r.verdict = (*summary)["ended"] == "completed";
  } else {
    r.message = "error: scenarios/walk_up.yaml:3: unknown key 'actorz'";
  }
  return r;
}

int Count(const std::string& text, const std::string& pattern) {
  const std::regex re(pattern);
  return static_cast<int>(std::distance(std::sregex_iterator(text.begin(), text.end(), re), std::sregex_iterator()));
}

TEST(JUnitXmlTest, OneSuitePerRunOneCasePerExpectationAndCheck) {
  const std::string xml =
      JUnitXml({Report("ok", true, Summary("completed", true)), Report("FAIL", false, Summary("completed", false)),
                Report("bad input", false, std::nullopt)});
  EXPECT_EQ(Count(xml, "<testsuite "), 3);
  // the run itself, two expectations and one check in each run with a summary; the run alone otherwise
  EXPECT_EQ(Count(xml, "<testcase "), 4 + 4 + 1);
  EXPECT_NE(xml.find(R"(<testsuites name="mexi" tests="9" failures="1" errors="1" time="7.500">)"), std::string::npos);
  EXPECT_EQ(Count(xml, "<failure "), 1);
  EXPECT_NE(xml.find(R"(<failure type="event" message="never &amp; nowhere">never &amp; nowhere</failure>)"),
            std::string::npos);
  EXPECT_NE(xml.find(R"(name="event: turned &lt;left&gt;")"), std::string::npos);
  EXPECT_EQ(Count(xml, "<error "), 1);
  EXPECT_NE(xml.find("unknown key &#39;actorz&#39;"), std::string::npos);
  EXPECT_NE(xml.find(R"(time="2.500")"), std::string::npos);
}

TEST(JUnitXmlTest, ARunThatEndedEarlyIsAnError) {
  RunReport r = Report("interrupted by SIGINT", false, Summary("interrupted by SIGINT", true));
  r.message = "the run ended early: interrupted by SIGINT";
  const std::string xml = JUnitXml({r});
  EXPECT_EQ(Count(xml, "<error "), 1);
  EXPECT_EQ(Count(xml, "<failure "), 0);
}

TEST(JUnitXmlTest, ControlCharactersOfALogAreDropped) { EXPECT_EQ(EscapeMarkup("a\x1b[31mb\tc\n"), "a[31mb\tc\n"); }

TEST(JUnitXmlTest, ValidAgainstTheCommonSchema) {
  if (std::system("command -v xmllint >/dev/null 2>&1") != 0) GTEST_SKIP() << "xmllint not installed (libxml2-utils)";
  const fs::path file = fs::temp_directory_path() / ("mexi_junit_" + std::to_string(getpid()) + ".xml");
  WriteWholeFile(
      file, JUnitXml({Report("ok", true, Summary("completed", true)),
                      Report("FAIL", false, Summary("completed", false)), Report("bad input", false, std::nullopt)}));
  const std::string xsd = std::string(MEXI_SOURCE_DIR) + "/tests/reports/data/junit.xsd";
  EXPECT_EQ(std::system(("xmllint --noout --schema " + xsd + " " + file.string() + " 2>/dev/null").c_str()), 0);
  // and a broken document is refused: the check can fail
  WriteWholeFile(file, "<testsuites><testsuite name=\"x\"/></testsuites>\n");  // tests="" is required
  EXPECT_NE(std::system(("xmllint --noout --schema " + xsd + " " + file.string() + " 2>/dev/null").c_str()), 0);
  fs::remove(file);
}

TEST(HtmlReportTest, BatchTableListsFailuresFirstAndLinksEachRun) {
  const std::string html =
      BatchHtml({Report("ok", true, Summary("completed", true)), Report("FAIL", false, Summary("completed", false))},
                "/tmp/x", 5.0);
  const std::size_t fail_row = html.find(R"(<tr class="fail">)"), ok_row = html.find(R"(<tr class="ok">)");
  ASSERT_NE(fail_row, std::string::npos);
  ASSERT_NE(ok_row, std::string::npos);
  EXPECT_LT(fail_row, ok_row);
  EXPECT_NE(html.find(R"(<a href="#run-0">walk_up</a>)"), std::string::npos);
  EXPECT_NE(html.find(R"(id="run-1")"), std::string::npos);
  EXPECT_NE(html.find("<td>1/2</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>8.0</td>"), std::string::npos);
  EXPECT_EQ(html.find("http"), std::string::npos) << "nothing is fetched from the network";
  EXPECT_EQ(html.find("<script"), std::string::npos);
}

TEST(HtmlReportTest, EmbedsOnlyTheOutputsThatExist) {
  const fs::path dir = fs::temp_directory_path() / ("mexi_html_" + std::to_string(getpid()));
  fs::create_directories(dir / "walk_up_s3");
  RunReport r = Report("ok", true, Summary("completed", true));
  r.out_dir = dir / "walk_up_s3";
  std::ofstream(r.out_dir / "state.png") << "png";
  std::string html = BatchHtml({r}, dir, 1.0);
  EXPECT_NE(html.find(R"(<img src="walk_up_s3/state.png")"), std::string::npos);
  EXPECT_EQ(html.find("<video"), std::string::npos);
  std::ofstream(r.out_dir / "video.mp4") << "mp4";
  html = RunHtml(r);
  EXPECT_NE(html.find(R"(<video controls preload="metadata" src="video.mp4">)"), std::string::npos);
  EXPECT_NE(html.find("4.20"), std::string::npos) << "an event's time";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mexi
