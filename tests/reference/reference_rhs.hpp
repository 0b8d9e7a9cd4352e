#pragma once
// A plain, scalar REFERENCE implementation of the vehicles' right-hand sides, written from the
// equations of docs/model.md (not from the optimised code), for tests that check the SIMD
// right-hand sides against it within a few ulp.
//
//   * the paper's family on the `point-mass` plant: §3 (plant), §5 (neighbour prediction),
//     §6 (observer, `own` innovation), §7 (RBF network), §8 (controller, filters, adaptive laws),
//     as corrected by the errata of §12;
//   * the linear CACC / ACC family on the `linear-lag` plant: §13.
//
// Plain `double` arithmetic, std::exp / std::tanh / std::sin only, evaluated afresh at every call:
// no SIMD, no caches, no recurrences, no rotations. Every formula is written in the order the
// documentation states it. Header-only, standard library only.
//
// What the caller does (it is not part of a right-hand side in docs/model.md either):
//   * evaluate the reference r(t), ṙ(t), r̈(t) (§2) and pass the numbers in (RefSample);
//   * pass the held values: the ZOH measurement p̃(t_k) (§4), the applied input u (§3, already
//     saturated and rate limited by the actuator at the trigger instant, §3/§9), the neighbours'
//     newest packets (§5), and for §13 the range sensor's held gap and closing speed;
//   * pass the external force d_a(t) on each axis (disturbance_force below plus, for a fault
//     scenario, pulse_force below).
//
// No file here may be compiled with floating-point contraction (FMA) if bit-level agreement with
// the project's code is wanted: the project builds with -ffp-contract=off
// (cmake/PlatoonHelpers.cmake), and a test including this header should too.
#include <cassert>
#include <cmath>
#include <span>

namespace platoon_reference {

inline constexpr int kAxes = 2;      // x (longitudinal) then y (lateral)
inline constexpr int kMaxBasis = 8;  // capacity of Rbf::centres and of Ŵ

// ---------------------------------------------------------------------------------------------
// Reference sample (node 0, docs/model.md §2), evaluated by the caller.
// ---------------------------------------------------------------------------------------------

// r, ṙ, r̈ on one axis at the evaluation time t.
struct RefSample {
  double r = 0.0;
  double r_dot = 0.0;
  double r_ddot = 0.0;
};

// ---------------------------------------------------------------------------------------------
// The external force d_a(t) (docs/model.md §3).
// ---------------------------------------------------------------------------------------------

// d_x = ax1 sin(wx1 t + φ_i) + ax2 sin(wx2 t),   d_y = ay sin(wy t + φ_i)   [N].
// The defaults are the paper's; `phase` is φ_i = i·π/4 with i the vehicle's node id (AV1: π/4),
// as the project sets it (core/src/platoon.cpp: phase = id · phase_step).
struct Disturbance {
  double ax1 = 150.0, wx1 = 0.4;
  double ax2 = 50.0, wx2 = 2.1;
  double ay = 80.0, wy = 0.3;
  double phase = 0.0;  // φ_i [rad]
};

// docs/model.md §3, "Disturbance": d_a(t) evaluated directly with std::sin.
inline double disturbance_force(const Disturbance& d, int axis, double t) {
  if (axis == 0) return d.ax1 * std::sin(d.wx1 * t + d.phase) + d.ax2 * std::sin(d.wx2 * t);
  return d.ay * std::sin(d.wy * t + d.phase);
}

// docs/model.md §3, "Optional force pulses": a constant extra force on [start, end).
struct ForcePulse {
  double start = 0.0, end = 0.0;
  double force[2] = {0.0, 0.0};  // [N] per axis
};

// docs/model.md §3: the sum of the pulses open at t on one axis (a step of d_a(t)); the caller
// adds it to disturbance_force to get the whole external force d_a(t).
inline double pulse_force(std::span<const ForcePulse> pulses, int axis, double t) {
  double f = 0.0;
  for (const ForcePulse& w : pulses)
    if (t >= w.start && t < w.end) f += w.force[axis];
  return f;
}

// ---------------------------------------------------------------------------------------------
// The point-mass plant (docs/model.md §3).
// ---------------------------------------------------------------------------------------------

struct PointMassParams {
  double mass = 1800.0;           // m_i [kg]
  double mass_actuator = 1800.0;  // m̂_i [kg]: F_a = m̂_i u_a
  double c_r = 0.010;             // rolling-resistance coefficient
  double cda = 0.68;              // drag area CdA [m²]
  double g = 9.81;                // [m/s²]
  double rho = 1.225;             // air density [kg/m³]
  double k_y = 900.0;             // lateral damping [N·s/m]
};

// docs/model.md §3, "Resistance":
//   f_x(v) = −( m g c_r tanh(v_x/0.1) + ½ ρ CdA v_x |v_x| ),   f_y(v) = −k_y v_y.
inline double resistance_force(const PointMassParams& p, int axis, double v) {
  if (axis == 0)
    return -(p.mass * p.g * p.c_r * std::tanh(v / 0.1) + 0.5 * p.rho * p.cda * v * std::fabs(v));
  return -(p.k_y * v);
}

// docs/model.md §3: v̇_a = (F_a + f_a(v) + d_a(t)) / m,  F_a = m̂ u_a.
// u is the applied (held) input; d the external force on this axis.
inline double point_mass_acceleration(const PointMassParams& p, int axis, double v, double u,
                                      double d) {
  const double F = p.mass_actuator * u;
  return (F + resistance_force(p, axis, v) + d) / p.mass;
}

// ---------------------------------------------------------------------------------------------
// The RBF network (docs/model.md §7).
// ---------------------------------------------------------------------------------------------

struct Rbf {
  int count = 5;                   // ℓ
  double centres[kMaxBasis] = {};  // μ_0 .. μ_{ℓ−1}
  double width = 2.5;              // η

  // docs/model.md §7: ψ_k(z) = exp(−((z − μ_k)/η)²).
  double basis(int k, double z) const {
    const double d = (z - centres[k]) / width;
    return std::exp(-(d * d));
  }
};

// docs/model.md §7: ℓ centres evenly spaced on [lo, hi], μ_k = lo + (hi − lo)·k/(ℓ − 1)
// (the midpoint when ℓ = 1). The paper's network is evenly_spaced_rbf(5, −12, 12, 2.5).
inline Rbf evenly_spaced_rbf(int count, double lo, double hi, double width) {
  assert(count >= 1 && count <= kMaxBasis);
  Rbf n;
  n.count = count;
  n.width = width;
  for (int k = 0; k < count; ++k)
    n.centres[k] = count == 1 ? 0.5 * (lo + hi) : lo + (hi - lo) * k / (count - 1);
  return n;
}

// docs/model.md §7: Ŵᵀ Ψ(z) = Σ_k Ŵ_k ψ_k(z), summed in order k = 0 .. ℓ−1.
inline double rbf_output(const Rbf& n, const double* W, double z) {
  double s = 0.0;
  for (int k = 0; k < n.count; ++k) s += W[k] * n.basis(k, z);
  return s;
}

// ---------------------------------------------------------------------------------------------
// Communication (docs/model.md §5).
// ---------------------------------------------------------------------------------------------

// A broadcast (t_s, p̂_j, v̂_j, u_j).
struct Packet {
  double t_s = 0.0;
  double p_hat[2] = {0.0, 0.0};
  double v_hat[2] = {0.0, 0.0};
  double u[2] = {0.0, 0.0};
};

// An in-neighbour j of the vehicle (a_ij = 1): its newest packet and its formation offset δ_j.
struct Neighbour {
  Packet packet;
  double delta[2] = {0.0, 0.0};
};

// docs/model.md §5: the receiver's prediction of neighbour j with its input held,
//   p̂_{j|i}(t) = p̂_j + v̂_j (t − t_s) + ½ u_j (t − t_s)²,   v̂_{j|i}(t) = v̂_j + u_j (t − t_s).
inline void predict_neighbour(const Packet& pk, int axis, double t, double& p, double& v) {
  const double s = t - pk.t_s;
  p = pk.p_hat[axis] + pk.v_hat[axis] * s + 0.5 * pk.u[axis] * s * s;
  v = pk.v_hat[axis] + pk.u[axis] * s;
}

// ---------------------------------------------------------------------------------------------
// The paper's family on the point-mass plant (docs/model.md §3, §5–§8, errata §12).
// ---------------------------------------------------------------------------------------------

// State layout per axis block a (offset a·stride, stride = 7 + ℓ), x block then y block:
//   [p, v, p̂, v̂, φ, ϕ, Θ̂, Ŵ_0 .. Ŵ_{ℓ−1}]
namespace paper_slot {
inline constexpr int p = 0, v = 1, p_hat = 2, v_hat = 3, phi = 4, varphi = 5, theta = 6, w = 7;
}
inline constexpr int paper_stride(int basis_count) {
  return paper_slot::w + basis_count;
}

// docs/model.md §6 and §8 (defaults are the paper's; K1, K2 are diag(x, y)).
struct PaperGains {
  double K1[2] = {1.5, 1.0};
  double K2[2] = {35.0, 5.0};
  double C1 = 8.0, C2 = 8.0;     // command-filter bandwidths
  double L1 = 20.0, L2 = 100.0;  // observer gains
  double Gamma = 5.0, sigma_W = 0.05;
  double gamma_Theta = 1.0, sigma_Theta = 0.1;
  double epsilon = 0.1;
};

// One vehicle's constants.
struct PaperVehicle {
  PointMassParams plant;
  PaperGains gains;
  Rbf rbf;
  double delta[2] = {0.0, 0.0};  // δ_i
  double b = 0.0;                // pinning b_i ∈ {0, 1}
  double c = 1.0;                // c_i = Σ_j a_ij + b_i (> 0); the caller keeps it consistent
};

// The values the vehicle holds between its events.
struct PaperHeld {
  double p_meas[2] = {0.0, 0.0};  // p̃(t_k), the ZOH sample of the vehicle's own position (§4, §6)
  double u[2] = {0.0, 0.0};       // the applied (held) input u
};

// docs/model.md §8 (local desired trajectory, with the predictions of §5):
//   q_i = δ_i + ( Σ_j a_ij (p̂_{j|i} − δ_j) + b_i r ) / c_i,
//   q̇_i =       ( Σ_j a_ij  v̂_{j|i}        + b_i ṙ ) / c_i.
// The sums run over the neighbours in the order given.
inline void desired_trajectory(const PaperVehicle& veh, std::span<const Neighbour> neighbours,
                               const RefSample& ref, int axis, double t, double& q, double& q_dot) {
  double sum_p = 0.0, sum_v = 0.0;
  for (const Neighbour& n : neighbours) {
    double p_j = 0.0, v_j = 0.0;
    predict_neighbour(n.packet, axis, t, p_j, v_j);
    sum_p += p_j - n.delta[axis];
    sum_v += v_j;
  }
  q = veh.delta[axis] + (sum_p + veh.b * ref.r) / veh.c;
  q_dot = (sum_v + veh.b * ref.r_dot) / veh.c;
}

// Everything of docs/model.md §8 on one axis that ū and the derivatives share.
struct PaperAxisTerms {
  double q = 0.0, q_dot = 0.0;  // q_i, q̇_i
  double z1 = 0.0;              // p̂ − q_i
  double alpha = 0.0;           // −K1 z1
  double z2 = 0.0;              // v̂ − φ − ϕ
  double nn = 0.0;              // Ŵᵀ Ψ(v̂)
  double tanh_z2 = 0.0;         // tanh(z2/ε)
  double u_bar = 0.0;           // ū
  double psi[kMaxBasis] = {};   // Ψ(v̂), [0, ℓ)
};

// docs/model.md §8 (with §7 for Ψ) on one axis a, from the state x (both axis blocks):
//   z1 = p̂ − q_i,   α = −K1 z1,   z2 = v̂ − φ − ϕ,
//   ū  = −z1 − K2 z2 + C1(q̇_i − φ) + C2(α − ϕ) − Ŵᵀ Ψ(v̂) − Θ̂ tanh(z2/ε).
inline PaperAxisTerms paper_axis_terms(const PaperVehicle& veh,
                                       std::span<const Neighbour> neighbours,
                                       const RefSample ref[2], int axis, double t,
                                       const double* x) {
  namespace s = paper_slot;
  const PaperGains& g = veh.gains;
  const double* xa = x + axis * paper_stride(veh.rbf.count);
  const double p_hat = xa[s::p_hat], v_hat = xa[s::v_hat];
  const double phi = xa[s::phi], varphi = xa[s::varphi], theta = xa[s::theta];
  const double* W = xa + s::w;

  PaperAxisTerms a;
  desired_trajectory(veh, neighbours, ref[axis], axis, t, a.q, a.q_dot);
  a.z1 = p_hat - a.q;
  a.alpha = -g.K1[axis] * a.z1;
  a.z2 = v_hat - phi - varphi;
  for (int k = 0; k < veh.rbf.count; ++k) a.psi[k] = veh.rbf.basis(k, v_hat);
  a.nn = 0.0;
  for (int k = 0; k < veh.rbf.count; ++k) a.nn += W[k] * a.psi[k];
  a.tanh_z2 = std::tanh(a.z2 / g.epsilon);
  a.u_bar = -a.z1 - g.K2[axis] * a.z2 + g.C1 * (a.q_dot - phi) + g.C2 * (a.alpha - varphi) - a.nn -
            theta * a.tanh_z2;
  return a;
}

// docs/model.md §8: the ideal continuous control ū on both axes at (t, x).
inline void paper_control(const PaperVehicle& veh, std::span<const Neighbour> neighbours,
                          const RefSample ref[2], double t, const double* x, double u_bar[2]) {
  for (int axis = 0; axis < kAxes; ++axis)
    u_bar[axis] = paper_axis_terms(veh, neighbours, ref, axis, t, x).u_bar;
}

// dx/dt of the paper family's whole state vector (2·(7 + ℓ) entries, layout above):
//   §3  ṗ = v,  v̇ = (m̂ u + f(v) + d) / m                       (truth; d = d_ext[axis])
//   §6  p̂̇ = v̂ + L1 (p̃(t_k) − p̂),  v̂̇ = u + Ŵᵀ Ψ(v̂) + L2 (p̃(t_k) − p̂)
//        (errata §12.1: the innovation is the vehicle's own sampled position; under the
//        non-default `observer.innovation: predecessor` the caller puts p̃_{i−1} in p_meas)
//   §8  φ̇ = C1 (q̇_i − φ),  ϕ̇ = C2 (α − ϕ),
//       Θ̂̇ = γ_Θ (z2 tanh(z2/ε) − σ_Θ Θ̂),  Ŵ̇ = Γ (Ψ(v̂) z2 − σ_W Ŵ)
// u is the held input (the ZOH of §9), not ū.
inline void paper_rhs(const PaperVehicle& veh, std::span<const Neighbour> neighbours,
                      const RefSample ref[2], const PaperHeld& held, const double d_ext[2],
                      double t, const double* x, double* dx) {
  namespace s = paper_slot;
  const PaperGains& g = veh.gains;
  const int stride = paper_stride(veh.rbf.count);
  for (int axis = 0; axis < kAxes; ++axis) {
    const double* xa = x + axis * stride;
    double* dxa = dx + axis * stride;
    const PaperAxisTerms a = paper_axis_terms(veh, neighbours, ref, axis, t, x);
    const double u = held.u[axis];

    // §3: the truth
    dxa[s::p] = xa[s::v];
    dxa[s::v] = point_mass_acceleration(veh.plant, axis, xa[s::v], u, d_ext[axis]);

    // §6: the observer
    const double innovation = held.p_meas[axis] - xa[s::p_hat];
    dxa[s::p_hat] = xa[s::v_hat] + g.L1 * innovation;
    dxa[s::v_hat] = u + a.nn + g.L2 * innovation;

    // §8: the command filters
    dxa[s::phi] = g.C1 * (a.q_dot - xa[s::phi]);
    dxa[s::varphi] = g.C2 * (a.alpha - xa[s::varphi]);

    // §8: the adaptive laws
    dxa[s::theta] = g.gamma_Theta * (a.z2 * a.tanh_z2 - g.sigma_Theta * xa[s::theta]);
    for (int k = 0; k < veh.rbf.count; ++k)
      dxa[s::w + k] = g.Gamma * (a.psi[k] * a.z2 - g.sigma_W * xa[s::w + k]);
  }
}

// ---------------------------------------------------------------------------------------------
// The linear CACC / ACC family on the linear-lag plant (docs/model.md §13).
// ---------------------------------------------------------------------------------------------

// State layout per axis block a (offset 4a), x block then y block: [p, v, a, ξ].
namespace cacc_slot {
inline constexpr int p = 0, v = 1, a = 2, xi = 3;
}
inline constexpr int kCaccStride = 4;

// docs/model.md §13, the plant `linear-lag`.
struct LinearLagParams {
  double mass = 1800.0;  // m [kg] (divides the external force only)
  double tau = 0.1;      // drive-line time constant τ [s]
};

// docs/model.md §13: ṗ = v,  v̇ = a + d/m,  τ ȧ = −a + u   (on the plant entries of one axis
// block: xa[0..3), dxa[0..3)).
inline void linear_lag_rhs(const LinearLagParams& p, const double* xa, double u, double d,
                           double* dxa) {
  dxa[0] = xa[1];
  dxa[1] = xa[2] + d / p.mass;
  dxa[2] = (-xa[2] + u) / p.tau;
}

// docs/model.md §13 (defaults: the `cacc-string` constants).
struct CaccGains {
  double k_p = 0.2, k_d = 0.7;
  double h = 0.5;  // time headway [s]; 0: constant spacing, the algebraic law
  double lane_kp = 1.0, lane_kd = 2.0;
  double d_r = 0.0;         // d_r,i = δ_{i−1,x} − δ_{i,x} [m] (followers)
  bool feedforward = true;  // true: `cacc` (reads u_{i−1}); false: `acc`
};

struct CaccVehicle {
  int id = 1;  // node id: AV1 (id 1) tracks the reference, id ≥ 2 follow their predecessor
  LinearLagParams plant;
  CaccGains gains;
  double delta[2] = {0.0, 0.0};  // δ_i
};

// The values the vehicle holds between its events.
struct CaccHeld {
  double p_meas[2] = {0.0, 0.0};  // p̃(t_k) (AV1's longitudinal loop and every lateral loop)
  double gap = 0.0;               // ZOH range sample of p_{i−1,x} − p_{i,x} (followers)
  double gap_rate = 0.0;          // ZOH sample of v_{i−1,x} − v_{i,x} (followers)
  double u[2] = {0.0, 0.0};       // the applied (held) input u
};

// docs/model.md §13, a follower's longitudinal law (id ≥ 2):
//   e_i = gap − d_r,i − h v_i,   ė_i = gap_rate − h a_i,
//   target = k_p e_i + k_d ė_i + u_{i−1}    (`acc`: without u_{i−1}),
// with v_i, a_i the vehicle's own speed and acceleration (state entries) and u_{i−1} the
// predecessor's applied input from its newest packet (`predecessor`, required for `cacc`).
struct CaccFollowerLaw {
  double e = 0.0, e_dot = 0.0, target = 0.0;
};
inline CaccFollowerLaw cacc_follower_law(const CaccVehicle& veh, const CaccHeld& held,
                                         const Packet* predecessor, const double* x) {
  namespace s = cacc_slot;
  const CaccGains& g = veh.gains;
  assert(!g.feedforward || predecessor != nullptr);
  const double u_prev = g.feedforward ? predecessor->u[0] : 0.0;
  CaccFollowerLaw l;
  l.e = held.gap - g.d_r - g.h * x[s::v];
  l.e_dot = held.gap_rate - g.h * x[s::a];
  l.target = g.k_p * l.e + g.k_d * l.e_dot + u_prev;
  return l;
}

// docs/model.md §13, the ideal control ū on both axes:
//   followers (id ≥ 2), x:  ū_i = ξ_i (h > 0),   ū_i = k_p e_i + k_d ė_i + u_{i−1} (h = 0);
//   AV1, x:                 ū_1 = k_p e_1 + k_d ė_1 + r̈_x,
//                           e_1 = r_x + δ_1,x − p̃_1,x,  ė_1 = ṙ_x − v_1;
//   every vehicle, y:       ū_y = k_p,y e_y + k_d,y ė_y + r̈_y,
//                           e_y = r_y + δ_y − p̃_y,  ė_y = ṙ_y − v_y.
// `predecessor` is the predecessor's newest packet (`cacc`), nullptr for `acc` or AV1.
inline void cacc_control(const CaccVehicle& veh, const CaccHeld& held, const Packet* predecessor,
                         const RefSample ref[2], const double* x, double u_bar[2]) {
  namespace s = cacc_slot;
  const CaccGains& g = veh.gains;
  for (int axis = 0; axis < kAxes; ++axis) {
    const double* xa = x + axis * kCaccStride;
    if (axis == 0 && veh.id > 1) {
      if (g.h > 0.0)
        u_bar[axis] = xa[s::xi];
      else
        u_bar[axis] = cacc_follower_law(veh, held, predecessor, x).target;
      continue;
    }
    const double kp = axis == 0 ? g.k_p : g.lane_kp;
    const double kd = axis == 0 ? g.k_d : g.lane_kd;
    const double e = ref[axis].r + veh.delta[axis] - held.p_meas[axis];
    const double e_dot = ref[axis].r_dot - xa[s::v];
    u_bar[axis] = kp * e + kd * e_dot + ref[axis].r_ddot;
  }
}

// dx/dt of the CACC family's whole state vector (8 entries, layout above):
//   the linear-lag plant on both axes (linear_lag_rhs, external force d_ext[axis]);
//   a follower's x axis with h > 0:  h ξ̇_i = −ξ_i + k_p e_i + k_d ė_i + u_{i−1};
//   every other ξ (AV1, the lateral axis, h = 0): ξ̇ = 0 (ξ is unused there and stays 0).
inline void cacc_rhs(const CaccVehicle& veh, const CaccHeld& held, const Packet* predecessor,
                     const double d_ext[2], const double* x, double* dx) {
  namespace s = cacc_slot;
  for (int axis = 0; axis < kAxes; ++axis) {
    const double* xa = x + axis * kCaccStride;
    double* dxa = dx + axis * kCaccStride;
    linear_lag_rhs(veh.plant, xa, held.u[axis], d_ext[axis], dxa);
    dxa[s::xi] = 0.0;
  }
  if (veh.id > 1 && veh.gains.h > 0.0) {
    const CaccFollowerLaw l = cacc_follower_law(veh, held, predecessor, x);
    dx[s::xi] = (-x[s::xi] + l.target) / veh.gains.h;
  }
}

}  // namespace platoon_reference
