// `self+guard` (ours, beyond the paper; docs/model.md §9): `self`, plus an early trigger at a
// sample instant where the hold error has already reached the threshold. It restores at sample
// instants the bound the proof assumes, so C2 is asserted.
#include "builtin.hpp"

namespace platoon::core {

namespace {

class SelfGuardTrigger final : public TriggerPolicy {
 public:
  std::string_view name() const noexcept override { return "self+guard"; }
  std::string_view summary() const noexcept override {
    return "self, plus an early trigger at a sample instant where the hold error reached its "
           "threshold";
  }
  bool needs_control_derivative() const noexcept override { return true; }
  NextTrigger next_trigger(const TriggerInstant& k) const noexcept override {
    const TriggerDecision d = self_trigger_interval(k.params, k.u, k.u_dot);
    return {d.interval, d.term, true};
  }
  bool checks_at_samples() const noexcept override { return true; }
  std::optional<TriggerTerm> check(const TriggerParams& p, const double* u,
                                   const double* u_bar) const noexcept override {
    if (hold_error_reached(p, u, u_bar)) return TriggerTerm::guard;
    return std::nullopt;
  }
  // Intervals the rule set respect τ_rule. A guard trigger fires at the first sample instant
  // after the hold error crossed its threshold, which a packet arrival (a jump of q_i, hence of
  // ū) can do at once: no positive bound holds for those, only > 0 and at most one guard per
  // sample period (no accumulation). C1 reports them beside the bound, not hidden.
  ZenoBound zeno_bound(const ZenoInputs& in) const override { return {in.tau_rule, "tau_rule"}; }
  bool bound_applies(TriggerTerm ended_by) const noexcept override {
    return ended_by != TriggerTerm::guard;
  }
  bool keeps_hold_error_bound() const noexcept override { return true; }
};

}  // namespace

std::unique_ptr<TriggerPolicy> make_self_guard_trigger_policy() {
  return std::make_unique<SelfGuardTrigger>();
}

}  // namespace platoon::core
