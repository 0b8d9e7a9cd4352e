#pragma once
// One case of a finished sweep as the report draws it (sweep/src/report.cpp reads them from
// results.jsonl; report_interactive.cpp hands them to the interactive charts).
#include <cmath>
#include <cstdint>
#include <map>
#include <string>

namespace platoon::sweep::detail {

struct ReportCase {
  std::uint64_t index = 0;
  double n = NAN, s_sigma = NAN, s_D = NAN, ratio = NAN, error = NAN, interval = NAN;
  std::string policy;                // trigger.policy when the sweep varies it, else ""
  std::map<std::string, bool> pass;  // per asserted claim
  bool pareto = false;
};

}  // namespace platoon::sweep::detail
