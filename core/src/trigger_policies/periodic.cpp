// `periodic`: time-triggered every T_p (docs/model.md §9; T_p = T is the paper's "continuous"
// column). The interval is exact: `timing` does not apply.
#include "builtin.hpp"

namespace platoon::core {

namespace {

class PeriodicTrigger final : public TriggerPolicy {
 public:
  std::string_view name() const noexcept override { return "periodic"; }
  std::string_view summary() const noexcept override { return "time-triggered every T_p"; }
  NextTrigger next_trigger(const TriggerInstant& k) const noexcept override {
    return {k.params.T_p, TriggerTerm::periodic, false};
  }
  ZenoBound zeno_bound(const ZenoInputs& in) const override { return {in.params.T_p, "T_p"}; }
  bool keeps_hold_error_bound() const noexcept override { return false; }
};

}  // namespace

std::unique_ptr<TriggerPolicy> make_periodic_trigger_policy() {
  return std::make_unique<PeriodicTrigger>();
}

}  // namespace platoon::core
