#include <gtest/gtest.h>

#include <cmath>

#include "platoon/core/rbf.hpp"

using namespace platoon::core;

// ψ_k(μ_k) = exp(0) = 1; one width away it is e^{-1}.
TEST(Rbf, BasisIsOneAtItsCentre) {
  const RbfNetwork n = RbfNetwork::evenly_spaced(5, -12, 12, 2.5);
  for (int k = 0; k < 5; ++k) {
    EXPECT_DOUBLE_EQ(n.basis(k, n.centres[k]), 1.0);
    EXPECT_NEAR(n.basis(k, n.centres[k] + 2.5), std::exp(-1.0), 1e-15);
  }
}

// Five centres evenly on [−12, 12] are −12, −6, 0, 6, 12.
TEST(Rbf, CentresEvenlySpaced) {
  const RbfNetwork n = RbfNetwork::evenly_spaced(5, -12, 12, 2.5);
  const double want[5] = {-12, -6, 0, 6, 12};
  for (int k = 0; k < 5; ++k) EXPECT_DOUBLE_EQ(n.centres[k], want[k]);
}

// Ŵᵀ Ψ with Ŵ = e_k picks ψ_k; the filled Ψ matches basis().
TEST(Rbf, EvaluateIsWeightedSum) {
  const RbfNetwork n = RbfNetwork::evenly_spaced(5, -12, 12, 2.5);
  double psi[kMaxBasis];
  const double w[5] = {0, 0, 2.0, 0, -1.0};
  const double z = 3.3;
  EXPECT_NEAR(n.evaluate(z, w, psi), 2.0 * n.basis(2, z) - n.basis(4, z), 1e-12);
  // evaluate() uses the two-exponential recurrence: equal to the direct formula to rounding
  // (the bound of RecurrenceMatchesDirectFormula, with |d_0| + kΔ ≤ 16 here).
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(psi[k], n.basis(k, z), 1e-12 * n.basis(k, z));
}

// The recurrence ψ_{k+1} = ψ_k R s^k against the direct exp(−d_k²) over a wide range of z,
// for several layouts (1, 2, 5 and 8 centres; narrow and wide widths). exp(−x) turns an
// absolute error δ in its argument into a relative error δ, and both formulas' arguments
// (d_0², 2Δd_0, k²Δ², d_k²) are of size (|d_0| + kΔ)² with rounding errors of a few ε times
// that. So the bound is relative, 32ε((|d_0| + kΔ)² + 1), for ψ values down to 1e-290. Far
// from the centres the direct formula takes over, so nothing becomes NaN or infinite.
TEST(Rbf, RecurrenceMatchesDirectFormula) {
  struct Layout {
    int count;
    double lo, hi, width;
  };
  for (const Layout l : {Layout{5, -12, 12, 2.5}, Layout{8, -30, 30, 4.0}, Layout{2, 0, 1, 0.3},
                         Layout{1, -1, 1, 1.0}, Layout{5, -12, 12, 0.5}, Layout{3, -5, 5, 20.0}}) {
    const RbfNetwork n = RbfNetwork::evenly_spaced(l.count, l.lo, l.hi, l.width);
    const double w[kMaxBasis] = {0.3, -1.2, 2.0, 0.7, -0.4, 1.1, -2.2, 0.9};
    for (double z = -200.0; z <= 200.0; z += 0.173) {
      double psi[kMaxBasis];
      const double s = n.evaluate(z, w, psi);
      double direct = 0.0;
      for (int k = 0; k < l.count; ++k) {
        const double b = n.basis(k, z);
        ASSERT_TRUE(std::isfinite(psi[k])) << "count " << l.count << " z " << z;
        const double d0 = std::fabs((z - n.centres[0]) / l.width);
        const double reach = d0 + k * (l.count > 1 ? (n.centres[1] - n.centres[0]) / l.width : 0.0);
        const double rel = 32.0 * 2.220446049250313e-16 * (reach * reach + 1.0);
        if (b > 1e-290)
          ASSERT_NEAR(psi[k], b, rel * b) << "count " << l.count << " k " << k << " z " << z;
        else
          ASSERT_LE(psi[k], 1e-280);
        direct += w[k] * b;
      }
      ASSERT_NEAR(s, direct, 1e-9);  // |w| ≤ 2.2, ψ ≤ 1, the worst rel above ~1e-10
    }
    for (double z : {-1e300, -1e6, 1e6, 1e300}) {
      double psi[kMaxBasis];
      EXPECT_TRUE(std::isfinite(n.evaluate(z, w, psi))) << z;
    }
  }
}

// Editing the layout after evenly_spaced() must not leave the recurrence on stale constants:
// evaluate() then equals the direct formula exactly.
TEST(Rbf, EditedLayoutFallsBackToDirectFormula) {
  RbfNetwork n = RbfNetwork::evenly_spaced(5, -12, 12, 2.5);
  n.width = 3.0;
  n.centres[1] = -5.0;
  const double w[5] = {1, 1, 1, 1, 1};
  double psi[kMaxBasis];
  for (double z : {-13.0, -2.5, 0.0, 4.2, 11.0}) {
    n.evaluate(z, w, psi);
    for (int k = 0; k < 5; ++k) EXPECT_EQ(psi[k], n.basis(k, z)) << k << " " << z;
  }
}
