#include "reports/run_report.h"

#include <algorithm>
#include <deque>
#include <fstream>

namespace mexi {

void ReadSummary(RunReport& report) {
  std::ifstream in(report.out_dir / "summary.json");
  if (!in) return;
  nlohmann::json summary = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!summary.is_object()) return;
  report.scenario = summary.value("scenario", report.scenario);
  report.file = summary.value("file", report.file);
  report.seed = summary.value("seed", report.seed);
  if (report.wall_s == 0) report.wall_s = summary.value("wall_s", 0.0);
  const std::string ended = summary.value("ended", "");
  report.verdict = ended == "completed" || ended == "camera ended";
  if (!report.verdict && report.message.empty()) report.message = "the run ended early: " + ended;
  report.summary = std::move(summary);
}

std::string LastLines(const std::filesystem::path& path, int lines) {
  std::ifstream in(path);
  std::deque<std::string> last;
  for (std::string line; std::getline(in, line);) {
    last.push_back(line);
    if (static_cast<int>(last.size()) > lines) last.pop_front();
  }
  std::string text;
  for (const auto& line : last) text += line + "\n";
  return text;
}

std::string EscapeMarkup(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default:
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\n' || c == '\t' || c == '\r') out += c;
    }
  }
  return out;
}

std::vector<const RunReport*> FailuresFirst(const std::vector<RunReport>& reports) {
  std::vector<const RunReport*> order;
  for (const auto& r : reports) order.push_back(&r);
  std::stable_partition(order.begin(), order.end(), [](const RunReport* r) { return !r->ok; });
  return order;
}

}  // namespace mexi
