#include "platoon/io/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace platoon::io {

using nlohmann::json;

std::string hex64(std::uint64_t v) {
  return fmt::format("{:016x}", v);
}

json finite_or_null(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

std::string format_table1(const core::Scenario& s, const rt::RunResult& r) {
  std::string o =
      fmt::format("Table 1 ({}, policy {}, {} timing; N_total = {}/T = {})\n", s.name,
                  s.trigger.policy, core::to_string(s.trigger.timing),
                  r.divergence ? fmt::format("{:.3f} s simulated before divergence", r.end_time)
                               : std::string("duration"),
                  r.total_samples);
  o += fmt::format("  {:<8} {:>22} {:>20} {:>22} {:>14}\n", "Vehicle", "Self-triggered updates",
                   "Continuous updates", "Triggering ratio %", "Reduction %");
  o += fmt::format("  {:<8} {:>22} {:>20} {:>22} {:>14}\n", "", "(N_trigger)", "(N_total)",
                   "(N_trigger/N_total)", "(paper's col.)");
  for (std::size_t i = 0; i < r.triggers.size(); ++i) {
    const double ratio =
        100.0 * static_cast<double>(r.triggers[i]) / static_cast<double>(r.total_samples);
    o += fmt::format("  {:<8} {:>22} {:>20} {:>22.2f} {:>14.2f}\n", fmt::format("AV{}", i + 1),
                     r.triggers[i], r.total_samples, ratio, 100.0 - ratio);
  }
  return o;
}

std::string format_tracking(const core::Scenario& s, const rt::PlatoonMetrics& m) {
  std::string o = fmt::format(
      "Tracking (after t_settle = {} s; AV1's longitudinal error is to the reference, "
      "the others' to their predecessor's spacing)\n",
      core::settle_time(s));
  o += fmt::format("  {:<8} {:>13} {:>13} {:>15} {:>13} {:>15} {:>13} {:>11}\n", "Vehicle",
                   "RMS long. m", "max long. m", "lat. settle s", "min gap m", "max |p-p^| m",
                   "peak |u_x|", "peak |u_y|");
  for (std::size_t i = 0; i < m.vehicles.size(); ++i) {
    const auto& v = m.vehicles[i];
    const std::string settle =
        v.lateral_settled ? fmt::format("{:.3f}", v.lateral_settling_time) : "never";
    const std::string gap = i == 0 ? "-" : fmt::format("{:.3f}", v.min_spacing);
    o += fmt::format("  {:<8} {:>13.4f} {:>13.4f} {:>15} {:>13} {:>15.4f} {:>13.3f} {:>11.3f}\n",
                     fmt::format("AV{}", i + 1), v.rms_long_error, v.max_long_error, settle, gap,
                     v.max_observer_error, v.peak_u[0], v.peak_u[1]);
  }
  o += fmt::format(
      "  min pairwise distance {:.3f} m (AV{}-AV{} at t = {:.3f} s); max observer error over the "
      "whole run {:.3f} m\n",
      m.min_pairwise_distance, m.min_pair[0], m.min_pair[1], m.min_pairwise_time,
      std::accumulate(m.vehicles.begin(), m.vehicles.end(), 0.0,
                      [](double a, const rt::VehicleMetrics& v) {
                        return std::max(a, v.max_observer_error_all);
                      }));
  return o;
}

std::string format_intervals(const rt::PlatoonMetrics& m) {
  std::string o =
      "Inter-event intervals (consecutive triggers; the open interval after the last one "
      "excluded)\n";
  o += fmt::format("  {:<8} {:>12} {:>12} {:>12} {:>10} {:>14} {:>16}\n", "Vehicle", "min ms",
                   "median ms", "max ms", "T_max caps", "min at t s", "max hold ratio");
  for (std::size_t i = 0; i < m.vehicles.size(); ++i) {
    const auto& v = m.vehicles[i];
    o += fmt::format("  {:<8} {:>12.4f} {:>12.4f} {:>12.4f} {:>10} {:>14.4f} {:>16.3f}\n",
                     fmt::format("AV{}", i + 1), 1e3 * v.min_interval, 1e3 * v.median_interval,
                     1e3 * v.max_interval, v.t_max_caps, v.min_interval_time, v.max_rho);
  }
  return o;
}

json realtime_json(const rt::RealtimeReport& r) {
  auto lat = [](const rt::LatencySummary& l) {
    return json{{"p50_ns", l.p50},
                {"p99_ns", l.p99},
                {"max_ns", l.max},
                {"mean_ns", l.mean},
                {"count", l.count}};
  };
  // Non-empty bins only, as [lower edge ns, count]; the overflow bin separately.
  auto histogram = [](const rt::Histogram& h) {
    json bins = json::array();
    for (std::size_t b = 0; b + 1 < h.bins().size(); ++b)
      if (h.bins()[b] != 0)
        bins.push_back({static_cast<std::int64_t>(b) * h.width_ns(), h.bins()[b]});
    return json{{"bin_width_ns", h.width_ns()},
                {"bins", bins},
                {"overflow_from_ns", static_cast<std::int64_t>(h.bins().size() - 1) * h.width_ns()},
                {"overflow", h.bins().back()}};
  };
  json by_kind = json::object();
  for (std::size_t k = 0; k < r.kinds.size() && k < r.lateness_by_kind.size(); ++k)
    if (r.lateness_by_kind[k].count() != 0) by_kind[r.kinds[k]] = histogram(r.lateness_by_kind[k]);
  const rt::RealtimeOptions& o = r.options;
  return json{{"speed", o.speed},
              {"options",
               {{"rt_priority", o.priority},
                {"mlock", o.lock_memory},
                {"cpu", o.cpu},
                {"spin_us", o.spin_us}}},
              {"warnings", r.warnings},
              {"lateness", lat(r.lateness.summary())},
              {"trigger_compute", lat(r.compute.summary())},
              {"trigger_integration", lat(r.integration.summary())},
              {"trigger_sinks", lat(r.sinks.summary())},
              {"deadline_misses", r.deadline_misses},
              {"histograms",
               {{"lateness_by_kind", by_kind},
                {"trigger_compute", histogram(r.compute)},
                {"trigger_integration", histogram(r.integration)},
                {"trigger_sinks", histogram(r.sinks)}}}};
}

json summary_json(const core::Scenario& s, const std::string& scenario_yaml, const rt::RunResult& r,
                  const rt::PlatoonMetrics& m) {
  json j;
  j["scenario"] = s.name;
  j["scenario_yaml"] = scenario_yaml;
  j["fingerprint"] = hex64(r.fingerprint);
  j["policy"] = s.trigger.policy;
  j["timing"] = std::string(core::to_string(s.trigger.timing));
  j["integrator"] = s.integrator.kind;
  j["duration"] = s.duration;
  // "complete", or "diverged": the run stopped early and every number below covers [0, end_time]
  // only (docs/scenario-format.md, outputs).
  j["status"] = r.divergence ? "diverged" : "complete";
  j["end_time"] = r.end_time;
  if (r.divergence)
    j["divergence"] = {{"vehicle", fmt::format("AV{}", r.divergence->vehicle)},
                       {"signal", r.divergence->signal},
                       {"value", finite_or_null(r.divergence->value)},
                       {"value_text", fmt::format("{}", r.divergence->value)},
                       {"t", r.divergence->t},
                       {"last_events", r.divergence->last_events},
                       {"message", r.divergence->message()}};
  j["N_total"] = r.total_samples;
  j["events"] = r.events;
  j["channel"] = {{"sent", r.channel.sent},
                  {"delivered", r.channel.delivered},
                  {"dropped", r.channel.dropped},
                  {"stale", r.channel.stale},
                  {"lost_to_faults", r.channel.faulted}};
  j["integrator_stats"] = {{"steps", r.integrator.steps},
                           {"rhs_evals", r.integrator.rhs_evals},
                           {"reinits", r.integrator.reinits}};
  json vs = json::array();
  for (std::size_t i = 0; i < m.vehicles.size(); ++i) {
    const auto& v = m.vehicles[i];
    const double ratio =
        100.0 * static_cast<double>(r.triggers[i]) / static_cast<double>(r.total_samples);
    vs.push_back(
        {{"vehicle", fmt::format("AV{}", i + 1)},
         {"triggers", r.triggers[i]},
         {"triggering_ratio_percent", ratio},
         {"reduction_percent", 100.0 - ratio},
         {"rms_long_error", v.rms_long_error},
         {"max_long_error", v.max_long_error},
         {"max_lateral_error", v.max_lateral_error},
         {"lateral_settling_time",
          v.lateral_settled ? json(v.lateral_settling_time) : json(nullptr)},
         {"min_spacing", finite_or_null(v.min_spacing)},
         {"max_observer_error", v.max_observer_error},
         {"max_observer_error_whole_run", v.max_observer_error_all},
         {"peak_u", {v.peak_u[0], v.peak_u[1]}},
         {"interval_min", finite_or_null(v.min_interval)},
         {"interval_min_at", v.min_interval_time},
         {"interval_median", v.median_interval},
         {"interval_max", v.max_interval},
         {"t_max_caps", v.t_max_caps},
         {"hold_error_ratio_max", v.max_rho},
         {"hold_error_ratio_max_at", v.max_rho_time},
         {"hold_error_violation_fraction",
          v.samples ? static_cast<double>(v.rho_violations) / static_cast<double>(v.samples)
                    : 0.0}});
  }
  j["vehicles"] = vs;
  j["min_pairwise_distance"] = finite_or_null(m.min_pairwise_distance);
  j["min_pairwise_at"] = m.min_pairwise_time;
  j["min_pair"] = {fmt::format("AV{}", m.min_pair[0]), fmt::format("AV{}", m.min_pair[1])};
  j["spacing_reversed"] = m.spacing_reversed;
  if (r.realtime.enabled) {
    json rt = realtime_json(r.realtime);
    rt.erase("histograms");  // realtime.json has them
    j["realtime"] = rt;
  }
  return j;
}

namespace {
struct CompareStats {
  double ratio, rms, rho, frac, tau;
  std::uint64_t triggers;
};
CompareStats stats_of(const rt::RunResult& r, const rt::PlatoonMetrics& m) {
  CompareStats c{0, 0, 0, 0, INFINITY, 0};
  std::uint64_t viol = 0, samples = 0;
  for (std::size_t i = 0; i < m.vehicles.size(); ++i) {
    const auto& v = m.vehicles[i];
    c.triggers += r.triggers[i];
    c.rms = std::max(c.rms, v.rms_long_error);
    c.rho = std::max(c.rho, v.max_rho);
    c.tau = std::min(c.tau, v.min_interval);
    viol += v.rho_violations;
    samples += v.samples;
  }
  c.ratio = 100.0 * static_cast<double>(c.triggers) /
            static_cast<double>(r.total_samples * static_cast<std::int64_t>(r.triggers.size()));
  c.frac = samples ? 100.0 * static_cast<double>(viol) / static_cast<double>(samples) : 0.0;
  return c;
}
}  // namespace

std::string format_compare(const core::Scenario& s, const std::vector<CompareRow>& rows) {
  std::string o = fmt::format(
      "Policy comparison ({}, {} timing; ratio = all triggers / (N × N_total); RMS = worst "
      "vehicle's longitudinal error after t_settle; rho = |u - u_bar| / (s_sigma|u| + s_D) "
      "at sample instants, CLAIMS C2)\n",
      s.name, core::to_string(s.trigger.timing));
  // The policy column is as wide as the longest name (a policy of yours may be long).
  std::size_t w = 12;
  for (const auto& row : rows) w = std::max(w, row.policy.size());
  o += fmt::format("  {:<{}} {:>10} {:>10} {:>12} {:>10} {:>12} {:>13}\n", "policy", w, "triggers",
                   "ratio %", "RMS long. m", "max rho", "rho>1 %", "min tau ms");
  for (const auto& row : rows) {
    const CompareStats c = stats_of(row.result, row.metrics);
    o += fmt::format("  {:<{}} {:>10} {:>10.2f} {:>12.4f} {:>10.3f} {:>12.3f} {:>13.4f}\n",
                     row.policy, w, c.triggers, c.ratio, c.rms, c.rho, c.frac, 1e3 * c.tau);
  }
  return o;
}

json compare_json(const core::Scenario& s, const std::vector<CompareRow>& rows) {
  json j;
  j["scenario"] = s.name;
  j["timing"] = std::string(core::to_string(s.trigger.timing));
  json arr = json::array();
  for (const auto& row : rows) {
    const CompareStats c = stats_of(row.result, row.metrics);
    arr.push_back({{"policy", row.policy},
                   {"status", row.result.divergence ? "diverged" : "complete"},
                   {"triggers", c.triggers},
                   {"triggering_ratio_percent", c.ratio},
                   {"rms_long_error_worst", c.rms},
                   {"hold_error_ratio_max", c.rho},
                   {"hold_error_violation_percent", c.frac},
                   {"min_inter_event_time", finite_or_null(c.tau)},
                   {"fingerprint", hex64(row.result.fingerprint)}});
  }
  j["policies"] = arr;
  return j;
}

}  // namespace platoon::io
