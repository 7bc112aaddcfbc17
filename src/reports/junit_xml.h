#pragma once
// JUnit XML (`mexi run --junit FILE`, `mexi batch --junit FILE`), the per-case result format that
// GitLab, Jenkins and GitHub Actions show (docs/outputs.md): one <testsuite> per run, one
// <testcase> for the run itself and one per expectation and per summary check.

#include <string>
#include <vector>

#include "reports/run_report.h"

namespace mexi {

/// The whole document. A failed expectation or check is a <failure> with its detail; a run with
/// no verdict (bad input, a crash, an early end) is an <error>. Each suite's time is the run's
/// wall time; its cases carry no time of their own (0), so that the suites' times add up.
std::string JUnitXml(const std::vector<RunReport>& reports);

}  // namespace mexi
