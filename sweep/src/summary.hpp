#pragma once
// Internal to sweep: summary.json and the printed summary from the results in index order.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace platoon::sweep::detail {

// Pass rate per claim (asserted verdicts), worst margins with their case index, quantiles of
// the triggering ratio and of the min inter-event time, divergences.
nlohmann::json summary_json(const std::vector<nlohmann::json>& lines);
std::string summary_text(const nlohmann::json& summary);

}  // namespace platoon::sweep::detail
