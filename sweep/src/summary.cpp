#include "summary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace platoon::sweep::detail {

using nlohmann::json;

namespace {

// min, 5 %, median, 95 %, max by the nearest-rank method.
json quantiles(std::vector<double> v) {
  if (v.empty()) return nullptr;
  std::sort(v.begin(), v.end());
  auto at = [&](double q) {
    return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
  };
  return {{"min", v.front()},
          {"p05", at(0.05)},
          {"median", at(0.5)},
          {"p95", at(0.95)},
          {"max", v.back()}};
}

}  // namespace

json summary_json(const std::vector<json>& lines) {
  struct Tally {
    int cases = 0, passed = 0;
    int certified = 0;  // cases whose every asserted verdict of the claim is certified
    double worst = INFINITY;
    json worst_case = nullptr;
  };
  std::map<std::string, Tally> t;
  std::vector<double> ratios, intervals, tightness;
  int diverged = 0, invalid = 0, failing = 0;
  for (const json& l : lines) {
    const std::string status = l.value("status", "ok");
    diverged += status == "diverged";
    invalid += status == "invalid";
    bool failed = status != "ok";
    if (l.contains("claims"))
      for (const auto& [id, c] : l["claims"].items()) {
        if (c["asserted"].get<int>() == 0) continue;
        Tally& x = t[id];
        ++x.cases;
        x.passed += c["pass"].get<bool>();
        x.certified += c.value("certified", 0) == c["asserted"].get<int>();
        failed = failed || !c["pass"].get<bool>();
        const double m =
            c["worst_margin"].is_number() ? c["worst_margin"].get<double>() : -INFINITY;
        if (m < x.worst || x.worst_case.is_null()) {
          x.worst = m;
          x.worst_case = {{"index", l["index"]},
                          {"margin", c["worst_margin"]},
                          {"vehicle", c["worst_vehicle"]},
                          {"what", c["worst_what"]}};
        }
      }
    failing += failed;
    if (l.contains("triggering_ratio_percent"))
      for (const auto& r : l["triggering_ratio_percent"]) ratios.push_back(r.get<double>());
    if (l.contains("min_inter_event_time") && l["min_inter_event_time"].is_number())
      intervals.push_back(l["min_inter_event_time"].get<double>());
    if (l.contains("inter_event_tightness") && l["inter_event_tightness"].is_number())
      tightness.push_back(l["inter_event_tightness"].get<double>());
  }
  json claims = json::object();
  for (const auto& [id, x] : t) {
    claims[id] = {{"cases", x.cases},
                  {"passed", x.passed},
                  {"pass_rate", static_cast<double>(x.passed) / x.cases},
                  {"worst", x.worst_case}};
    if (x.certified > 0) claims[id]["certified_cases"] = x.certified;  // as the lines: only then
  }
  json out = {{"cases", lines.size()},
              {"failing_cases", failing},
              {"diverged", diverged},
              {"invalid", invalid},
              {"claims", claims},
              {"triggering_ratio_percent", quantiles(ratios)},
              {"min_inter_event_time", quantiles(intervals)}};
  // As the lines: only where some case has a certified inter-event bound.
  if (!tightness.empty()) out["inter_event_tightness"] = quantiles(tightness);
  return out;
}

std::string summary_text(const json& s) {
  std::string out =
      fmt::format("{} cases: {} failing, {} diverged, {} invalid\n", s["cases"].get<std::size_t>(),
                  s["failing_cases"].get<int>(), s["diverged"].get<int>(), s["invalid"].get<int>());
  out += fmt::format("  {:<14} {:>9} {:>10}  {}\n", "claim", "pass rate", "cases", "worst margin");
  for (const auto& [id, c] : s["claims"].items()) {
    const json& w = c["worst"];
    const int av = w["vehicle"].get<int>();
    out += fmt::format("  {:<14} {:>8.1f}% {:>10}  {} (case {}, {}, {}){}\n", id,
                       100.0 * c["pass_rate"].get<double>(), c["cases"].get<int>(),
                       w["margin"].is_number() ? fmt::format("{:.4g}", w["margin"].get<double>())
                                               : std::string("n/a"),
                       w["index"].get<std::uint64_t>(), w["what"].get<std::string>(),
                       av > 0 ? "AV" + std::to_string(av) : std::string("all"),
                       c.contains("certified_cases")
                           ? fmt::format("; certified in {} cases", c["certified_cases"].get<int>())
                           : std::string());
  }
  auto q = [&](const char* key, const char* what, double scale, const char* unit) {
    const json& x = s[key];
    if (x.is_null()) return;
    out += fmt::format("  {}: min {:.4g}, 5% {:.4g}, median {:.4g}, 95% {:.4g}, max {:.4g} {}\n",
                       what, scale * x["min"].get<double>(), scale * x["p05"].get<double>(),
                       scale * x["median"].get<double>(), scale * x["p95"].get<double>(),
                       scale * x["max"].get<double>(), unit);
  };
  q("triggering_ratio_percent", "triggering ratio", 1.0, "% of samples (per vehicle)");
  q("min_inter_event_time", "min inter-event time", 1e3, "ms (per case)");
  if (s.contains("inter_event_tightness"))
    q("inter_event_tightness", "measured / certified min inter-event time", 1.0,
      "(per case, its tightest vehicle)");
  return out;
}

}  // namespace platoon::sweep::detail
