#include "platoon/core/trigger.hpp"

#include <cmath>

namespace platoon::core {

TriggerDecision self_trigger_interval(const TriggerParams& p, const double u[2],
                                      const double u_dot[2]) noexcept {
  TriggerDecision best{p.T_max, TriggerTerm::t_max_cap, 0};
  bool first = true;
  for (int a = 0; a < 2; ++a) {
    const double slope = std::fabs(u_dot[a]);
    const bool floored = !(slope >= p.s_Lambda);  // NaN slope falls back to the floor
    const double ratio = hold_threshold(p, u[a]) / (floored ? p.s_Lambda : slope);
    TriggerDecision d =
        ratio < p.T_max
            ? TriggerDecision{ratio, floored ? TriggerTerm::s_lambda_floor : TriggerTerm::rule, a}
            : TriggerDecision{p.T_max, TriggerTerm::t_max_cap, a};
    if (first || d.interval < best.interval) best = d;
    first = false;
  }
  return best;
}

bool hold_error_reached(const TriggerParams& p, const double u[2], const double u_bar[2]) noexcept {
  for (int a = 0; a < 2; ++a)
    if (std::fabs(u[a] - u_bar[a]) >= hold_threshold(p, u[a])) return true;
  return false;
}

std::int64_t sampled_steps(double interval, double T) noexcept {
  const double k = std::floor(interval / T + 1e-9);
  return k < 1.0 ? 1 : static_cast<std::int64_t>(k);
}

}  // namespace platoon::core
