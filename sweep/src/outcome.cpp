#include "platoon/sweep/outcome.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <map>

#include "platoon/io/report.hpp"
#include "platoon/proofs_numeric/verification.hpp"
#include "platoon/rt_executor/executor.hpp"
#include "platoon/rt_executor/metrics.hpp"

namespace platoon::sweep {

using nlohmann::json;

namespace {

// A drawn value as written: a number when it reads as one, else its text (a policy name).
json value_json(const std::string& v) {
  double x = 0;
  const auto r = std::from_chars(v.data(), v.data() + v.size(), x);
  if (r.ec == std::errc() && r.ptr == v.data() + v.size() && std::isfinite(x)) return x;
  return v;
}

// What every line holds: the case, its draws and the run (claims are added by the caller).
json run_line(const Case& c, const rt::RunResult& r) {
  json l;
  l["index"] = c.index;
  l["seed"] = io::hex64(c.seed);
  l["params"] = params_json(c);
  l["fingerprint"] = io::hex64(r.fingerprint);
  l["events"] = r.events;
  l["status"] = r.divergence ? "diverged" : "ok";
  if (r.divergence) l["divergence"] = r.divergence->message();
  json ratio = json::array();
  for (const std::uint64_t n : r.triggers)
    ratio.push_back(r.total_samples > 0
                        ? 100.0 * static_cast<double>(n) / static_cast<double>(r.total_samples)
                        : 0.0);
  l["triggering_ratio_percent"] = ratio;
  return l;
}

// `mode: metrics`: the run with the metrics sink alone. min_inter_event_time and max_long_error
// are the metrics' (the same numbers C1 and C3 measure from the recording: tested).
Outcome metrics_case(const Case& c) {
  rt::Executor ex(c.scenario);
  rt::MetricsSink sink(/*hold_error=*/false);
  const rt::RunResult r = ex.run(sink);
  Outcome o;
  o.line = run_line(c, r);
  double min_interval = INFINITY, max_long = 0;
  for (const rt::VehicleMetrics& v : sink.metrics().vehicles) {
    min_interval = std::min(min_interval, v.min_interval);
    max_long = std::max(max_long, v.max_long_error);
  }
  o.line["claims"] = json::object();
  o.line["min_inter_event_time"] = io::finite_or_null(min_interval);
  o.line["max_long_error"] = max_long;
  o.failed = r.divergence.has_value();
  return o;
}

}  // namespace

Outcome run_case(const SweepSpec& spec, const Case& c) {
  const auto t0 = std::chrono::steady_clock::now();
  if (spec.metrics_only) {
    Outcome o = metrics_case(c);
    o.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return o;
  }
  std::vector<std::string> also;
  for (const std::string& id : spec.claims)
    if (!proofs::claim(id).by_default()) also.push_back(id);
  const proofs::Report rep = proofs::verify_scenario(c.scenario, {}, also, {}, spec.certify_step);
  Outcome o;
  o.line = run_line(c, rep.result);
  json& l = o.line;
  // Per claim: did every asserted verdict pass, and the worst margin (with where).
  json claims = json::object();
  std::map<std::string, double> worst;  // the smallest margin so far (NaN counts as −∞)
  double min_interval = INFINITY, max_long = 0, tightness = INFINITY;
  for (const proofs::Verdict& v : rep.verdicts) {
    if (!spec.claims.empty() &&
        std::find(spec.claims.begin(), spec.claims.end(), v.claim) == spec.claims.end())
      continue;
    json& cj = claims[v.claim];
    if (cj.is_null()) cj = {{"pass", true}, {"asserted", 0}, {"failed", 0}};
    if (v.claim == "C1" && std::isfinite(v.measured))
      min_interval = std::min(min_interval, v.measured);
    // A certified inter-event bound's tightness: measured over certified (≥ 1 when sound).
    if (v.claim == "C1" && v.certified && std::isfinite(v.measured) && v.certified_value > 0)
      tightness = std::min(tightness, v.measured / v.certified_value);
    if (v.claim == "C3" && v.axis == 0 && std::isfinite(v.measured))
      max_long = std::max(max_long, v.measured);
    if (!v.asserted) continue;
    cj["asserted"] = cj["asserted"].get<int>() + 1;
    if (!v.pass) {
      cj["failed"] = cj["failed"].get<int>() + 1;
      cj["pass"] = false;
      o.failed = true;
    }
    // Only where there are some (C1 on Tabuada's loop; bounds and C6 with `certify:`), so that
    // every other line is as it always was.
    if (v.certified && v.pass) cj["certified"] = cj.value("certified", 0) + 1;
    const double m = std::isnan(v.margin) ? -INFINITY : v.margin;
    const auto it = worst.find(v.claim);
    if (it == worst.end() || m < it->second) {
      worst[v.claim] = m;
      cj["worst_margin"] = io::finite_or_null(v.margin);
      cj["worst_vehicle"] = v.vehicle;
      cj["worst_what"] = v.what;
    }
  }
  l["claims"] = claims;
  if (rep.result.divergence) o.failed = true;
  l["min_inter_event_time"] = io::finite_or_null(min_interval);
  l["max_long_error"] = max_long;
  if (std::isfinite(tightness)) l["inter_event_tightness"] = tightness;  // only where certified
  o.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return o;
}

json params_json(const Case& c) {
  json params = json::object();
  for (const auto& [k, v] : c.drawn) params[k] = value_json(v);
  return params;
}

std::string line_text(const json& line) {
  return line.dump();
}

}  // namespace platoon::sweep
