#pragma once
// The report of a finished sweep (docs/sweeps.md "Report"): from DIR/results.jsonl and
// summary.json, the figures users look at — pass rate per claim against N, triggering ratio
// against s_σ and s_D, min inter-event time against N, triggering ratio against tracking error
// with the Pareto-optimal cases marked — as PNG and SVG (gnuplot), and one self-contained
// DIR/report.html with the summary tables and the figures inline.
#include <filesystem>
#include <string>
#include <vector>

namespace platoon::sweep {

// Returns the files written. @throws core::InputError when DIR holds no finished sweep;
// std::runtime_error when gnuplot fails. Without gnuplot, report.html has the tables only.
std::vector<std::string> write_report(const std::filesystem::path& dir);

}  // namespace platoon::sweep
