#pragma once
// Gaussian RBF network (docs/model.md §7): ψ_k(z) = exp(−(z − μ_k)²/η²), Δ̂ = Ŵᵀ Ψ(z).
#include <array>
#include <cmath>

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
    return std::exp(-d * d);
  }

  // Fills psi[0..count) with Ψ(z) and returns Ŵᵀ Ψ(z).
  //
  // Evenly spaced centres, d_k = (z − μ_k)/η = d_0 − kΔ: ψ_{k+1}/ψ_k = exp(2Δd_k − Δ²)
  // = R s^k with R = exp(2Δd_0 − Δ²) and s = exp(−2Δ²) a constant, so two exponentials per
  // call instead of ℓ (the RBFs were ~30 % of a run). The relative error is a few 1e-15, as
  // for the direct formula, whose argument d² carries a rounding error of that size too. Far
  // from the centres (|d_0| ≥ 26, where ψ_0 would leave the normal range) it falls back to
  // the direct formula.
  double evaluate(double z, const double* w, double* psi) const noexcept {
    if (recurrence_ && prepared_.matches(*this)) {
      const double d0 = (z - centres[0]) * inv_width_;
      const double e = 2.0 * spacing_ * d0;
      if (d0 * d0 < 676.0 && std::fabs(e) < 700.0) {
        double p = std::exp(-d0 * d0);
        double r = std::exp(e - spacing_ * spacing_);
        psi[0] = p;
        for (int k = 1; k < count; ++k) {
          p *= r;
          r *= ratio_step_;
          psi[k] = p;
        }
        return dot(w, psi);
      }
    }
    for (int k = 0; k < count; ++k) psi[k] = basis(k, z);
    return dot(w, psi);
  }

 private:
  // A separate pass, so the sum stays in a register (inside the basis loop it was spilled
  // around the exp calls).
  double dot(const double* w, const double* psi) const noexcept {
    double s = 0.0;
    for (int k = 0; k < count; ++k) s += w[k] * psi[k];
    return s;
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
