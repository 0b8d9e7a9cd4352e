// C1 Zeno-freedom (docs/claims.md C1): a strictly positive minimum inter-event time, held
// against the trigger policy's own lower bound (TriggerPolicy::zeno_bound: τ_rule for the
// self-triggered rules, T_p, T), with τ_proof = min_k (s_σ|u(t_k)| + s_D)/Υ reported beside it.
#include "builtin.hpp"
#include "platoon/core/trigger_policy.hpp"
#include "platoon/proofs_numeric/certified_loop.hpp"
#include "platoon/proofs_numeric/certified_zeno.hpp"
#include "platoon/proofs_numeric/numerics.hpp"

namespace platoon::proofs {

namespace {

class C1Zeno final : public Claim {
 public:
  std::string_view name() const noexcept override { return "C1"; }
  std::string_view title() const noexcept override {
    return "Zeno-freedom: a strictly positive minimum inter-event time";
  }
  std::string_view scope() const noexcept override {
    return "asserted: min interval > 0 and >= the policy's bound (tau_rule, T_p or T); "
           "tau_proof reported";
  }
  bool explain_always() const noexcept override { return true; }
  // Under a policy with no events (`continuous`) there are no intervals and no holds.
  bool applies_to_scenario(const core::Scenario& s) const override {
    return !core::trigger_policy(s.trigger.policy).continuous();
  }

  ClaimResult check(const RunRecord& r) const override {
    core::TriggerParams tp = r.scenario.trigger;
    const core::TriggerPolicy& policy = core::trigger_policy(tp.policy);
    policy.configure(r.scenario, tp);  // the policy's own constants, as the run had them
    const double T = r.scenario.measurement.T;
    // A bound proved for every run of this loop, where one is known (Tabuada's τ on his loop):
    // the intervals are held to it instead, and a verdict that keeps it is certified.
    std::optional<CertifiedZenoBound> proved = certified_zeno_bound(r.scenario, r.certify_step);
    std::string refused;  // asked, and not certifiable: why
    if (proved && !proved->not_certifiable.empty()) {
      refused = proved->not_certifiable;
      proved.reset();
    }
    ClaimResult out;
    for (std::size_t i = 0; i < r.rec.triggers.size(); ++i) {
      const auto& trig = r.rec.triggers[i];
      double measured = kInf;  // over every interval
      double bounded = kInf, bounded_at = NAN, excluded_min = kInf, udot_max = 0;
      std::size_t bounded_n = 0, excluded_n = 0;
      std::string excluded_terms;
      for (const auto& t : trig) {
        for (int a = 0; a < 2; ++a)
          if (!std::isnan(t.u_dot[a])) udot_max = std::max(udot_max, std::fabs(t.u_dot[a]));
        if (std::isnan(t.since_last)) continue;
        measured = std::min(measured, t.since_last);
        if (policy.bound_applies(t.ended_by)) {
          ++bounded_n;
          if (t.since_last < bounded) bounded = t.since_last, bounded_at = t.t;
        } else {
          ++excluded_n;
          excluded_min = std::min(excluded_min, t.since_last);
          const std::string term(core::to_string(t.ended_by));
          if (excluded_terms.find(term) == std::string::npos)
            excluded_terms += (excluded_terms.empty() ? "" : "/") + term;
        }
      }
      // τ_rule = min(s_D / max(Ū̇, s_Λ), T_max): the rule's own floor.
      const double tau_rule = std::min(tp.s_D / std::max(udot_max, tp.s_Lambda), tp.T_max);
      // τ_proof = min_k (s_σ|u(t_k)| + s_D) / Υ with Υ the observed sup |dū/dt|.
      const Upsilon ups = estimate_upsilon(r.rec.samples[i], r.rec.arrivals[i]);
      double tau_proof = kInf;
      for (const auto& t : trig)
        for (int a = 0; a < 2; ++a)
          if (ups.value[a] > 0)
            tau_proof = std::min(tau_proof, core::hold_threshold(tp, t.u[a]) / ups.value[a]);

      core::ZenoBound zb = policy.zeno_bound({tp, T, tau_rule, tau_proof});
      if (proved) {
        const bool own = i < proved->vehicle_bound.size();
        zb = {own ? proved->vehicle_bound[i] : proved->bound,
              own ? proved->vehicle_basis[i] : proved->basis};
      }
      std::string basis = zb.basis;
      if (excluded_n > 0) {
        std::size_t below = 0;
        for (const auto& t : trig)
          if (!std::isnan(t.since_last) && !policy.bound_applies(t.ended_by) &&
              t.since_last < tau_proof)
            ++below;
        basis = fmt::format(
            "{} for the {} intervals it bounds; {} intervals ended by {}, min {:.4g} s, {} of "
            "them shorter than tau_proof (not bounded by the policy)",
            zb.basis, bounded_n, excluded_n, excluded_terms, excluded_min, below);
      }
      // 1 ns: continuous-timing trigger instants are rounded to integer nanoseconds.
      Verdict vd = make_verdict(name(), "min inter-event time [s]", static_cast<int>(i + 1),
                                bounded, Sense::at_least, zb.bound, 1e-9);
      vd.require(measured > 0);
      vd.certified = proved.has_value() && vd.pass && excluded_n == 0;
      vd.time = bounded_at;
      vd.detail = fmt::format(
          "bound = {}; tau_rule = {:.4g} s (max |udot| = {:.4g}), tau_proof = {:.4g} s (Upsilon = "
          "{:.4g}, {:.4g}; {} jump intervals excluded)",
          basis, tau_rule, udot_max, tau_proof, ups.value[0], ups.value[1], ups.jumps);
      if (proved) {
        vd.certified_value = zb.bound;
        // The run is one of the loop's: an interval below a bound proved for all of them says
        // the proof or the run is wrong (docs/certification.md).
        if (bounded < zb.bound - 1e-9)
          vd.detail +=
              "; AN INTERVAL IS BELOW ITS CERTIFIED BOUND: the proof, the run's integration "
              "error or a bug (docs/certification.md)";
      }
      if (!refused.empty()) add_not_certifiable(vd, refused);
      out.verdicts.push_back(std::move(vd));
      out.details.push_back(
          DetailRecord{}
              .add("vehicle", fmt::format("AV{}", i + 1))
              .add("min_interval", measured)
              .add("tau_rule", tau_rule)
              .add("tau_proof", tau_proof)
              .add("max_abs_udot", udot_max)
              .add("upsilon", std::vector<double>{ups.value[0], ups.value[1]})
              .add("jump_intervals_excluded", static_cast<std::int64_t>(ups.jumps)));
    }
    return out;
  }
};

}  // namespace

std::unique_ptr<Claim> make_c1_claim() {
  return std::make_unique<C1Zeno>();
}

}  // namespace platoon::proofs
