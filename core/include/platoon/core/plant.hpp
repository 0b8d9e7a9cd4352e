#pragma once
// Vehicle plant, the truth the controller never reads (docs/model.md §3):
//   ṗ_a = v_a,  v̇_a = (m̂ u_a + f_a(v_a) + d_a(t)) / m.
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace platoon::core {

struct DisturbanceSpec {
  double ax1 = 150.0, wx1 = 0.4;  // d_x = ax1 sin(wx1 t + φ_i) + ax2 sin(wx2 t)   [N, rad/s]
  double ax2 = 50.0, wx2 = 2.1;
  double ay = 80.0, wy = 0.3;                  // d_y = ay sin(wy t + φ_i)
  double phase_step = std::numbers::pi / 4.0;  // φ_i = i · phase_step
  bool operator==(const DisturbanceSpec&) const = default;
};

// An extra force [N] on [start, end) (a fault: docs/model.md §3).
struct ForceWindow {
  double start = 0, end = 0;
  double force[2] = {0, 0};
};

struct PlantParams {
  double mass = 1800.0;           // m_i [kg]
  double mass_actuator = 1800.0;  // m̂_i [kg]: F = m̂ u
  double c_r = 0.01;              // rolling resistance coefficient
  double cda = 0.68;              // drag area [m²]
  double g = 9.81, rho = 1.225;   // [m/s²], [kg/m³]
  double k_y = 900.0;             // lateral damping [N·s/m]
  double phase = 0.0;             // φ_i [rad]
  DisturbanceSpec d;
  bool saturate = false;
  double u_max[2] = {1e9, 1e9};  // |u_a| ≤ u_max,a when saturate [m/s²]
  bool rate_limit = false;
  double du_max[2] = {1e9, 1e9};  // |u_k − u_{k−1}| ≤ du_max,a (t_k − t_{k−1}) [m/s³]
  std::vector<ForceWindow> pulses;
  // The plant model's own constants (PlantModel::configure; linear-lag's τ in [0]), and its
  // matrices where it has some (lti's A and B, row by row).
  std::array<double, 4> constants{};
  std::vector<double> matrices;
};

// The sum of the force pulses open at t on one axis (0 when there are none).
inline double pulse_force(const PlantParams& p, int axis, double t) noexcept {
  double f = 0.0;
  for (const ForceWindow& w : p.pulses)
    if (t >= w.start && t < w.end) f += w.force[axis];
  return f;
}

// tanh(y) as glibc returns it, without the call where the result is ±1: for |y| ≥ 22,
// 1 − tanh|y| < 2e-19 is far below half an ulp of 1, so every correctly rounded tanh (and glibc,
// whose own branch there returns 1 − tiny) gives exactly ±1. The plant's |v/0.1| is above 22 at
// any speed over 2.2 m/s, and the call was ~2 % of a `linear` run (docs/benchmarks.md, "Speed").
inline double smooth_sign(double y) noexcept {
  const double a = std::fabs(y);
  if (a >= 22.0 && a <= 1.7976931348623157e308) return std::copysign(1.0, y);
  return std::tanh(y);  // also NaN, ±inf
}

// f_a(v): resistance force [N] (docs/model.md §3). tanh(v/0.1) smooths the sign of rolling
// resistance.
inline double resistance(const PlantParams& p, int axis, double v) noexcept {
  if (axis == 0)
    return -(p.mass * p.g * p.c_r * smooth_sign(v / 0.1) + 0.5 * p.rho * p.cda * v * std::fabs(v));
  return -p.k_y * v;
}

// d(t) as three sinusoids, the one definition of the disturbance model (docs/model.md §3):
//   d_x = A_0 sin θ_0 + A_1 sin θ_1,  d_y = A_2 sin θ_2,  θ_k = ω_k t + φ_k.
// disturbance() evaluates it directly; core::TimeTermsCache rotates the same angles.
struct DisturbanceSines {
  double amplitude[3], omega[3], phase[3];
};
inline DisturbanceSines disturbance_sines(const PlantParams& p) noexcept {
  return {{p.d.ax1, p.d.ax2, p.d.ay}, {p.d.wx1, p.d.wx2, p.d.wy}, {p.phase, 0.0, p.phase}};
}
// d_axis from sin θ_0, sin θ_1, sin θ_2.
inline double disturbance_from_sines(const DisturbanceSines& d, int axis,
                                     const double sines[3]) noexcept {
  if (axis == 0) return d.amplitude[0] * sines[0] + d.amplitude[1] * sines[1];
  return d.amplitude[2] * sines[2];
}

// d_a(t): the sines plus any force pulse open at t.
inline double disturbance(const PlantParams& p, int axis, double t) noexcept {
  const DisturbanceSines d = disturbance_sines(p);
  double s[3];
  for (int k = 0; k < 3; ++k) s[k] = std::sin(d.omega[k] * t + d.phase[k]);
  const double sines = disturbance_from_sines(d, axis, s);
  return p.pulses.empty() ? sines : sines + pulse_force(p, axis, t);
}

// v̇_a with the disturbance d_a(t) already evaluated (integrators cache it per time).
inline double plant_acceleration(const PlantParams& p, int axis, double v, double u,
                                 double d) noexcept {
  return (p.mass_actuator * u + resistance(p, axis, v) + d) / p.mass;
}

// The lumped uncertainty of the compact model v̇ = u + Δ (paper eq. (5)) with m̂ = m, without
// the disturbance: Δ(v) = f(v)/m. C4 fits W* to this.
inline double lumped_uncertainty(const PlantParams& p, int axis, double v) noexcept {
  return resistance(p, axis, v) / p.mass;
}

// Why the x axis's external force is not zero ("" when it is): a linear form (linear_form.hpp)
// has no input besides u.
inline std::string linear_x_disturbance(const PlantParams& p) {
  if (p.d.ax1 != 0.0 || p.d.ax2 != 0.0)
    return "plant.disturbance: the x disturbance (ax1, ax2) is an input the linear form does not "
           "have: set both 0";
  for (const ForceWindow& w : p.pulses)
    if (w.force[0] != 0.0)
      return "faults.force_pulses: a force on x is an input the linear form "
             "does not have";
  if (p.saturate) return "plant.saturate: a saturated input is not linear: set false";
  return "";
}

inline double saturate_input(const PlantParams& p, int axis, double u) noexcept {
  if (!p.saturate) return u;
  return std::fmax(-p.u_max[axis], std::fmin(p.u_max[axis], u));
}

// The actuator's rate limit: the command u moves from the one applied dt seconds ago by at most
// du_max·dt (dt < 0: the first command, applied whole).
inline double rate_limit_input(const PlantParams& p, int axis, double u, double u_previous,
                               double dt) noexcept {
  if (!p.rate_limit || dt < 0.0) return u;
  const double step = p.du_max[axis] * dt;
  return std::fmax(u_previous - step, std::fmin(u_previous + step, u));
}

}  // namespace platoon::core
