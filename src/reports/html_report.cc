#include "reports/html_report.h"

#include <fmt/format.h>

namespace mexi {

namespace fs = std::filesystem;

namespace {
constexpr const char* kStyle = R"(<style>
body { font: 15px/1.4 system-ui, sans-serif; margin: 1.5em auto; max-width: 1100px; color: #222; }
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

std::string Page(const std::string& title, const std::string& body) {
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n{}\n"
      "</head>\n<body>\n{}</body>\n</html>\n",
      EscapeMarkup(title), kStyle, body);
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

// a run's section; `prefix` leads from the page to the run's folder ("" or "walk_up_s1/")
std::string RunSection(const RunReport& r, const std::string& id, const std::string& prefix) {
  std::string links;
  for (const char* file : {"report.html", "summary.json", "trace.csv", "speech.wav", "run.log"}) {
    if (prefix.empty() && std::string(file) == "report.html") continue;
    const std::string href = Href(r.out_dir, prefix, file);
    if (!href.empty()) links += fmt::format("{}<a href=\"{}\">{}</a>", links.empty() ? "" : " · ", href, file);
  }
  std::string html =
      fmt::format("<section class=\"run {}\" id=\"{}\">\n<h2>{}, seed {}: {}</h2>\n<p>{}</p>\n", r.ok ? "ok" : "fail",
                  id, EscapeMarkup(r.scenario), r.seed, EscapeMarkup(r.result), links);
  if (!r.message.empty()) html += fmt::format("<pre class=\"message\">{}</pre>\n", EscapeMarkup(r.message));
  if (const std::string png = Href(r.out_dir, prefix, "state.png"); !png.empty()) {
    html += fmt::format("<img src=\"{}\" alt=\"the internal state over time\">\n", png);
  }
  if (const std::string mp4 = Href(r.out_dir, prefix, "video.mp4"); !mp4.empty()) {
    html += fmt::format("<video controls preload=\"metadata\" src=\"{}\"></video>\n", mp4);
  }
  return html + CaseTable(r, "expectations", "Expectations") + CaseTable(r, "checks", "Checks") + "</section>\n";
}
}  // namespace

std::string RunHtml(const RunReport& report) {
  const std::string title = fmt::format("MEXI run {}, seed {}: {}", report.scenario, report.seed, report.result);
  return Page(title, fmt::format("<h1>{}</h1>\n", EscapeMarkup(title)) + RunSection(report, "run-0", ""));
}

std::string BatchHtml(const std::vector<RunReport>& reports, const fs::path& dir, double wall_s) {
  const std::vector<const RunReport*> order = FailuresFirst(reports);
  int ok = 0;
  for (const auto& r : reports) ok += r.ok;
  std::string rows, sections;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const RunReport& r = *order[i];
    const std::string id = fmt::format("run-{}", i);
    const std::string prefix = fs::relative(r.out_dir, dir).generic_string() + "/";
    rows += fmt::format(
        "<tr class=\"{}\"><td><a href=\"#{}\">{}</a></td><td>{}</td><td class=\"result\">{}</td>"
        "<td>{}</td><td>{}</td></tr>\n",
        r.ok ? "ok" : "fail", id, EscapeMarkup(r.scenario), r.seed, EscapeMarkup(r.result), RealtimeFactor(r),
        ExpectationsPassed(r));
    sections += RunSection(r, id, prefix);
  }
  const std::string title = fmt::format("MEXI batch: {} of {} runs ok", ok, reports.size());
  const std::string body =
      fmt::format(
          "<h1>{}</h1>\n<p>{:.1f} s wall; failures first.</p>\n<table id=\"runs\">\n<thead><tr>"
          "<th>scenario</th><th>seed</th><th>result</th><th>real-time factor</th><th>expectations</th>"
          "</tr></thead>\n<tbody>\n{}</tbody>\n</table>\n",
          EscapeMarkup(title), wall_s, rows) +
      sections;
  return Page(title, body);
}

}  // namespace mexi
