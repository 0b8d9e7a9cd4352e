#pragma once
// The shared parts of every trigger policy (docs/model.md §9): the constants, the hold
// threshold, the self-trigger rule (paper eq. (4)) and `sampled` rounding. All policies share
// the hold law u(t) = u(t_k) on [t_k, t_{k+1}) (paper eq. (3)); they differ in how t_{k+1} is
// chosen, which each states in its own file under core/src/trigger_policies/ (trigger_policy.hpp).
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "platoon/core/names.hpp"

namespace platoon::core {

enum class TriggerTiming : std::uint8_t { continuous, sampled };
template <>
struct EnumNames<TriggerTiming> {
  static constexpr std::pair<TriggerTiming, std::string_view> values[] = {
      {TriggerTiming::continuous, "continuous"}, {TriggerTiming::sampled, "sampled"}};
};

// Which term set an interval; reported per trigger in events.csv.
enum class TriggerTerm : std::uint8_t {
  rule,            // (s_σ|u| + s_D)/|u̇̂| with |u̇̂| ≥ s_Λ, below T_max
  s_lambda_floor,  // (s_σ|u| + s_D)/s_Λ: |u̇̂| < s_Λ
  t_max_cap,       // T_max
  guard,           // self+guard: early trigger because the hold error reached the threshold
  periodic,        // T_p
  event,           // event-triggered: the hold error reached the threshold
  start,           // the trigger every vehicle makes at t = 0
};
template <>
struct EnumNames<TriggerTerm> {
  static constexpr std::pair<TriggerTerm, std::string_view> values[] = {
      {TriggerTerm::rule, "rule"},           {TriggerTerm::s_lambda_floor, "s_lambda_floor"},
      {TriggerTerm::t_max_cap, "t_max_cap"}, {TriggerTerm::guard, "guard"},
      {TriggerTerm::periodic, "periodic"},   {TriggerTerm::event, "event"},
      {TriggerTerm::start, "start"}};
};

struct TriggerParams {
  std::string policy = "self";  // a name in the trigger-policy registry (trigger_policy.hpp)
  TriggerTiming timing = TriggerTiming::continuous;
  double s_sigma = 0.1;   // ∈ (0, 1)
  double s_D = 0.05;      // m/s²
  double s_Lambda = 1.0;  // m/s³
  double T_max = 0.2;     // s
  double T_p = 0.001;     // periodic period, s
  // The policy's own constants, at most 4 (TriggerPolicy::configure, from the parameters it
  // declares);
  // not part of the scenario's `trigger` group, which holds the shared ones above.
  std::array<double, 4> constants{};
  bool operator==(const TriggerParams&) const = default;
};

struct TriggerDecision {
  double interval = 0.0;  // s, before `sampled` rounding
  TriggerTerm term = TriggerTerm::rule;
  int axis = 0;  // the axis whose term was smallest
};

// The threshold s_σ|u(t_k)| + s_D of the hold error (paper eq. (15)).
constexpr double hold_threshold(const TriggerParams& p, double u) noexcept {
  return p.s_sigma * (u < 0 ? -u : u) + p.s_D;
}

// Self-trigger rule, paper eq. (4): min over axes of min{(s_σ|u_a| + s_D)/max(|u̇̂_a|, s_Λ), T_max}.
TriggerDecision self_trigger_interval(const TriggerParams& p, const double u[2],
                                      const double u_dot[2]) noexcept;

// True when |u_a − ū_a| ≥ s_σ|u_a| + s_D on some axis (event policy and the guard).
bool hold_error_reached(const TriggerParams& p, const double u[2], const double u_bar[2]) noexcept;

// `sampled` timing: the number of sample periods to the next trigger,
// max(1, floor(Δ/T + 1e-9)) (docs/model.md §9 conventions).
std::int64_t sampled_steps(double interval, double T) noexcept;

}  // namespace platoon::core
