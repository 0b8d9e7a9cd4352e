#pragma once
// Internal to core: the bodies of the time-terms cache (core/time_terms.hpp), always inlined, so
// that a family's right-hand side compiled for SSE2 and AVX2 (core/isa.hpp) inlines them into
// each of its versions; core/src/time_terms.cpp gives the out-of-line entries.
#include <cmath>

#include "platoon/core/simd.hpp"
#include "platoon/core/time_terms.hpp"

namespace platoon::core {

// q and q̇ of both axes, in lanes.
struct DesiredLanes {
  simd::Lanes q, qdot;
};

[[gnu::always_inline]] inline DesiredLanes desired_body(const VehicleModel& m,
                                                        const ReferenceTrajectory& ref,
                                                        const HeldInputs& in, double t) noexcept {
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
  if (m.inv_c != 0.0) {  // c a power of two: the same bits as the division (vehicle.hpp)
    sp *= m.inv_c;
    sv *= m.inv_c;
  } else {
    sp /= m.c;
    sv /= m.c;
  }
  return {simd::pair(m.delta) + sp, sv};
}

// Members of TimeTermsCache, as static functions a dispatched body can inline.
struct TimeTermsUpdate {
  [[gnu::always_inline]] static inline void rotate(TimeTermsCache& c, const PlantParams& p,
                                                   double t) noexcept {
    const double dt = t - c.t_anchor_;
    const DisturbanceSines& d = c.sines_;
    double s[3];
    if (c.anchored_ && dt >= 0.0 && dt <= c.window_) {
      // Horner in x² with the Taylor coefficients as constants (multiplications only: the
      // divisions by 6, 20, 42, … were ~8 % of a run). |x| ≤ 0.01, so the first omitted terms,
      // x⁹/9! and x¹⁰/10!, are below 10⁻²⁴.
      constexpr double s3 = -1.0 / 6.0, s5 = 1.0 / 120.0, s7 = -1.0 / 5040.0;
      constexpr double c2 = -0.5, c4 = 1.0 / 24.0, c6 = -1.0 / 720.0, c8 = 1.0 / 40320.0;
      const auto turn = [&](auto x, auto sin_a, auto cos_a) {
        const auto x2 = x * x;
        const auto sx = x + x * x2 * (s3 + x2 * (s5 + x2 * s7));
        const auto cx = 1.0 + x2 * (c2 + x2 * (c4 + x2 * (c6 + x2 * c8)));
        return sin_a * cx + cos_a * sx;
      };
      // The three angles in one four-lane vector (one AVX2 register; the scalar third angle was
      // ~20 instructions per update).
      using simd::Lanes4;
      const Lanes4 s012 =
          turn(Lanes4{d.omega[0], d.omega[1], d.omega[2], d.omega[2]} * dt,
               Lanes4{c.anchor_sin_[0], c.anchor_sin_[1], c.anchor_sin_[2], c.anchor_sin_[2]},
               Lanes4{c.anchor_cos_[0], c.anchor_cos_[1], c.anchor_cos_[2], c.anchor_cos_[2]});
      s[0] = s012[0];
      s[1] = s012[1];
      s[2] = s012[2];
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
      const DesiredLanes d = desired_body(m, ref, in, t);
      c.desired_q_ = d.q;
      c.desired_qdot_ = d.qdot;
      c.t_desired_ = t;
      c.desired_valid_ = true;
    }
  }
};

}  // namespace platoon::core
