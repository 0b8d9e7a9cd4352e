#pragma once
// String stability in the frequency domain (docs/model.md §13, docs/claims.md C7): the
// closed-form string-stability transfer function Γ(jω) of the implemented linear (C)ACC loop,
// the smallest time headway that makes it string stable, and the measured gain of any
// controller from runs with a sinusoidal leader.
#include <complex>
#include <optional>
#include <vector>

#include "platoon/core/scenario.hpp"

namespace platoon::proofs {

// The loop of one follower of the linear CACC family as the executor implements it:
// plant G(s) = 1/(s²(τs + 1)), controller K(s) = k_p + k_d s, spacing policy H(s) = 1 + hs,
// the predecessor's input delayed by θ (D(s) = e^{−θs}; absent for ACC), the range sensor's
// zero-order hold of period T_sensor and the actuator's hold of period T_hold (0: none).
struct CaccLoop {
  double k_p = 0.2, k_d = 0.7, h = 0.5, tau = 0.1, theta = 0.02;
  double T_sensor = 0.0, T_hold = 0.0;
  bool feedforward = true;
};

// The loop of a scenario whose controller.family is cacc or acc; T_hold is trigger.T_p under
// `periodic` and 0 otherwise (an aperiodic hold has no transfer function). nullopt for other
// families.
std::optional<CaccLoop> cacc_loop(const core::Scenario& s);

// Γ(jω) = V_i/V_{i−1}, with Z_T(s) = (1 − e^{−sT})/(sT) the fundamental response of a hold:
//   Γ = Z_u (K Z_r G + D) / (H + Z_u K G (Z_r + hs))
// (docs/model.md §13 derives it; Z = 1 for T = 0 gives Ploeg's (KG + D)/(H(1 + KG))).
std::complex<double> cacc_gamma(const CaccLoop& loop, double omega);

struct PeakGain {
  double gain = 0.0, omega = 0.0;  // sup_ω |Γ(jω)| and where
};
// sup of |Γ(jω)| over ω ∈ [1e-3, 1e2] rad/s (a log grid refined around its maximum).
PeakGain cacc_peak_gain(const CaccLoop& loop);
// The smallest h ∈ [0, 20] s with sup|Γ| ≤ 1 + 1e-9 (bisection to 1e-4 s); NaN when none.
double cacc_min_headway(CaccLoop loop);

// The measured gain of one run: per consecutive pair (AV(i−1), AVi), i ≥ 2, the ratio of the
// amplitudes at ω of the two vehicles' speeds over whole periods after t_settle.
struct MeasuredGain {
  double omega = 0.0;
  std::vector<double> pair_gain;  // [i − 2] for the pair (AV(i−1), AVi)
  bool finite = true;
  double max_gain() const;
};
// Runs `base` with the leader's reference speed v0 + amplitude·sin(ωt) from t = 0 for t_settle
// plus at least 2 periods and 20 s (whole periods), and measures the gains.
MeasuredGain measure_gain(const core::Scenario& base, double omega, double amplitude = 1.0);

// The frequencies a sweep uses by default [rad/s].
std::vector<double> default_sweep_omegas();

}  // namespace platoon::proofs
