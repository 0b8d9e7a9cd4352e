// A worked example of a trigger policy defined outside the framework (docs/extending.md): the
// relative-threshold event trigger of Tabuada (IEEE TAC 2007). At every sample instant the
// vehicle triggers when the hold error has reached a fraction σ of the held input on some axis,
//   |u_a(t_k) − ū_a(t)| ≥ σ |u_a(t_k)|,   σ = trigger.relative.sigma (a constant it declares),
// i.e. `event` without the absolute term s_D. Nothing is scheduled between checks.
//
// The whole policy is this file plus its registration line at the bottom; linked into a binary
// (examples/CMakeLists.txt builds `platoon_examples`, the CLI with it), it is known to the
// scenario schema (`trigger.policy: relative-threshold`), `--policy`, `--compare`, `verify`,
// the help and the benchmarks.
#include <cmath>

#include "platoon/core/scenario.hpp"
#include "platoon/core/trigger_policy.hpp"

namespace {

using namespace platoon::core;

// Its own constant, declared once: the schema, `--set trigger.relative.sigma=0.2`, the range
// check and `platoon parameters` come from this line.
constexpr Parameter kSigma[] = {
    {"sigma", ParameterKind::number, {0.1}, 0, 1, true, true, "", "relative threshold sigma"},
};
constexpr ParameterBlock kBlocks[] = {{"trigger", "relative", kSigma}};

class RelativeThreshold final : public TriggerPolicy {
 public:
  std::string_view name() const noexcept override { return "relative-threshold"; }
  std::string_view summary() const noexcept override {
    return "example: event trigger when |u - u_bar| >= sigma|u| at a sample instant "
           "(sigma: trigger.relative.sigma)";
  }
  std::span<const ParameterBlock> parameter_blocks() const noexcept override { return kBlocks; }
  // The run's copy of σ, which check() reads in the TriggerParams it is given.
  void configure(const Scenario& s, TriggerParams& p) const override {
    p.constants[0] = s.parameters.number("trigger.relative.sigma");
  }
  // Only checks end an interval.
  NextTrigger next_trigger(const TriggerInstant&) const noexcept override {
    return {NAN, TriggerTerm::event, true};
  }
  bool checks_at_samples() const noexcept override { return true; }
  std::optional<TriggerTerm> check(const TriggerParams& p, const double* u,
                                   const double* u_bar) const noexcept override {
    for (int a = 0; a < 2; ++a)
      if (std::fabs(u[a] - u_bar[a]) >= p.constants[0] * std::fabs(u[a])) return TriggerTerm::event;
    return std::nullopt;
  }
  // Checked at sample instants only, so no two triggers are closer than T (C1). Near u = 0 the
  // threshold vanishes and it triggers at every sample: the well-known cost of a purely
  // relative rule, which s_D removes.
  ZenoBound zeno_bound(const ZenoInputs& in) const override {
    return {in.T, "T (checks at sample instants)"};
  }
  // |u − ū| < σ|u| ≤ s_σ|u| + s_D wherever it did not trigger, and 0 where it did, as long as
  // σ ≤ s_σ (both 0.1 by default): C2, which holds every policy to the scenario's s_σ and s_D,
  // is asserted, and fails, rightly, for a σ above s_σ.
  bool keeps_hold_error_bound() const noexcept override { return true; }
};

}  // namespace

PLATOON_REGISTER_TRIGGER_POLICY(RelativeThreshold);
