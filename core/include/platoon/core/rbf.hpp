#pragma once
// Gaussian RBF network (docs/model.md §7): ψ_k(z) = exp(−(z − μ_k)²/η²), Δ̂ = Ŵᵀ Ψ(z).
#include <array>
#include <cmath>

#include "platoon/core/simd.hpp"

namespace platoon::core {

inline constexpr int kMaxBasis = 8;  // fixed capacity keeps every state block allocation-free

struct RbfNetwork {
  int count = 5;
  std::array<double, kMaxBasis> centres{};
  double width = 2.5;  // η

  // ℓ centres evenly spaced on [lo, hi] (docs/model.md §7).
  static RbfNetwork evenly_spaced(int count, double lo, double hi, double width) noexcept {
    RbfNetwork n;
    n.count = count;
    n.width = width;
    for (int k = 0; k < count; ++k)
      n.centres[k] = count == 1 ? 0.5 * (lo + hi) : lo + (hi - lo) * k / (count - 1);
    if (count > 1) {
      n.inv_width_ = 1.0 / width;
      n.spacing_ = (n.centres[1] - n.centres[0]) * n.inv_width_;
      n.ratio_step_ = std::exp(-2.0 * n.spacing_ * n.spacing_);
      // The recurrence below multiplies by s^k; beyond this the factors under/overflow.
      n.recurrence_ = 2.0 * n.spacing_ * n.spacing_ * (count - 1) < 600.0;
      n.prepared_ = {count, width, n.centres[0], n.centres[1]};
    }
    return n;
  }

  double basis(int k, double z) const noexcept {
    const double d = (z - centres[k]) / width;
    return simd::exp(-d * d);
  }

  // Ψ and Ŵᵀ Ψ of both axes at once (simd.hpp): z = (v̂_x, v̂_y), w_x and w_y the axes'
  // weights; fills psi[0..count) with (ψ_k(z_x), ψ_k(z_y)) and returns (Ŵ_xᵀ Ψ, Ŵ_yᵀ Ψ).
  //
  // Evenly spaced centres, d_k = (z − μ_k)/η = d_0 − kΔ: ψ_{k+1}/ψ_k = exp(2Δd_k − Δ²)
  // = R s^k with R = exp(2Δd_0 − Δ²) and s = exp(−2Δ²) a constant, so two exponentials per
  // call instead of ℓ (the RBFs were ~30 % of a run). The relative error is up to ~4e-14 for
  // v̂ in [−14, 14] (168 ε for ψ_4 at ℓ = 5, against long double), as for the direct formula
  // (165 ε), whose argument d² carries a rounding error of d² ε: the exponents' roundings, not
  // the method, set it (tests/core/test_reference_rhs.cpp bounds both by them). Far
  // from the centres (|d_0| ≥ 26, where ψ_0 would leave the normal range) a lane falls back to
  // the direct formula; the other lane keeps the recurrence.
  //
  // Always inlined, so that it is compiled for the caller's instruction set (core/isa.hpp); the
  // rare direct formula is out of line.
  [[gnu::always_inline]] inline simd::Lanes evaluate(simd::Lanes z, const double* w_x,
                                                     const double* w_y,
                                                     simd::Lanes* psi) const noexcept {
    using simd::Lanes;
    if (!recurrence_ready()) [[unlikely]]
      return evaluate_direct(z, w_x, w_y, psi, Lanes{0.0, 0.0}, simd::Mask{0, 0});
    const double* const w[2] = {w_x, w_y};
    simd::Mask ok;
    const Lanes s = recurrence_lanes(z, simd::splat<Lanes>(centres[0]),
                                     simd::splat<Lanes>(inv_width_), simd::splat<Lanes>(spacing_),
                                     simd::splat<Lanes>(ratio_step_), count, w, psi, ok);
    if (!simd::all(ok)) [[unlikely]]
      return evaluate_direct(z, w_x, w_y, psi, s, ok);
    return s;
  }

  // The recurrence's constants, for an evaluation of several vehicles' networks in one vector
  // (the fused pair, core/src/controller.cpp); ready false: use evaluate().
  struct Recurrence {
    bool ready;
    double mu0, inv_width, spacing, ratio_step;
  };
  Recurrence recurrence() const noexcept {
    return {recurrence_ready(), centres[0], inv_width_, spacing_, ratio_step_};
  }

  // The recurrence on lanes of any width (simd::Lanes, simd::Lanes4): lane l evaluates input
  // z[l] with the constants in lane l of mu0 … ratio_step and the weights w[l][0..count); fills
  // psi and returns Ŵᵀ Ψ. `ok` is false in a lane whose input is too far from the centres for
  // the recurrence (its results are then not valid: use the direct formula). The same
  // operations, lane by lane, as the scalar derivation above.
  template <class V, class M>
  [[gnu::always_inline]] static inline V recurrence_lanes(V z, V mu0, V inv_width, V spacing,
                                                          V ratio_step, int count,
                                                          const double* const w[], V* psi,
                                                          M& ok) noexcept {
    const V d0 = (z - mu0) * inv_width;
    const V e = 2.0 * spacing * d0;
    ok = (d0 * d0 < 676.0) & (simd::abs(e) < 700.0);
    V p, r;
    simd::exp_two(-d0 * d0, e - spacing * spacing, p, r);
    // The sum in the same pass: reading ψ back from memory right after storing it stalled on
    // store forwarding (~10 % of a run).
    V s = {};
    psi[0] = p;
    s += weights<V>(w, 0) * p;
    for (int k = 1; k < count; ++k) {
      p *= r;
      r *= ratio_step;
      psi[k] = p;
      s += weights<V>(w, k) * p;
    }
    return s;
  }

  // One network input: lane 0 of the two-lane evaluation, so a scalar caller gets the same
  // bits as the right-hand side.
  double evaluate(double z, const double* w, double* psi) const noexcept {
    simd::Lanes lanes[kMaxBasis];
    const double s = evaluate(simd::Lanes{z, z}, w, w, lanes)[0];
    for (int k = 0; k < count; ++k) psi[k] = lanes[k][0];
    return s;
  }

 private:
  // The direct formula on the lanes where `keep` is false; s and psi hold the other lanes'.
  [[gnu::noinline]] simd::Lanes evaluate_direct(simd::Lanes z, const double* w_x, const double* w_y,
                                                simd::Lanes* psi, simd::Lanes s,
                                                simd::Mask keep) const noexcept {
    const double* w[2] = {w_x, w_y};
    for (int lane = 0; lane < 2; ++lane) {
      if (keep[lane] != 0) continue;
      double sum = 0.0;
      for (int k = 0; k < count; ++k) {
        psi[k][lane] = basis(k, z[lane]);
        sum += w[lane][k] * psi[k][lane];
      }
      s[lane] = sum;
    }
    return s;
  }

  bool recurrence_ready() const noexcept { return recurrence_ && prepared_.matches(*this); }
  // (w[0][k], w[1][k], …): weight k of each lane.
  template <class V>
  [[gnu::always_inline]] static V weights(const double* const w[], int k) noexcept {
    if constexpr (simd::kLanesOf<V> == 2)
      return V{w[0][k], w[1][k]};
    else
      return V{w[0][k], w[1][k], w[2][k], w[3][k]};
  }

  // The network evenly_spaced() prepared the recurrence for; a caller that edits count, width
  // or the centres afterwards gets the direct formula.
  struct Prepared {
    int count = 0;
    double width = 0, mu0 = 0, mu1 = 0;
    bool matches(const RbfNetwork& n) const noexcept {
      return n.count == count && n.width == width && n.centres[0] == mu0 && n.centres[1] == mu1;
    }
  };
  Prepared prepared_;
  double inv_width_ = 0.0;   // 1/η
  double spacing_ = 0.0;     // Δ = (μ_1 − μ_0)/η
  double ratio_step_ = 0.0;  // s = exp(−2Δ²)
  bool recurrence_ = false;
};

}  // namespace platoon::core
