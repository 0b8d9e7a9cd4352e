#include "platoon/proofs_numeric/verification.hpp"

#include <algorithm>

namespace platoon::proofs {

Report verify_scenario(const core::Scenario& s, const rt::ExecutorOptions& opts,
                       const std::vector<std::string>& also) {
  for (const auto& id : also) claim(id);  // an unknown id fails before the run
  rt::Executor ex(s, opts);
  rt::Recorder rec;
  rt::MetricsSink metrics;
  rt::SinkList sinks;
  sinks.add(rec);
  sinks.add(metrics);
  Report rep;
  rep.result = ex.run(sinks);
  const core::Topology topology =
      core::Topology::build(s.topology, static_cast<int>(s.vehicles.size()));
  const RunRecord rr{s, ex.model(), topology, rec.recording(), metrics.metrics()};
  for (const Claim* c : claims().all()) {
    if (!c->by_default() && std::find(also.begin(), also.end(), c->name()) == also.end()) continue;
    ClaimOutcome o{c, c->check(rr)};
    rep.verdicts.insert(rep.verdicts.end(), o.result.verdicts.begin(), o.result.verdicts.end());
    rep.claims.push_back(std::move(o));
  }
  return rep;
}

}  // namespace platoon::proofs
