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
  EXPECT_NEAR(n.evaluate(z, w, psi), 2.0 * n.basis(2, z) - n.basis(4, z), 1e-15);
  for (int k = 0; k < 5; ++k) EXPECT_DOUBLE_EQ(psi[k], n.basis(k, z));
}
