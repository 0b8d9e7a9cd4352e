// `self`: the paper's self-triggered rule (docs/model.md §9, paper eq. (4)). At t_k the vehicle
// extrapolates the slope u̇̂(t_k) of the ideal control and schedules the instant at which the
// hold error would reach its threshold, t_{k+1} = t_k + min over axes of
// min{(s_σ|u_a| + s_D)/max(|u̇̂_a|, s_Λ), T_max}. Nothing is checked in between, so the bound
// |u(t_k) − ū(t)| ≤ s_σ|u(t_k)| + s_D that the proof assumes is not guaranteed (docs/model.md
// errata 4): C2 is reported, not asserted.
#include "builtin.hpp"

namespace platoon::core {

namespace {

class SelfTrigger final : public TriggerPolicy {
 public:
  std::string_view name() const noexcept override { return "self"; }
  std::string_view summary() const noexcept override {
    return "the paper's self-trigger rule, eq. (4): the next instant from the slope of u_bar";
  }
  bool needs_control_derivative() const noexcept override { return true; }
  NextTrigger next_trigger(const TriggerInstant& k) const noexcept override {
    const TriggerDecision d = self_trigger_interval(k.params, k.u, k.u_dot);
    return {d.interval, d.term, true};
  }
  // The rule never schedules an interval below τ_rule (docs/claims.md C1); `sampled` timing
  // rounds it down to the sample grid, at least one period.
  ZenoBound zeno_bound(const ZenoInputs& in) const override {
    const double bound = in.params.timing == TriggerTiming::sampled
                             ? in.T * static_cast<double>(sampled_steps(in.tau_rule, in.T))
                             : in.tau_rule;
    return {bound, "tau_rule"};
  }
  bool keeps_hold_error_bound() const noexcept override { return false; }
};

}  // namespace

std::unique_ptr<TriggerPolicy> make_self_trigger_policy() {
  return std::make_unique<SelfTrigger>();
}

}  // namespace platoon::core
