// `event`: the event-triggered baseline (docs/model.md §9). Nothing is scheduled; the vehicle
// triggers at the first sample instant where |u(t_k) − ū(t)| ≥ s_σ|u(t_k)| + s_D, so the
// hold-error bound holds at sample instants (C2 asserted) and no interval is shorter than T.
#include "builtin.hpp"

namespace platoon::core {

namespace {

class EventTrigger final : public TriggerPolicy {
 public:
  std::string_view name() const noexcept override { return "event"; }
  std::string_view summary() const noexcept override {
    return "event-triggered: when the hold error reaches s_sigma|u| + s_D at a sample instant";
  }
  NextTrigger next_trigger(const TriggerInstant&) const noexcept override {
    return {NAN, TriggerTerm::event, true};
  }
  bool checks_at_samples() const noexcept override { return true; }
  std::optional<TriggerTerm> check(const TriggerParams& p, const double* u,
                                   const double* u_bar) const noexcept override {
    if (hold_error_reached(p, u, u_bar)) return TriggerTerm::event;
    return std::nullopt;
  }
  ZenoBound zeno_bound(const ZenoInputs& in) const override {
    return {in.T, "T (checks at sample instants)"};
  }
  bool keeps_hold_error_bound() const noexcept override { return true; }
};

}  // namespace

std::unique_ptr<TriggerPolicy> make_event_trigger_policy() {
  return std::make_unique<EventTrigger>();
}

}  // namespace platoon::core
