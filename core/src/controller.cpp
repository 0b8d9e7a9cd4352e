#include "platoon/core/controller.hpp"

#include "platoon/core/controller_family.hpp"
#include "platoon/core/isa.hpp"
#include "platoon/core/plant_model.hpp"
#include "platoon/core/simd.hpp"

#include <cmath>

namespace platoon::core {

namespace {
// The paper's layout (axis_size): what VehicleModel::axis_stride() is for this family, without
// its branch for hand-built models (one per call of axis_terms, ~1 % of a run).
int paper_stride(const VehicleModel& m) noexcept {
  return axis_size(m.rbf.count);
}
}  // namespace

std::string state_name(int j, int stride) {
  static const char* const names[] = {"p", "v", "p_hat", "v_hat", "phi", "varphi", "Theta_hat"};
  const int a = j / stride, k = j % stride;
  const std::string axis = a == 0 ? "x" : "y";
  if (k < slot::w) return std::string(names[k]) + "_" + axis;
  return "W_hat_" + axis + "[" + std::to_string(k - slot::w) + "]";
}

namespace {

[[gnu::always_inline]] inline void desired_body(const VehicleModel& m,
                                                const ReferenceTrajectory& ref,
                                                const HeldInputs& in, double t,
                                                Desired d[2]) noexcept {
  using simd::Lanes;
  Lanes sp = {0.0, 0.0}, sv = {0.0, 0.0};
  for (std::size_t k = 0; k < m.in.size(); ++k) {
    // predict_neighbour on both axes (the same operations in the same order)
    const Packet& pk = in.neighbours[k];
    const double s = t - pk.t_s;
    const Lanes u = simd::pair(pk.u);
    sp += simd::pair(pk.p_hat) + simd::pair(pk.v_hat) * s + 0.5 * u * s * s -
          simd::pair(m.in[k].delta);
    sv += simd::pair(pk.v_hat) + u * s;
  }
  if (m.b != 0.0) {
    const ReferenceSample rx = ref.at(t, 0), ry = ref.at(t, 1);
    sp += m.b * Lanes{rx.p, ry.p};
    sv += m.b * Lanes{rx.v, ry.v};
  }
  if (m.inv_c != 0.0) {  // c a power of two: the same bits as the division (controller.hpp)
    sp *= m.inv_c;
    sv *= m.inv_c;
  } else {
    sp /= m.c;
    sv /= m.c;
  }
  const Lanes q = simd::pair(m.delta) + sp, qdot = sv;
  d[0] = {q[0], qdot[0]};
  d[1] = {q[1], qdot[1]};
}

}  // namespace

void desired_trajectories(const VehicleModel& m, const ReferenceTrajectory& ref,
                          const HeldInputs& in, double t, Desired d[2]) noexcept {
  desired_body(m, ref, in, t, d);
}

Desired desired_trajectory(const VehicleModel& m, const ReferenceTrajectory& ref,
                           const HeldInputs& in, double t, int axis) noexcept {
  Desired d[kAxes];
  desired_trajectories(m, ref, in, t, d);
  return d[axis];
}

namespace {

using simd::Lanes;

// axis_terms of both axes in lanes (lane a = axis a, simd.hpp): every operation is the
// scalar formula's, applied to both axes at once.
struct TermLanes {
  Lanes qdot, z1, z2, alpha, nn, tanh_z2, u_bar;
  Lanes psi[kMaxBasis];
};

// WithUBar false: the right-hand side does not need ū. (Unrolling for a compile-time ℓ = 5 was
// tried and was ~20 % slower: the unrolled Ψ exhausted the 16 vector registers.)
// Stride: the layout's entries per axis when known at compile time (kPaperStride), else 0.
template <bool WithUBar = true, int Stride = 0>
[[gnu::always_inline]] inline TermLanes term_lanes(const VehicleModel& m, const double* x,
                                                   const Desired d[2]) noexcept {
  const int stride = Stride != 0 ? Stride : paper_stride(m);
  const ControllerGains& g = m.gains;
  const Lanes p_hat = simd::load(x, stride, slot::p_hat),
              v_hat = simd::load(x, stride, slot::v_hat), phi = simd::load(x, stride, slot::phi),
              varphi = simd::load(x, stride, slot::varphi),
              theta = simd::load(x, stride, slot::theta);
  TermLanes a;
  a.qdot = Lanes{d[0].qdot, d[1].qdot};
  a.z1 = p_hat - Lanes{d[0].q, d[1].q};
  a.alpha = -simd::pair(g.K1) * a.z1;
  a.z2 = v_hat - phi - varphi;
  a.nn = m.rbf.evaluate(v_hat, x + slot::w, x + stride + slot::w, a.psi);
  a.tanh_z2 = simd::tanh(a.z2 / g.epsilon);
  // ū = −z1 − K2 z2 + C1(q̇ − φ) + C2(α − ϕ) − Ŵᵀ Ψ(v̂) − Θ̂ tanh(z2/ε)  (docs/model.md §8)
  if constexpr (WithUBar)
    a.u_bar = -a.z1 - simd::pair(g.K2) * a.z2 + g.C1 * (a.qdot - phi) + g.C2 * (a.alpha - varphi) -
              a.nn - theta * a.tanh_z2;
  return a;
}

[[gnu::always_inline]] inline TermLanes to_lanes(const AxisTerms t[2], int basis) noexcept {
  TermLanes a;
  a.qdot = Lanes{t[0].d.qdot, t[1].d.qdot};
  a.z1 = Lanes{t[0].z1, t[1].z1};
  a.z2 = Lanes{t[0].z2, t[1].z2};
  a.alpha = Lanes{t[0].alpha, t[1].alpha};
  a.nn = Lanes{t[0].nn, t[1].nn};
  a.tanh_z2 = Lanes{t[0].tanh_z2, t[1].tanh_z2};
  a.u_bar = Lanes{t[0].u_bar, t[1].u_bar};
  for (int k = 0; k < basis; ++k) a.psi[k] = Lanes{t[0].psi[k], t[1].psi[k]};
  return a;
}

// Observer (§6), command filters and adaptive laws (§8) on both axes; writes the controller
// entries of dx (p̂ … Ŵ), not the truth's.
template <int Stride = 0>
[[gnu::always_inline]] inline void controller_rhs(const VehicleModel& m, const HeldInputs& in,
                                                  const double* x, const TermLanes& a,
                                                  double* dx) noexcept {
  const int stride = Stride != 0 ? Stride : paper_stride(m);
  const ControllerGains& g = m.gains;
  const Lanes p_hat = simd::load(x, stride, slot::p_hat),
              v_hat = simd::load(x, stride, slot::v_hat), phi = simd::load(x, stride, slot::phi),
              varphi = simd::load(x, stride, slot::varphi),
              theta = simd::load(x, stride, slot::theta);
  const Lanes innov = simd::pair(in.p_meas) - p_hat;
  simd::store(dx, stride, slot::p_hat, v_hat + g.L1 * innov);
  simd::store(dx, stride, slot::v_hat, simd::pair(in.u) + a.nn + g.L2 * innov);
  simd::store(dx, stride, slot::phi, g.C1 * (a.qdot - phi));
  simd::store(dx, stride, slot::varphi, g.C2 * (a.alpha - varphi));
  simd::store(dx, stride, slot::theta, g.gamma_Theta * (a.z2 * a.tanh_z2 - g.sigma_Theta * theta));
  for (int k = 0; k < m.rbf.count; ++k)
    simd::store(dx, stride, slot::w + k,
                g.Gamma * (a.psi[k] * a.z2 - g.sigma_W * simd::load(x, stride, slot::w + k)));
}

[[gnu::always_inline]] inline void axis_terms_body(const VehicleModel& m, const double* x,
                                                   const Desired d[2], AxisTerms out[2]) noexcept {
  const TermLanes a = term_lanes(m, x, d);
  for (int axis = 0; axis < kAxes; ++axis) {
    AxisTerms& t = out[axis];
    t.d = d[axis];
    t.z1 = a.z1[axis];
    t.z2 = a.z2[axis];
    t.alpha = a.alpha[axis];
    t.nn = a.nn[axis];
    t.tanh_z2 = a.tanh_z2[axis];
    t.u_bar = a.u_bar[axis];
    for (int k = 0; k < m.rbf.count; ++k) t.psi[k] = a.psi[k][axis];
  }
}

}  // namespace

void axis_terms(const VehicleModel& m, const double* x, const Desired d[2],
                AxisTerms out[2]) noexcept {
  axis_terms_body(m, x, d, out);
}

// Members of TimeTermsCache, as static functions a dispatched body can inline.
struct TimeTermsUpdate {
  [[gnu::always_inline]] static inline void rotate(TimeTermsCache& c, const PlantParams& p,
                                                   double t) noexcept;
  [[gnu::always_inline]] static inline void disturbance(TimeTermsCache& c, const PlantParams& p,
                                                        double t) noexcept {
    if (p.d.ax1 == 0.0 && p.d.ax2 == 0.0 && p.d.ay == 0.0 && p.pulses.empty()) {
      // No disturbance (cacc-string, the leader-only experiments): nothing to rotate.
      c.disturbance_[0] = c.disturbance_[1] = 0.0;
    } else {
      rotate(c, p, t);
    }
    c.t_disturbance_ = t;
    c.disturbance_valid_ = true;
  }
  [[gnu::always_inline]] static inline void update(TimeTermsCache& c, const VehicleModel& m,
                                                   const ReferenceTrajectory& ref,
                                                   const HeldInputs& in, double t) noexcept {
    if (!c.disturbance_valid_ || t != c.t_disturbance_) disturbance(c, m.plant, t);
    if (!c.desired_valid_ || t != c.t_desired_) {
      desired_body(m, ref, in, t, c.desired_);
      c.t_desired_ = t;
      c.desired_valid_ = true;
    }
  }
};

void TimeTermsUpdate::rotate(TimeTermsCache& c, const PlantParams& p, double t) noexcept {
  const double dt = t - c.t_anchor_;
  const DisturbanceSines& d = c.sines_;
  double s[3];
  if (c.anchored_ && dt >= 0.0 && dt <= c.window_) {
    // Horner in x² with the Taylor coefficients as constants (multiplications only: the
    // divisions by 6, 20, 42, … were ~8 % of a run), angles 0 and 1 in two lanes. |x| ≤ 0.01,
    // so the first omitted terms, x⁹/9! and x¹⁰/10!, are below 10⁻²⁴.
    constexpr double s3 = -1.0 / 6.0, s5 = 1.0 / 120.0, s7 = -1.0 / 5040.0;
    constexpr double c2 = -0.5, c4 = 1.0 / 24.0, c6 = -1.0 / 720.0, c8 = 1.0 / 40320.0;
    const auto turn = [&](auto x, auto sin_a, auto cos_a) {
      const auto x2 = x * x;
      const auto sx = x + x * x2 * (s3 + x2 * (s5 + x2 * s7));
      const auto cx = 1.0 + x2 * (c2 + x2 * (c4 + x2 * (c6 + x2 * c8)));
      return sin_a * cx + cos_a * sx;
    };
    const simd::Lanes s01 = turn(simd::Lanes{d.omega[0], d.omega[1]} * dt,
                                 simd::Lanes{c.anchor_sin_[0], c.anchor_sin_[1]},
                                 simd::Lanes{c.anchor_cos_[0], c.anchor_cos_[1]});
    s[0] = s01[0];
    s[1] = s01[1];
    s[2] = turn(d.omega[2] * dt, c.anchor_sin_[2], c.anchor_cos_[2]);
  } else {
    c.sines_ = disturbance_sines(p);
    const double w_max =
        std::fmax(std::fabs(d.omega[0]), std::fmax(std::fabs(d.omega[1]), std::fabs(d.omega[2])));
    c.window_ = w_max > 0.0 ? 0.01 / w_max : HUGE_VAL;
    for (int k = 0; k < 3; ++k) {
      ::sincos(d.omega[k] * t + d.phase[k], &c.anchor_sin_[k], &c.anchor_cos_[k]);
      s[k] = c.anchor_sin_[k];
    }
    c.t_anchor_ = t;
    c.anchored_ = true;
  }
  for (int axis = 0; axis < kAxes; ++axis)
    c.disturbance_[axis] = disturbance_from_sines(d, axis, s);
  if (!p.pulses.empty())  // a fault (docs/model.md §3)
    for (int axis = 0; axis < kAxes; ++axis) c.disturbance_[axis] += pulse_force(p, axis, t);
}

void TimeTermsCache::set_disturbance(const PlantParams& p, double t) noexcept {
  TimeTermsUpdate::disturbance(*this, p, t);
}

// The hot path inlines this into the dispatched right-hand side (paper_rhs_* below); this
// entry is for a caller that keeps its own cache.
void TimeTermsCache::update(const VehicleModel& m, const ReferenceTrajectory& ref,
                            const HeldInputs& in, double t) noexcept {
  TimeTermsUpdate::update(*this, m, ref, in, t);
}

namespace {

template <int Stride = 0>
[[gnu::always_inline]] inline void vehicle_rhs_body(const VehicleModel& m, const HeldInputs& in,
                                                    const TimeTermsCache& tt, const double* x,
                                                    double* dx) noexcept {
  const int stride = Stride != 0 ? Stride : paper_stride(m);
  const Desired d[kAxes] = {tt.desired(0), tt.desired(1)};
  const TermLanes a = term_lanes<false, Stride>(m, x, d);
  if (m.point_mass) {  // the point-mass plant's rhs, inlined (docs/model.md §3)
    for (int axis = 0; axis < kAxes; ++axis) {
      const double* xa = x + axis * stride;
      double* dxa = dx + axis * stride;
      dxa[slot::p] = xa[slot::v];
      dxa[slot::v] =
          plant_acceleration(m.plant, axis, xa[slot::v], in.u[axis], tt.disturbance(axis));
    }
  } else {
    const PlantModel& plant = plant_of(m);
    for (int axis = 0; axis < kAxes; ++axis)
      plant.rhs(m.plant, axis, x + axis * stride, in.u[axis], tt.disturbance(axis),
                dx + axis * stride);
  }
  controller_rhs<Stride>(m, in, x, a, dx);
}

// ℓ = 5, the paper's network and every built-in scenario's: 12 entries per axis.
constexpr int kPaperStride = axis_size(5);

}  // namespace

void vehicle_rhs(const VehicleModel& m, const HeldInputs& in, const TimeTermsCache& tt,
                 const double* x, double* dx) noexcept {
  vehicle_rhs_body(m, in, tt, x, dx);
}

namespace {
// The cache update and the right-hand side, compiled twice (core/isa.hpp): the paper
// family's hot path.
void paper_rhs_sse2(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
                    TimeTermsCache& tt, double t, const double* x, double* dx) noexcept {
  TimeTermsUpdate::update(tt, m, ref, in, t);
  if (m.rbf.count == 5)
    vehicle_rhs_body<kPaperStride>(m, in, tt, x, dx);
  else
    vehicle_rhs_body(m, in, tt, x, dx);
}
PLATOON_TARGET_AVX2 void paper_rhs_avx2(const VehicleModel& m, const ReferenceTrajectory& ref,
                                        const HeldInputs& in, TimeTermsCache& tt, double t,
                                        const double* x, double* dx) noexcept {
  TimeTermsUpdate::update(tt, m, ref, in, t);
  if (m.rbf.count == 5)
    vehicle_rhs_body<kPaperStride>(m, in, tt, x, dx);
  else
    vehicle_rhs_body(m, in, tt, x, dx);
}

}  // namespace

void vehicle_rhs(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
                 TimeTermsCache& tt, double t, const double* x, double* dx) noexcept {
  if (avx2())
    paper_rhs_avx2(m, ref, in, tt, t, x, dx);
  else
    paper_rhs_sse2(m, ref, in, tt, t, x, dx);
}

void vehicle_rhs(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
                 double t, const double* x, double* dx) noexcept {
  TimeTermsCache tt;
  vehicle_rhs(m, ref, in, tt, t, x, dx);
}

void ideal_control(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
                   double t, const double* x, double u_bar[2]) noexcept {
  Desired d[kAxes];
  desired_trajectories(m, ref, in, t, d);
  const Lanes u = term_lanes(m, x, d).u_bar;
  u_bar[0] = u[0];
  u_bar[1] = u[1];
}

namespace {

// The trigger path (ū and u̇̂ at every event of the paper family), dispatched like the
// right-hand side (core/isa.hpp).
[[gnu::always_inline]] inline void ideal_control_body(const VehicleModel& m,
                                                      const ReferenceTrajectory& ref,
                                                      const HeldInputs& in, double t,
                                                      const double* x,
                                                      AxisTerms terms[2]) noexcept {
  Desired d[kAxes];
  desired_body(m, ref, in, t, d);
  axis_terms_body(m, x, d, terms);
}
void ideal_control_sse2(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
                        double t, const double* x, AxisTerms terms[2]) noexcept {
  ideal_control_body(m, ref, in, t, x, terms);
}
PLATOON_TARGET_AVX2 void ideal_control_avx2(const VehicleModel& m, const ReferenceTrajectory& ref,
                                            const HeldInputs& in, double t, const double* x,
                                            AxisTerms terms[2]) noexcept {
  ideal_control_body(m, ref, in, t, x, terms);
}

[[gnu::always_inline]] inline void control_derivative_body(
    const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in, double t,
    const double* x, const AxisTerms terms[2], double h, double u_dot[2]) noexcept {
  // One explicit Euler step of the controller state only (the controller never reads the
  // truth); the held measurement stays, the reference and predictions move to t + h.
  const int stride = paper_stride(m);
  StateVector d, y;
  controller_rhs(m, in, x, to_lanes(terms, m.rbf.count), d.data());
  for (int axis = 0; axis < kAxes; ++axis) {
    const double* xa = x + axis * stride;
    const double* da = d.data() + axis * stride;
    double* ya = y.data() + axis * stride;
    ya[slot::p] = xa[slot::p];
    ya[slot::v] = xa[slot::v];
    for (int s = slot::p_hat; s < stride; ++s) ya[s] = xa[s] + h * da[s];
  }
  Desired next[kAxes];
  desired_body(m, ref, in, t + h, next);
  const Lanes ub = term_lanes(m, y.data(), next).u_bar;
  for (int axis = 0; axis < kAxes; ++axis) u_dot[axis] = (ub[axis] - terms[axis].u_bar) / h;
}
void control_derivative_sse2(const VehicleModel& m, const ReferenceTrajectory& ref,
                             const HeldInputs& in, double t, const double* x,
                             const AxisTerms terms[2], double h, double u_dot[2]) noexcept {
  control_derivative_body(m, ref, in, t, x, terms, h, u_dot);
}
PLATOON_TARGET_AVX2 void control_derivative_avx2(const VehicleModel& m,
                                                 const ReferenceTrajectory& ref,
                                                 const HeldInputs& in, double t, const double* x,
                                                 const AxisTerms terms[2], double h,
                                                 double u_dot[2]) noexcept {
  control_derivative_body(m, ref, in, t, x, terms, h, u_dot);
}

}  // namespace

void ideal_control(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
                   double t, const double* x, AxisTerms terms[2]) noexcept {
  if (avx2())
    ideal_control_avx2(m, ref, in, t, x, terms);
  else
    ideal_control_sse2(m, ref, in, t, x, terms);
}

void control_derivative(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
                        double t, const double* x, const double u_bar[2], double h,
                        double u_dot[2]) noexcept {
  AxisTerms terms[2];
  ideal_control(m, ref, in, t, x, terms);
  terms[0].u_bar = u_bar[0];
  terms[1].u_bar = u_bar[1];
  control_derivative(m, ref, in, t, x, terms, h, u_dot);
}

void control_derivative(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
                        double t, const double* x, const AxisTerms terms[2], double h,
                        double u_dot[2]) noexcept {
  if (avx2())
    control_derivative_avx2(m, ref, in, t, x, terms, h, u_dot);
  else
    control_derivative_sse2(m, ref, in, t, x, terms, h, u_dot);
}

}  // namespace platoon::core
