#pragma once
// Gaussian RBF network (MODEL.md §7): ψ_k(z) = exp(−(z − μ_k)²/η²), Δ̂ = Ŵᵀ Ψ(z).
#include <array>
#include <cmath>

namespace platoon::core {

inline constexpr int kMaxBasis = 8;  // fixed capacity keeps every state block allocation-free

struct RbfNetwork {
  int count = 5;
  std::array<double, kMaxBasis> centres{};
  double width = 2.5;  // η

  // ℓ centres evenly spaced on [lo, hi] (MODEL.md §7).
  static RbfNetwork evenly_spaced(int count, double lo, double hi, double width) noexcept {
    RbfNetwork n;
    n.count = count;
    n.width = width;
    for (int k = 0; k < count; ++k)
      n.centres[k] = count == 1 ? 0.5 * (lo + hi) : lo + (hi - lo) * k / (count - 1);
    return n;
  }

  double basis(int k, double z) const noexcept {
    const double d = (z - centres[k]) / width;
    return std::exp(-d * d);
  }

  // Fills psi[0..count) with Ψ(z) and returns Ŵᵀ Ψ(z).
  double evaluate(double z, const double* w, double* psi) const noexcept {
    double s = 0.0;
    for (int k = 0; k < count; ++k) {
      psi[k] = basis(k, z);
      s += w[k] * psi[k];
    }
    return s;
  }
};

}  // namespace platoon::core
