#pragma once
// What `platoon run` prints and writes: the paper's Table 1 (honestly labelled), tracking and
// inter-event statistics, summary.json, and the policy comparison.
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "platoon/core/scenario.hpp"
#include "platoon/rt_executor/executor.hpp"
#include "platoon/rt_executor/metrics.hpp"

namespace platoon::io {

std::string hex64(std::uint64_t v);

std::string format_table1(const core::Scenario& s, const rt::RunResult& r);
std::string format_tracking(const core::Scenario& s, const rt::PlatoonMetrics& m);
std::string format_intervals(const rt::PlatoonMetrics& m);

// summary.json: the scenario echo, the run fingerprint, Table 1, tracking and intervals.
// realtime.json (docs/realtime.md): options, what the OS refused, lateness and compute
// summaries, and the histograms (non-empty bins) per event kind.
nlohmann::json realtime_json(const rt::RealtimeReport& r);
nlohmann::json summary_json(const core::Scenario& s, const std::string& scenario_yaml,
                            const rt::RunResult& r, const rt::PlatoonMetrics& m);

struct CompareRow {
  std::string policy;
  rt::RunResult result;
  rt::PlatoonMetrics metrics;
};
std::string format_compare(const core::Scenario& s, const std::vector<CompareRow>& rows);
nlohmann::json compare_json(const core::Scenario& s, const std::vector<CompareRow>& rows);

// JSON numbers must be finite: NaN and infinities become null.
nlohmann::json finite_or_null(double v);

}  // namespace platoon::io
