// The paper family's laws (docs/model.md §6–§8): the observer, the command filters, the
// adaptive laws and ū, in two-lane vectors (one lane per axis) and, for a pair of vehicles, in
// four AVX2 lanes; each compiled for SSE2 and AVX2 (core/isa.hpp).
#include <cmath>

#include "../time_terms_body.hpp"
#include "platoon/core/isa.hpp"
#include "platoon/core/paper_controller.hpp"
#include "platoon/core/plant_model.hpp"
#include "platoon/core/simd.hpp"

namespace platoon::core {

namespace {

using simd::Lanes;

// The paper's layout (axis_size): VehicleModel::axis_stride() for this family, from the
// constants the right-hand side reads anyway.
[[gnu::always_inline]] inline int paper_stride(const VehicleModel& m) noexcept {
  return axis_size(paper_constants(m).rbf.count);
}
[[gnu::always_inline]] inline const ControllerGains& gains_of(const VehicleModel& m) noexcept {
  return paper_constants(m).gains;
}
[[gnu::always_inline]] inline const RbfNetwork& rbf_of(const VehicleModel& m) noexcept {
  return paper_constants(m).rbf;
}

}  // namespace

namespace {

using simd::Lanes4;

// N vehicles' both axes in one vector: lane 2v + a holds vehicle v's axis a (simd.hpp). N = 1
// is every caller's but one; N = 2 is the fused pair of the AVX2 right-hand side
// (vehicle_rhs_two), whose vector instructions serve two vehicles (filling and emptying the
// lanes does not: a pair costs ~1.9 single evaluations in instructions, docs/benchmarks.md). Every
// lane operation is the scalar formula's, so a vehicle's results do not depend on N.
template <int N>
struct Batch {
  using V = std::conditional_t<N == 1, Lanes, Lanes4>;
  const VehicleModel* m[N];
  const double* x[N];
  int stride;
  int basis;  // ℓ, the same for every vehicle of the batch

  // f(v, a) in lane 2v + a.
  template <class F>
  [[gnu::always_inline]] static V lanes(F f) noexcept {
    if constexpr (N == 1)
      return V{f(0, 0), f(0, 1)};
    else
      return V{f(0, 0), f(0, 1), f(1, 0), f(1, 1)};
  }
  // State entry s of each axis block.
  [[gnu::always_inline]] V load(int s) const noexcept {
    return lanes([&](int v, int a) { return x[v][a * stride + s]; });
  }
  [[gnu::always_inline]] void store(double* const dx[N], int s, V value) const noexcept {
    for (int v = 0; v < N; ++v)
      for (int a = 0; a < kAxes; ++a) dx[v][a * stride + s] = value[2 * v + a];
  }
  [[gnu::always_inline]] V gain(double ControllerGains::*g) const noexcept {
    return lanes([&](int v, int) { return gains_of(*m[v]).*g; });
  }
  [[gnu::always_inline]] V gain(double (ControllerGains::*g)[2]) const noexcept {
    return lanes([&](int v, int a) { return (gains_of(*m[v]).*g)[a]; });
  }
  // Each vehicle's two lanes side by side.
  [[gnu::always_inline]] static V join(const Lanes (&l)[N]) noexcept {
    if constexpr (N == 1)
      return l[0];
    else
      return __builtin_shufflevector(l[0], l[1], 0, 1, 2, 3);
  }
  [[gnu::always_inline]] static V held(const HeldInputs* const in[N],
                                       double (HeldInputs::*f)[2]) noexcept {
    return lanes([&](int v, int a) { return (in[v]->*f)[a]; });
  }
};

// axis_terms in lanes.
template <class V>
struct TermLanes {
  V qdot, z1, z2, alpha, nn, tanh_z2, u_bar;
  V psi[kMaxBasis];
};

// Ŵᵀ Ψ(v̂) and Ψ: one vehicle through its network's evaluate (with the direct formula where
// the recurrence does not apply); two through the recurrence in four lanes, or false when either
// network or input needs the direct formula (the caller then evaluates them one by one).
template <int N, class V>
[[gnu::always_inline]] inline bool network(const Batch<N>& b, V v_hat, TermLanes<V>& a) noexcept {
  if constexpr (N == 1) {
    a.nn = rbf_of(*b.m[0]).evaluate(v_hat, b.x[0] + paper_slot::w,
                                    b.x[0] + b.stride + paper_slot::w, a.psi);
    return true;
  } else {
    const RbfNetwork::Recurrence r0 = rbf_of(*b.m[0]).recurrence(),
                                 r1 = rbf_of(*b.m[1]).recurrence();
    if (!r0.ready || !r1.ready) return false;
    const auto both = [](double c0, double c1) { return V{c0, c0, c1, c1}; };
    const double* const w[4] = {b.x[0] + paper_slot::w, b.x[0] + b.stride + paper_slot::w,
                                b.x[1] + paper_slot::w, b.x[1] + b.stride + paper_slot::w};
    simd::Mask4 ok;
    a.nn = RbfNetwork::recurrence_lanes(
        v_hat, both(r0.mu0, r1.mu0), both(r0.inv_width, r1.inv_width), both(r0.spacing, r1.spacing),
        both(r0.ratio_step, r1.ratio_step), rbf_of(*b.m[0]).count, w, a.psi, ok);
    return simd::all(ok);
  }
}

// The terms at the batch's states with desired trajectories q, q̇ (lane 2v + axis); false only
// for a pair whose networks need the direct formula (network above).
// WithUBar false: the right-hand side does not need ū. (Unrolling for a compile-time ℓ = 5 was
// tried and was ~20 % slower: the unrolled Ψ exhausted the 16 vector registers.)
template <bool WithUBar, int N, class V = typename Batch<N>::V>
[[gnu::always_inline]] inline bool batch_terms(const Batch<N>& b, V q, V qdot,
                                               TermLanes<V>& a) noexcept {
  const V p_hat = b.load(paper_slot::p_hat), v_hat = b.load(paper_slot::v_hat),
          phi = b.load(paper_slot::phi), varphi = b.load(paper_slot::varphi),
          theta = b.load(paper_slot::theta);
  a.qdot = qdot;
  a.z1 = p_hat - q;
  a.alpha = -b.gain(&ControllerGains::K1) * a.z1;
  a.z2 = v_hat - phi - varphi;
  if (!network(b, v_hat, a)) return false;
  a.tanh_z2 = simd::detail::tanh_of(a.z2 / b.gain(&ControllerGains::epsilon));
  // ū = −z1 − K2 z2 + C1(q̇ − φ) + C2(α − ϕ) − Ŵᵀ Ψ(v̂) − Θ̂ tanh(z2/ε)  (docs/model.md §8)
  if constexpr (WithUBar)
    a.u_bar = -a.z1 - b.gain(&ControllerGains::K2) * a.z2 +
              b.gain(&ControllerGains::C1) * (a.qdot - phi) +
              b.gain(&ControllerGains::C2) * (a.alpha - varphi) - a.nn - theta * a.tanh_z2;
  return true;
}

// One vehicle's terms (stride: its layout's, or a compile-time one).
template <bool WithUBar = true, int Stride = 0>
[[gnu::always_inline]] inline TermLanes<Lanes> term_lanes(const VehicleModel& m, const double* x,
                                                          const DesiredLanes& d) noexcept {
  const Batch<1> b{{&m}, {x}, Stride != 0 ? Stride : paper_stride(m), rbf_of(m).count};
  TermLanes<Lanes> a;
  batch_terms<WithUBar>(b, d.q, d.qdot, a);
  return a;
}

[[gnu::always_inline]] inline TermLanes<Lanes> to_lanes(const AxisTerms t[2], int basis) noexcept {
  TermLanes<Lanes> a;
  a.qdot = Lanes{t[0].d.qdot, t[1].d.qdot};
  a.z1 = Lanes{t[0].z1, t[1].z1};
  a.z2 = Lanes{t[0].z2, t[1].z2};
  a.alpha = Lanes{t[0].scratch[paper_terms::alpha], t[1].scratch[paper_terms::alpha]};
  a.nn = Lanes{t[0].scratch[paper_terms::nn], t[1].scratch[paper_terms::nn]};
  a.tanh_z2 = Lanes{t[0].scratch[paper_terms::tanh_z2], t[1].scratch[paper_terms::tanh_z2]};
  a.u_bar = Lanes{t[0].u_bar, t[1].u_bar};
  for (int k = 0; k < basis; ++k)
    a.psi[k] = Lanes{t[0].scratch[paper_terms::psi + k], t[1].scratch[paper_terms::psi + k]};
  return a;
}

// Observer (§6), command filters and adaptive laws (§8) on both axes; writes the controller
// entries of dx (p̂ … Ŵ), not the truth's.
template <int N, class V>
[[gnu::always_inline]] inline void batch_controller_rhs(const Batch<N>& b,
                                                        const HeldInputs* const in[N],
                                                        const TermLanes<V>& a,
                                                        double* const dx[N]) noexcept {
  const V p_hat = b.load(paper_slot::p_hat), v_hat = b.load(paper_slot::v_hat),
          phi = b.load(paper_slot::phi), varphi = b.load(paper_slot::varphi),
          theta = b.load(paper_slot::theta);
  const V innov = Batch<N>::held(in, &HeldInputs::p_meas) - p_hat;
  b.store(dx, paper_slot::p_hat, v_hat + b.gain(&ControllerGains::L1) * innov);
  b.store(dx, paper_slot::v_hat,
          Batch<N>::held(in, &HeldInputs::u) + a.nn + b.gain(&ControllerGains::L2) * innov);
  b.store(dx, paper_slot::phi, b.gain(&ControllerGains::C1) * (a.qdot - phi));
  b.store(dx, paper_slot::varphi, b.gain(&ControllerGains::C2) * (a.alpha - varphi));
  b.store(dx, paper_slot::theta,
          b.gain(&ControllerGains::gamma_Theta) *
              (a.z2 * a.tanh_z2 - b.gain(&ControllerGains::sigma_Theta) * theta));
  const V gamma = b.gain(&ControllerGains::Gamma), sigma = b.gain(&ControllerGains::sigma_W);
  for (int k = 0; k < b.basis; ++k)
    b.store(dx, paper_slot::w + k, gamma * (a.psi[k] * a.z2 - sigma * b.load(paper_slot::w + k)));
}

// One vehicle's.
template <int Stride = 0>
[[gnu::always_inline]] inline void controller_rhs(const VehicleModel& m, const HeldInputs& in,
                                                  const double* x, const TermLanes<Lanes>& a,
                                                  double* dx) noexcept {
  const Batch<1> b{{&m}, {x}, Stride != 0 ? Stride : paper_stride(m), rbf_of(m).count};
  const HeldInputs* const held[1] = {&in};
  double* const out[1] = {dx};
  batch_controller_rhs(b, held, a, out);
}

[[gnu::always_inline]] inline void axis_terms_body(const VehicleModel& m, const double* x,
                                                   const DesiredLanes& d,
                                                   AxisTerms out[2]) noexcept {
  const TermLanes<Lanes> a = term_lanes(m, x, d);
  for (int axis = 0; axis < kAxes; ++axis) {
    AxisTerms& t = out[axis];
    t.d = {d.q[axis], d.qdot[axis]};
    t.z1 = a.z1[axis];
    t.z2 = a.z2[axis];
    t.scratch[paper_terms::alpha] = a.alpha[axis];
    t.scratch[paper_terms::nn] = a.nn[axis];
    t.scratch[paper_terms::tanh_z2] = a.tanh_z2[axis];
    t.u_bar = a.u_bar[axis];
    for (int k = 0; k < rbf_of(m).count; ++k) t.scratch[paper_terms::psi + k] = a.psi[k][axis];
  }
}

}  // namespace

void axis_terms(const VehicleModel& m, const double* x, const Desired d[2],
                AxisTerms out[2]) noexcept {
  axis_terms_body(m, x, {Lanes{d[0].q, d[1].q}, Lanes{d[0].qdot, d[1].qdot}}, out);
}

namespace {

// The truth's derivatives (docs/model.md §3): the point-mass inlined, another plant by its call.
[[gnu::always_inline]] inline void plant_rhs(const VehicleModel& m, const HeldInputs& in,
                                             const TimeTermsCache& tt, int stride, const double* x,
                                             double* dx) noexcept {
  if (paper_constants(m).inline_point_mass) {  // the point-mass plant's rhs (docs/model.md §3)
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
}

template <int Stride = 0>
[[gnu::always_inline]] inline void vehicle_rhs_body(const VehicleModel& m, const HeldInputs& in,
                                                    const TimeTermsCache& tt, const double* x,
                                                    double* dx) noexcept {
  const int stride = Stride != 0 ? Stride : paper_stride(m);
  const TermLanes<Lanes> a = term_lanes<false, Stride>(m, x, {tt.desired_q(), tt.desired_qdot()});
  plant_rhs(m, in, tt, stride, x, dx);
  controller_rhs<Stride>(m, in, x, a, dx);
}

// vehicle_rhs_body with the compile-time layout when the vehicle has it.
[[gnu::always_inline]] inline void vehicle_rhs_any_layout(const VehicleModel& m,
                                                          const HeldInputs& in,
                                                          const TimeTermsCache& tt, const double* x,
                                                          double* dx) noexcept {
  if (rbf_of(m).count == kPaperBasis)
    vehicle_rhs_body<kPaperStride>(m, in, tt, x, dx);
  else
    vehicle_rhs_body(m, in, tt, x, dx);
}

// Two vehicles of layout kPaperStride in four lanes; false (nothing written) when their
// networks need the direct formula.
[[gnu::always_inline]] inline bool vehicle_rhs_pair_body(const VehicleModel* const m[2],
                                                         const HeldInputs* const in[2],
                                                         TimeTermsCache* const tt[2],
                                                         const double* const x[2],
                                                         double* const dx[2]) noexcept {
  const Batch<2> b{{m[0], m[1]}, {x[0], x[1]}, kPaperStride, kPaperBasis};
  const Lanes q[2] = {tt[0]->desired_q(), tt[1]->desired_q()},
              qdot[2] = {tt[0]->desired_qdot(), tt[1]->desired_qdot()};
  TermLanes<Lanes4> a;
  if (!batch_terms<false>(b, Batch<2>::join(q), Batch<2>::join(qdot), a)) return false;
  for (int v = 0; v < 2; ++v) plant_rhs(*m[v], *in[v], *tt[v], kPaperStride, x[v], dx[v]);
  batch_controller_rhs(b, in, a, dx);
  return true;
}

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
  vehicle_rhs_any_layout(m, in, tt, x, dx);
}
PLATOON_TARGET_AVX2 void paper_rhs_avx2(const VehicleModel& m, const ReferenceTrajectory& ref,
                                        const HeldInputs& in, TimeTermsCache& tt, double t,
                                        const double* x, double* dx) noexcept {
  TimeTermsUpdate::update(tt, m, ref, in, t);
  vehicle_rhs_any_layout(m, in, tt, x, dx);
}

}  // namespace

void vehicle_rhs(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
                 TimeTermsCache& tt, double t, const double* x, double* dx) noexcept {
  if (avx2())
    paper_rhs_avx2(m, ref, in, tt, t, x, dx);
  else
    paper_rhs_sse2(m, ref, in, tt, t, x, dx);
}

namespace {
// Two vehicles' caches and right-hand sides, fused in four AVX2 lanes when both have the
// paper's layout (ℓ = 5) and the recurrence applies; otherwise one by one. Under SSE2 a
// four-lane vector is two registers, which spilled: the pair is then evaluated one by one.
PLATOON_TARGET_AVX2 void paper_rhs_two_avx2(const VehicleModel* const m[2],
                                            const ReferenceTrajectory& ref,
                                            const HeldInputs* const in[2],
                                            TimeTermsCache* const tt[2], const double t[2],
                                            const double* const x[2],
                                            double* const dx[2]) noexcept {
  for (int v = 0; v < 2; ++v) TimeTermsUpdate::update(*tt[v], *m[v], ref, *in[v], t[v]);
  if (rbf_of(*m[0]).count == kPaperBasis && rbf_of(*m[1]).count == kPaperBasis &&
      vehicle_rhs_pair_body(m, in, tt, x, dx))
    return;
  for (int v = 0; v < 2; ++v) {
    vehicle_rhs_any_layout(*m[v], *in[v], *tt[v], x[v], dx[v]);
  }
}
}  // namespace

void vehicle_rhs_two(const VehicleModel* const m[2], const ReferenceTrajectory& ref,
                     const HeldInputs* const in[2], TimeTermsCache* const tt[2], const double t[2],
                     const double* const x[2], double* const dx[2]) noexcept {
  if (avx2()) {
    paper_rhs_two_avx2(m, ref, in, tt, t, x, dx);
  } else {
    for (int v = 0; v < 2; ++v) paper_rhs_sse2(*m[v], ref, *in[v], *tt[v], t[v], x[v], dx[v]);
  }
}

void vehicle_rhs(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
                 double t, const double* x, double* dx) noexcept {
  TimeTermsCache tt;
  vehicle_rhs(m, ref, in, tt, t, x, dx);
}

void ideal_control(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
                   double t, const double* x, double u_bar[2]) noexcept {
  const Lanes u = term_lanes(m, x, desired_body(m, ref, in, t)).u_bar;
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
  axis_terms_body(m, x, desired_body(m, ref, in, t), terms);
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
  controller_rhs(m, in, x, to_lanes(terms, rbf_of(m).count), d.data());
  for (int axis = 0; axis < kAxes; ++axis) {
    const double* xa = x + axis * stride;
    const double* da = d.data() + axis * stride;
    double* ya = y.data() + axis * stride;
    ya[slot::p] = xa[slot::p];
    ya[slot::v] = xa[slot::v];
    for (int s = paper_slot::p_hat; s < stride; ++s) ya[s] = xa[s] + h * da[s];
  }
  const Lanes ub = term_lanes(m, y.data(), desired_body(m, ref, in, t + h)).u_bar;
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
