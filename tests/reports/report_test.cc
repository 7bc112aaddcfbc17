// The JUnit XML and HTML reports, from run reports made here: counts, failures and errors where
// the runs had them, escaping, failures first; the JUnit document valid against the common schema
// (tests/reports/data/junit.xsd, checked with xmllint where it is installed); the trace read back
// from trace.csv and its compact form in the pages, and what the pages embed (all of it inline).

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "reports/html_report.h"
#include "reports/junit_xml.h"
#include "reports/trace_columns.h"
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

// a run folder with a trace of `ticks` rows: t, a smooth signal, a level, an empty and a constant column
fs::path TracedRun(const std::string& name, int ticks) {
  const fs::path dir = fs::temp_directory_path() / ("mexi_traced_" + std::to_string(getpid())) / name;
  fs::create_directories(dir);
  std::ofstream csv(dir / "trace.csv");
  csv << "t,servo.neck_pan.position,led.brow_left_0.level,percept.face.distance,bus.ok\n";
  for (int k = 0; k < ticks; ++k) {
    csv << fmt::format("{},{},{},,1\n", k * 0.04, 0.1 * k + 1.0 / 3.0, k % 7 * 32);
  }
  return dir;
}

std::vector<double> Decode(const nlohmann::json& column) {
  const std::string text = column["data"];
  static const std::string digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string bytes;
  for (std::size_t i = 0; i + 3 < text.size(); i += 4) {
    std::uint32_t n = 0;
    for (int j = 0; j < 4; ++j) n = n << 6 | (text[i + j] == '=' ? 0 : digits.find(text[i + j]));
    bytes += {static_cast<char>(n >> 16), static_cast<char>(n >> 8 & 255), static_cast<char>(n & 255)};
  }
  std::vector<double> values;
  if (column["type"] == "f32") {
    for (std::size_t i = 0; i + 4 <= bytes.size(); i += 4) values.push_back(*reinterpret_cast<const float*>(&bytes[i]));
  } else {
    for (std::size_t i = 0; i + 8 <= bytes.size(); i += 8)
      values.push_back(*reinterpret_cast<const double*>(&bytes[i]));
  }
  return values;
}

TEST(TraceColumnsTest, Base64AsRfc4648) {
  EXPECT_EQ(Base64("Man", 3), "TWFu");
  EXPECT_EQ(Base64("Ma", 2), "TWE=");
  EXPECT_EQ(Base64("M", 1), "TQ==");
  EXPECT_EQ(Base64("", 0), "");
}

TEST(TraceColumnsTest, ReadsTheCsvEmptyCellsAsNanAndStopsAtAShortRow) {
  const fs::path dir = TracedRun("short", 3);
  std::ofstream(dir / "trace.csv", std::ios::app) << "0.12,0.5";  // a row cut short by a crash
  const auto trace = ReadTraceCsv(dir / "trace.csv");
  ASSERT_TRUE(trace.has_value());
  EXPECT_EQ(trace->names.size(), 5u);
  EXPECT_EQ(trace->rows(), 3);
  EXPECT_EQ(trace->values[0][2], 0.08);
  EXPECT_EQ(trace->values[1][1], 0.1 + 1.0 / 3.0) << "read back to the same double";
  EXPECT_TRUE(std::isnan(trace->values[3][0]));
  EXPECT_EQ(ReadTraceCsv(dir / "trace.csv", 2)->rows(), 2) << "rows 0 and 2";
  EXPECT_EQ(ReadTraceCsvAtMost(dir / "trace.csv", 15)->rows(), 3);
  EXPECT_EQ(ReadTraceCsvAtMost(dir / "trace.csv", 10)->rows(), 2) << "3 rows of 5 numbers: every 2nd kept";
  EXPECT_FALSE(ReadTraceCsv(dir / "missing.csv").has_value());
  EXPECT_EQ(StrideFor(1000, 133, 2'000'000), 1);
  EXPECT_EQ(StrideFor(90'000, 133, 2'000'000), 6);
  fs::remove_all(dir.parent_path());
}

TEST(TraceColumnsTest, EachColumnInTheNarrowestExactForm) {
  const fs::path dir = TracedRun("encode", 50);
  const auto trace = ReadTraceCsv(dir / "trace.csv");
  const nlohmann::json exact = EncodeTrace(*trace, TracePrecision::kExact);
  EXPECT_EQ(exact["rows"], 50);
  const auto& c = exact["columns"];
  EXPECT_EQ(c[0]["type"], "f64") << "k * 0.04 is no float";
  EXPECT_EQ(c[1]["type"], "f64");
  EXPECT_EQ(c[2]["type"], "f32") << "a level survives float32";
  EXPECT_EQ(c[3]["type"], "const");
  EXPECT_TRUE(c[3]["value"].is_null()) << "all empty";
  EXPECT_EQ(c[4]["type"], "const");
  EXPECT_EQ(c[4]["value"], 1.0);
  EXPECT_EQ(Decode(c[1]), trace->values[1]) << "bit for bit";
  EXPECT_EQ(Decode(c[2]), trace->values[2]);
  const nlohmann::json narrow = EncodeTrace(*trace, TracePrecision::kFloat32);
  EXPECT_EQ(narrow["columns"][0]["type"], "f64") << "the time stays exact";
  EXPECT_EQ(narrow["columns"][1]["type"], "f32");
  const std::vector<double> values = Decode(narrow["columns"][1]);
  for (int k = 0; k < 50; ++k) EXPECT_NEAR(values[k], trace->values[1][k], 1e-6);
  fs::remove_all(dir.parent_path());
}

TEST(HtmlReportTest, ARunWithATraceCarriesItsExplorerInline) {
  const fs::path dir = TracedRun("walk_up_s3", 1000);
  RunReport r = Report("ok", true, Summary("completed", true));
  r.out_dir = dir;
  std::ofstream(dir / "video.mp4") << "mp4";
  std::ofstream(dir / "state.png") << "png";
  const std::string html = RunHtml(r);
  EXPECT_NE(html.find(R"(<div class="explorer" id="explorer">)"), std::string::npos);
  EXPECT_NE(html.find(R"(<video id="video" controls preload="auto" src="video.mp4">)"), std::string::npos);
  EXPECT_NE(html.find(R"(<noscript><img src="state.png")"), std::string::npos) << "state.png without scripts";
  EXPECT_NE(html.find(R"(<script type="application/json" id="mexi-data">{)"), std::string::npos);
  EXPECT_NE(html.find("var uPlot="), std::string::npos) << "uPlot inline";
  EXPECT_NE(html.find("class Explorer"), std::string::npos) << "the explorer inline";
  EXPECT_NE(html.find(R"({"name":"close","passed":true,"t":4.2})"), std::string::npos) << "an event to mark";
  EXPECT_EQ(html.find("turned <left>"), std::string::npos) << "no event: it never happened, and no markup";
  EXPECT_EQ(Count(html, R"((src|href)=["']?(https?:)?//)"), 0) << "nothing fetched from the network";
  EXPECT_EQ(Count(html, R"(fetch\(|XMLHttpRequest|import\()"), 0) << "nothing loaded beside the page";
  // 1000 ticks of 5 columns: the data is a small part of the page
  EXPECT_LT(html.size(), 150'000u);
  fs::remove_all(dir.parent_path());
}

TEST(HtmlReportTest, ScriptDataCannotEndItsElement) {
  const fs::path dir = TracedRun("escape", 2);
  RunReport r = Report("ok", true, Summary("completed", true));
  r.out_dir = dir;
  r.scenario = "</script><b>";
  const std::string html = RunHtml(r);
  EXPECT_EQ(html.find("</script><b>"), std::string::npos);
  EXPECT_NE(html.find(R"(<\/script><b> s3)"), std::string::npos);
  fs::remove_all(dir.parent_path());
}

TEST(HtmlReportTest, BatchOverlaysEveryTracedRun) {
  RunReport a = Report("ok", true, Summary("completed", true));
  RunReport b = Report("FAIL", false, Summary("completed", false));
  a.out_dir = TracedRun("walk_up_s1", 20);
  b.out_dir = TracedRun("walk_up_s2", 20);
  b.seed = 2;
  const std::string html = BatchHtml({a, b}, a.out_dir.parent_path(), 1.0);
  EXPECT_NE(html.find(R"(<div class="explorer overlay" id="overlay">)"), std::string::npos);
  EXPECT_NE(html.find(R"("label":"walk_up s2","ok":false)"), std::string::npos);
  EXPECT_NE(html.find(R"("label":"walk_up s3","ok":true)"), std::string::npos);
  EXPECT_LT(html.find(R"(<tr class="fail">)"), html.find(R"(<tr class="ok">)"));
  EXPECT_EQ(Count(html, R"("type":"f64")"), 2) << "only the time exact in a batch";
  fs::remove_all(a.out_dir.parent_path());
}

}  // namespace
}  // namespace mexi
