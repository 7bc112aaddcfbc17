#include "reports/html_report.h"

#include <fmt/format.h>

#include "reports/trace_columns.h"
#include "reports/web_assets.h"

namespace mexi {

namespace fs = std::filesystem;

namespace {
constexpr const char* kStyle = R"(<style>
body { font: 15px/1.4 system-ui, sans-serif; margin: 1.5em auto; max-width: 1280px; color: #222; }
table { border-collapse: collapse; margin: 0.5em 0 1em; }
th, td { padding: 0.25em 0.7em; border-bottom: 1px solid #ddd; text-align: left; vertical-align: top; }
th { background: #f4f4f4; }
.fail td.result, td.fail { color: #b00; font-weight: bold; }
.ok td.result, td.ok { color: #070; }
section.run { border-top: 3px solid #ccc; margin-top: 2em; }
section.run.fail { border-top-color: #b00; }
img { max-width: 820px; width: 100%; display: block; margin: 0.5em 0; }
video { max-width: 100%; display: block; margin: 0.5em 0; }
pre { background: #f7f7f7; padding: 0.5em; white-space: pre-wrap; }
</style>)";

// a trace larger than this many numbers is thinned to every n-th tick (a 40 s run has 133,000)
constexpr long kMaxTraceValues = 2'000'000;

// text inside <script>: JSON that cannot end the element early
std::string ScriptSafe(std::string json) {
  for (std::size_t at = json.find("</"); at != std::string::npos; at = json.find("</", at)) json.replace(at, 2, "<\\/");
  return json;
}

// the page with its styles, and, where it has data, uPlot, the data and the explorer inline
std::string Page(const std::string& title, const std::string& body, const nlohmann::json* data) {
  std::string scripts;
  if (data != nullptr) {
    // the data as JSON, not as script: the browser need not compile it
    scripts = fmt::format(
        "<script type=\"application/json\" id=\"mexi-data\">{}</script>\n<script>{}</script>\n<script>{}</script>\n",
        ScriptSafe(data->dump()), web::UplotJs(), web::ReportJs());
  }
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n{}\n"
      "<style>{}</style>\n<style>{}</style>\n</head>\n<body>\n{}{}</body>\n</html>\n",
      EscapeMarkup(title), kStyle, web::UplotCss(), web::ReportCss(), body, scripts);
}

// the events of the expectations that happened, the marks on the time axis
nlohmann::json Events(const RunReport& r) {
  nlohmann::json events = nlohmann::json::array();
  if (!r.summary || !r.summary->contains("expectations") || !r.summary->at("expectations").is_array()) return events;
  for (const auto& e : r.summary->at("expectations")) {
    if (!e.is_object() || !e.contains("t") || !e["t"].is_number()) continue;
    events.push_back({{"name", e.value("name", "")}, {"t", e["t"]}, {"passed", e.value("passed", false)}});
  }
  return events;
}

// what the page's script gets of one run: its verdict, events and trace (null without trace.csv)
nlohmann::json RunData(const RunReport& r, TracePrecision precision) {
  nlohmann::json run = {{"label", fmt::format("{} s{}", r.scenario, r.seed)},
                        {"scenario", r.scenario},
                        {"seed", r.seed},
                        {"ok", r.ok},
                        {"result", r.result},
                        {"events", Events(r)},
                        {"trace", nullptr}};
  const auto trace = ReadTraceCsvAtMost(r.out_dir / "trace.csv", kMaxTraceValues);
  if (trace && trace->rows() > 0) run["trace"] = EncodeTrace(*trace, precision);
  return run;
}

// a link or an embed, relative to the page, only for a file that exists
std::string Href(const fs::path& run_dir, const std::string& prefix, const std::string& file) {
  return fs::exists(run_dir / file) ? EscapeMarkup(prefix + file) : "";
}

std::string ExpectationsPassed(const RunReport& r) {
  if (!r.summary || !r.summary->contains("expectations")) return "-";
  int passed = 0, total = 0;
  for (const auto& e : (*r.summary)["expectations"]) {
    ++total;
    passed += e.is_object() && e.value("passed", false);
  }
  return fmt::format("{}/{}", passed, total);
}

std::string RealtimeFactor(const RunReport& r) {
  if (!r.summary || !(*r.summary)["realtime_factor"].is_number()) return "-";
  return fmt::format("{:.1f}", (*r.summary)["realtime_factor"].get<double>());
}

// one list of summary.json (expectations or checks) as a table
std::string CaseTable(const RunReport& r, const char* list, const char* heading) {
  if (!r.summary || !(*r.summary)[list].is_array() || (*r.summary)[list].empty()) return "";
  std::string rows;
  for (const auto& e : (*r.summary)[list]) {
    if (!e.is_object()) continue;
    const bool passed = e.value("passed", false);
    const std::string t = e.contains("t") && e["t"].is_number() ? fmt::format("{:.2f}", e["t"].get<double>()) : "";
    rows += fmt::format("<tr><td>{}</td><td>{}</td><td class=\"{}\">{}</td><td>{}</td><td>{}</td></tr>\n",
                        EscapeMarkup(e.value("name", "")), EscapeMarkup(e.value("kind", "")), passed ? "ok" : "fail",
                        passed ? "ok" : "FAIL", t, EscapeMarkup(e.value("detail", "")));
  }
  return fmt::format(
      "<h3>{}</h3>\n<table class=\"cases\">\n<tr><th>name</th><th>kind</th><th>result</th>"
      "<th>t (s)</th><th>detail</th></tr>\n{}</table>\n",
      heading, rows);
}

// the explorer's place (report.js fills it in), with the video whose time the panels share
std::string ExplorerBox(const RunReport& r) {
  std::string video;
  if (const std::string mp4 = Href(r.out_dir, "", "video.mp4"); !mp4.empty()) {
    video = fmt::format("<video id=\"video\" controls preload=\"auto\" src=\"{}\"></video>\n", mp4);
  }
  return fmt::format("<div class=\"explorer\" id=\"explorer\"><div class=\"main\">\n{}</div></div>\n", video);
}

// a run's section; `prefix` leads from the page to the run's folder ("" or "walk_up_s1/"); with
// `explorer` the trace explorer stands in for state.png (kept for a page read without scripts)
std::string RunSection(const RunReport& r, const std::string& id, const std::string& prefix, bool explorer) {
  std::string links;
  for (const char* file : {"report.html", "summary.json", "trace.csv", "state.png", "speech.wav", "run.log"}) {
    if (prefix.empty() && std::string(file) == "report.html") continue;
    const std::string href = Href(r.out_dir, prefix, file);
    if (!href.empty()) links += fmt::format("{}<a href=\"{}\">{}</a>", links.empty() ? "" : " · ", href, file);
  }
  std::string html =
      fmt::format("<section class=\"run {}\" id=\"{}\">\n<h2>{}, seed {}: {}</h2>\n<p>{}</p>\n", r.ok ? "ok" : "fail",
                  id, EscapeMarkup(r.scenario), r.seed, EscapeMarkup(r.result), links);
  if (!r.message.empty()) html += fmt::format("<pre class=\"message\">{}</pre>\n", EscapeMarkup(r.message));
  const std::string png = Href(r.out_dir, prefix, "state.png");
  if (explorer) {
    html += ExplorerBox(r);
    if (!png.empty())
      html += fmt::format("<noscript><img src=\"{}\" alt=\"the internal state over time\"></noscript>\n", png);
  } else {
    if (!png.empty()) html += fmt::format("<img src=\"{}\" alt=\"the internal state over time\">\n", png);
    if (const std::string mp4 = Href(r.out_dir, prefix, "video.mp4"); !mp4.empty()) {
      html += fmt::format("<video controls preload=\"metadata\" src=\"{}\"></video>\n", mp4);
    }
  }
  return html + CaseTable(r, "expectations", "Expectations") + CaseTable(r, "checks", "Checks") + "</section>\n";
}
}  // namespace

std::string RunHtml(const RunReport& report) {
  const std::string title = fmt::format("MEXI run {}, seed {}: {}", report.scenario, report.seed, report.result);
  nlohmann::json data = {{"kind", "run"}, {"runs", {RunData(report, TracePrecision::kExact)}}};
  const bool explorer = !data["runs"][0]["trace"].is_null();
  return Page(title, fmt::format("<h1>{}</h1>\n", EscapeMarkup(title)) + RunSection(report, "run-0", "", explorer),
              explorer ? &data : nullptr);
}

std::string BatchHtml(const std::vector<RunReport>& reports, const fs::path& dir, double wall_s) {
  const std::vector<const RunReport*> order = FailuresFirst(reports);
  int ok = 0;
  for (const auto& r : reports) ok += r.ok;
  std::string rows, sections;
  nlohmann::json data = {{"kind", "batch"}, {"runs", nlohmann::json::array()}};
  bool traced = false;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const RunReport& r = *order[i];
    const std::string id = fmt::format("run-{}", i);
    const std::string prefix = fs::relative(r.out_dir, dir).generic_string() + "/";
    rows += fmt::format(
        "<tr class=\"{}\"><td><a href=\"#{}\">{}</a></td><td>{}</td><td class=\"result\">{}</td>"
        "<td>{}</td><td>{}</td></tr>\n",
        r.ok ? "ok" : "fail", id, EscapeMarkup(r.scenario), r.seed, EscapeMarkup(r.result), RealtimeFactor(r),
        ExpectationsPassed(r));
    sections += RunSection(r, id, prefix, /*explorer=*/false);
    data["runs"].push_back(RunData(r, TracePrecision::kFloat32));
    traced = traced || !data["runs"].back()["trace"].is_null();
  }
  const std::string overlay =
      traced ? "<section class=\"overlay-section\">\n<h2>Runs side by side</h2>\n<p>One signal of every run on one "
               "axis; a failing run is drawn thick and red. Pick the signal on the left.</p>\n"
               "<div class=\"explorer overlay\" id=\"overlay\"><div class=\"main\"></div></div>\n</section>\n"
             : "";
  const std::string title = fmt::format("MEXI batch: {} of {} runs ok", ok, reports.size());
  const std::string body =
      fmt::format(
          "<h1>{}</h1>\n<p>{:.1f} s wall; failures first.</p>\n<table id=\"runs\">\n<thead><tr>"
          "<th>scenario</th><th>seed</th><th>result</th><th>real-time factor</th><th>expectations</th>"
          "</tr></thead>\n<tbody>\n{}</tbody>\n</table>\n",
          EscapeMarkup(title), wall_s, rows) +
      overlay + sections;
  return Page(title, body, traced ? &data : nullptr);
}

}  // namespace mexi
