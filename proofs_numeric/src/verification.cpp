#include "platoon/proofs_numeric/verification.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>

#include "platoon/core/error.hpp"

namespace platoon::proofs {

double recording_bytes(const core::Scenario& s) {
  return (s.duration / s.measurement.T + 1) * static_cast<double>(s.vehicles.size()) *
         static_cast<double>(sizeof(rt::SampleRow));
}

namespace {

// The run and the claims `wanted` selects among those that apply to the scenario.
Report verify_selected(const core::Scenario& s, const rt::ExecutorOptions& opts,
                       const std::function<bool(const Claim&)>& wanted,
                       const std::vector<double>& omegas, double certify_step) {
  if (recording_bytes(s) > kMaxRecordingBytes)
    throw core::InputError(
        "duration", fmt::format("verify records every sample instant: {:.1f} GiB for {} vehicles "
                                "over {} s at T = {} s, more than {:.0f} GiB; shorten the run, "
                                "lengthen measurement.T or use fewer vehicles",
                                recording_bytes(s) / (1 << 30), s.vehicles.size(), s.duration,
                                s.measurement.T, kMaxRecordingBytes / (1 << 30)));
  rt::Executor ex(s, opts);
  rt::Recorder rec;
  rt::MetricsSink metrics;
  rt::SinkList sinks;
  sinks.add(rec);
  sinks.add(metrics);
  Report rep;
  rep.result = ex.run(sinks);
  if (rep.result.divergence) {
    // Nothing after the divergence exists to check: every claim fails, saying why.
    const rt::Divergence& d = *rep.result.divergence;
    for (const Claim* c : claims().all()) {
      if (!wanted(*c)) continue;
      if (!c->applies_to(*ex.model().family) || !c->applies_to_scenario(s)) continue;
      Verdict v = make_verdict(c->name(), "not checked: the run diverged", d.vehicle, d.t,
                               Sense::at_least, s.duration);
      v.time = d.t;
      v.detail = d.message();
      ClaimOutcome o{c, {}};
      o.result.verdicts.push_back(v);
      rep.verdicts.push_back(v);
      rep.claims.push_back(std::move(o));
    }
    return rep;
  }
  const core::Topology topology =
      core::Topology::build(s.topology, static_cast<int>(s.vehicles.size()));
  const RunRecord rr{s,      ex.model(),  topology, rec.recording(), metrics.metrics(),
                     omegas, certify_step};
  for (const Claim* c : claims().all()) {
    if (!wanted(*c)) continue;
    if (!c->applies_to(*ex.model().family) || !c->applies_to_scenario(s)) continue;
    ClaimOutcome o{c, c->check(rr)};
    rep.verdicts.insert(rep.verdicts.end(), o.result.verdicts.begin(), o.result.verdicts.end());
    rep.claims.push_back(std::move(o));
  }
  return rep;
}

bool listed(const std::vector<std::string>& ids, std::string_view id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

}  // namespace

Report verify_scenario(const core::Scenario& s, const rt::ExecutorOptions& opts,
                       const std::vector<std::string>& also, const std::vector<double>& omegas,
                       double certify_step) {
  for (const auto& id : also) claim(id);  // an unknown id fails before the run
  return verify_selected(
      s, opts, [&](const Claim& c) { return c.by_default() || listed(also, c.name()); }, omegas,
      certify_step);
}

Report verify_claims(const core::Scenario& s, const std::vector<std::string>& only,
                     const rt::ExecutorOptions& opts) {
  for (const auto& id : only) claim(id);
  return verify_selected(
      s, opts, [&](const Claim& c) { return listed(only, c.name()); }, {}, 0.0);
}

}  // namespace platoon::proofs
