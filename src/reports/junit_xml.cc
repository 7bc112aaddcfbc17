#include "reports/junit_xml.h"

#include <fmt/format.h>

namespace mexi {

namespace {
struct Counts {
  int tests = 0, failures = 0, errors = 0;
};

std::string TestCase(const std::string& classname, const std::string& name, const std::string& problem) {
  std::string xml =
      fmt::format(R"(    <testcase classname="{}" name="{}" time="0")", EscapeMarkup(classname), EscapeMarkup(name));
  return xml + (problem.empty() ? "/>\n" : ">\n" + problem + "    </testcase>\n");
}

std::string Problem(const char* element, const std::string& type, const std::string& message, const std::string& text) {
  return fmt::format("      <{0} type=\"{1}\" message=\"{2}\">{3}</{0}>\n", element, EscapeMarkup(type),
                     EscapeMarkup(message), EscapeMarkup(text));
}

// the cases of one list of summary.json (expectations or checks)
std::string Cases(const nlohmann::json& list, const std::string& classname, Counts& counts) {
  std::string xml;
  if (!list.is_array()) return xml;
  for (const auto& e : list) {
    if (!e.is_object()) continue;
    const std::string kind = e.value("kind", ""), name = e.value("name", ""), detail = e.value("detail", "");
    const bool passed = e.value("passed", false);
    ++counts.tests;
    counts.failures += !passed;
    xml += TestCase(classname, kind + ": " + name, passed ? "" : Problem("failure", kind, detail, detail));
  }
  return xml;
}

std::string Suite(const RunReport& r, Counts& total) {
  Counts counts;
  const std::string suite_name = fmt::format("{}_s{}", r.scenario, r.seed);
  std::string cases;
  ++counts.tests;
  if (!r.verdict) {
    ++counts.errors;
    cases += TestCase(r.scenario, "run", Problem("error", r.result, r.result, r.message));
  } else {
    cases += TestCase(r.scenario, "run", "");
  }
  if (r.summary) {
    cases += Cases(r.summary->value("expectations", nlohmann::json()), r.scenario + ".expectations", counts);
    cases += Cases(r.summary->value("checks", nlohmann::json()), r.scenario + ".checks", counts);
  }
  total.tests += counts.tests;
  total.failures += counts.failures;
  total.errors += counts.errors;
  return fmt::format(
             "  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"{}\" skipped=\"0\" time=\"{:.3f}\">\n"
             "    <properties>\n"
             "      <property name=\"file\" value=\"{}\"/>\n"
             "      <property name=\"seed\" value=\"{}\"/>\n"
             "      <property name=\"result\" value=\"{}\"/>\n"
             "      <property name=\"out_dir\" value=\"{}\"/>\n"
             "    </properties>\n",
             EscapeMarkup(suite_name), counts.tests, counts.failures, counts.errors, r.wall_s, EscapeMarkup(r.file),
             r.seed, EscapeMarkup(r.result), EscapeMarkup(r.out_dir.string())) +
         cases + "  </testsuite>\n";
}
}  // namespace

std::string JUnitXml(const std::vector<RunReport>& reports) {
  Counts total;
  double wall_s = 0;
  std::string suites;
  for (const auto& r : reports) {
    suites += Suite(r, total);
    wall_s += r.wall_s;
  }
  return fmt::format(
             "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
             "<testsuites name=\"mexi\" tests=\"{}\" failures=\"{}\" errors=\"{}\" time=\"{:.3f}\">\n",
             total.tests, total.failures, total.errors, wall_s) +
         suites + "</testsuites>\n";
}

}  // namespace mexi
