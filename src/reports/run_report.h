#pragma once
// What one run's folder says about it, for the reports a CI system (JUnit XML) or a person (HTML)
// opens: read back from the run's own summary.json, so `mexi run` and `mexi batch` report alike.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace mexi {

struct RunReport {
  std::string scenario;  // the scenario's name (the file's stem when it could not be read)
  std::string file;      // the scenario file
  std::uint64_t seed = 0;
  std::filesystem::path out_dir;
  std::string result;    // ok, FAIL, bad input, crashed (SIGSEGV), interrupted, exit N
  bool ok = false;       // exit 0
  bool verdict = false;  // the run got as far as judging its expectations (else: an error)
  double wall_s = 0;
  std::string message;                    // why there is no verdict (an error line, the log's last lines)
  std::optional<nlohmann::json> summary;  // summary.json, when the run wrote one
};

/// Reads `out_dir/summary.json` into report.summary (and scenario, seed, file, wall_s from it)
/// where it exists and parses; a run that ended otherwise than completed has no verdict.
void ReadSummary(RunReport& report);

/// The last `lines` lines of a text file (a run's log), or "" when it cannot be read.
std::string LastLines(const std::filesystem::path& path, int lines);

/// Text made safe inside XML and HTML elements and quoted attributes: & < > " ' escaped, control
/// characters that XML 1.0 forbids (a log's terminal codes) dropped.
std::string EscapeMarkup(std::string_view text);

/// Failures and errors first, otherwise in the given order.
std::vector<const RunReport*> FailuresFirst(const std::vector<RunReport>& reports);

}  // namespace mexi
