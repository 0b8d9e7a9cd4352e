#pragma once
// Trigger policies (MODEL.md §9). All share the hold law u(t) = u(t_k) on [t_k, t_{k+1})
// (paper eq. (3)); they differ in how t_{k+1} is chosen.
#include <cstdint>
#include <string_view>

namespace platoon::core {

enum class TriggerPolicy : std::uint8_t { self, periodic, event, self_guard };
enum class TriggerTiming : std::uint8_t { continuous, sampled };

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

std::string_view to_string(TriggerPolicy p) noexcept;
std::string_view to_string(TriggerTiming t) noexcept;
std::string_view to_string(TriggerTerm t) noexcept;

struct TriggerParams {
  TriggerPolicy policy = TriggerPolicy::self;
  TriggerTiming timing = TriggerTiming::continuous;
  double s_sigma = 0.1;   // ∈ (0, 1)
  double s_D = 0.05;      // m/s²
  double s_Lambda = 1.0;  // m/s³
  double T_max = 0.2;     // s
  double T_p = 0.001;     // periodic period, s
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
// max(1, floor(Δ/T + 1e-9)) (MODEL.md §9 conventions).
std::int64_t sampled_steps(double interval, double T) noexcept;

}  // namespace platoon::core
