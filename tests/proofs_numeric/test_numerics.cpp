#include <gtest/gtest.h>

#include <cmath>

#include "platoon/core/topology.hpp"
#include "platoon/proofs_numeric/claim.hpp"
#include "platoon/proofs_numeric/numerics.hpp"

using namespace platoon;

// For A = [[−a, 1], [−b, 0]] and Q = I the three scalar equations of AᵀP + PA = −I are
// 2q = −1, −2ap − 2bq = −1, p − aq − br = 0, so P = [[(1 + b)/(2a), −1/2], [−1/2, (a² + b +
// 1)/(2ab)]].
TEST(Lyapunov, ObserverMatrixClosedForm) {
  const double a = 20, b = 100;
  const Eigen::Matrix2d P = proofs::observer_lyapunov(a, b);
  EXPECT_NEAR(P(0, 0), (1 + b) / (2 * a), 1e-12);
  EXPECT_NEAR(P(0, 1), -0.5, 1e-12);
  EXPECT_NEAR(P(1, 0), -0.5, 1e-12);
  EXPECT_NEAR(P(1, 1), (a * a + b + 1) / (2 * a * b), 1e-12);
  const Eigen::Matrix2d A = proofs::observer_matrix(a, b);
  EXPECT_NEAR((A.transpose() * P + P * A + Eigen::Matrix2d::Identity()).norm(), 0.0, 1e-12);
}

// A general 3×3 Hurwitz matrix: the residual of the solved equation vanishes, P is SPD.
TEST(Lyapunov, GeneralResidual) {
  Eigen::Matrix3d A;
  A << -3, 1, 0.5, 0, -2, 1, 0.2, 0, -1;
  const Eigen::MatrixXd P = proofs::solve_lyapunov(A, Eigen::Matrix3d::Identity());
  EXPECT_NEAR((A.transpose() * P + P * A + Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(P).eigenvalues().minCoeff(), 0.0);
}

// If Δ is exactly representable (Δ = Ψᵀ w for a known w), the fit returns w and Θ* ≈ 0. The
// lateral resistance −k_y v/m with k_y = 0 is zero: W* = 0.
TEST(IdealWeights, RecoversZeroUncertainty) {
  core::PlantParams p;
  p.k_y = 0.0;
  const core::RbfNetwork rbf = core::RbfNetwork::evenly_spaced(5, -12, 12, 2.5);
  const proofs::IdealWeights w = proofs::fit_ideal_weights(rbf, p, 1, -1, 1);
  for (double x : w.w) EXPECT_NEAR(x, 0.0, 1e-12);
  EXPECT_NEAR(w.theta, 0.0, 1e-12);
}

// The longitudinal fit is a good approximator over a wide range: the residual bound Θ* is the
// largest misfit, and the RBF reproduces Δ at a grid point to within it.
TEST(IdealWeights, ResidualBoundsTheMisfit) {
  core::PlantParams p;
  const core::RbfNetwork rbf = core::RbfNetwork::evenly_spaced(5, -12, 12, 2.5);
  const proofs::IdealWeights w = proofs::fit_ideal_weights(rbf, p, 0, 5, 15);
  double psi[core::kMaxBasis];
  for (double v = 5; v <= 15; v += 0.025) {
    const double fit = rbf.evaluate(v, w.w.data(), psi);
    EXPECT_LE(std::fabs(fit - core::lumped_uncertainty(p, 0, v)), w.theta + 1e-12);
  }
}

// Υ from a trace whose ū is a ramp of slope 3 (and −2 on y): the estimate is exactly 3 and 2;
// an interval with a packet arrival (a jump of 10 in ū) is excluded and counted.
TEST(Upsilon, RampSlopeAndJumpExclusion) {
  std::vector<rt::SampleRow> rows(100);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    rows[k].t = 1e-3 * static_cast<double>(k);
    rows[k].u_bar[0] = 3.0 * rows[k].t + (k >= 50 ? 10.0 : 0.0);
    rows[k].u_bar[1] = -2.0 * rows[k].t;
  }
  const proofs::Upsilon u = proofs::estimate_upsilon(rows, {0.0495});
  EXPECT_NEAR(u.value[0], 3.0, 1e-9);
  EXPECT_NEAR(u.value[1], 2.0, 1e-9);
  EXPECT_EQ(u.jumps, 1u);
}

// V = V0 e^{−t} + 1 satisfies V̇ = −(V − 1): α = 1, β = 1 exactly; the fit finds an α with
// β/α ≤ V(t_settle) and the largest such one on the grid is ≥ 1.
TEST(AlphaBeta, ExponentialWithOffset) {
  proofs::LyapunovSeries s;
  for (int k = 0; k <= 2000; ++k) {
    const double t = 0.005 * k;
    s.t.push_back(t);
    s.V.push_back(9.0 * std::exp(-t) + 1.0);
  }
  for (std::size_t k = 0; k + 1 < s.t.size(); ++k) {
    s.Vdot.push_back((s.V[k + 1] - s.V[k]) / (s.t[k + 1] - s.t[k]));
    s.clean.push_back(1);
  }
  s.Vdot.push_back(0);
  s.clean.push_back(0);
  const double V_settle = 9.0 * std::exp(-5.0) + 1.0;
  const proofs::AlphaBeta ab = proofs::fit_alpha_beta(s, V_settle);
  ASSERT_TRUE(ab.found);
  EXPECT_LE(ab.beta / ab.alpha, V_settle);
  EXPECT_GE(ab.alpha, 1.0);
}

// C5's two sides agree on the predecessor chain (eigenvalues 1) and on a graph with AV3 cut off
// (an eigenvalue 0: the row of a vehicle with no in-edges is zero).
TEST(TopologyCondition, EigenvaluesMatchSpanningTree) {
  const core::Topology good = core::Topology::build({core::TopologyKind::predecessor, {}, {}}, 5);
  EXPECT_NEAR(proofs::min_real_eigenvalue(good.H()), 1.0, 1e-12);
  const core::Topology bad(4, {{0, 1}, {1, 2}, {2, 4}});
  EXPECT_FALSE(bad.admissible());
  EXPECT_NEAR(proofs::min_real_eigenvalue(bad.H()), 0.0, 1e-12);
}

// An admissible tree whose H (eigenvalues 1, 1, 1, 2, 2: a lower triangle in the order
// 1, 2, 4, 5, 3) defeats Eigen's real Schur iteration, which then reports no convergence and
// all-zero eigenvalues: C5 said "the two tests disagree" (found by RandomTopology.
// ClaimsHoldUnderSelf, seed 2527280073220566302). The claim's eigenvalues must be 1, and C5
// must pass it.
TEST(TopologyCondition, EigenvaluesOfATreeTheRealSchurIterationMisses) {
  const core::Topology t(5, {{0, 4}, {0, 2}, {4, 5}, {0, 1}, {5, 3}, {2, 4}, {2, 3}});
  ASSERT_TRUE(t.admissible());
  EXPECT_NE(Eigen::EigenSolver<Eigen::MatrixXd>(t.H(), false).info(), Eigen::Success)
      << "Eigen now converges here: the test no longer exercises the fallback";
  EXPECT_NEAR(proofs::min_real_eigenvalue(t.H()), 1.0, 1e-6);
  const core::Scenario s = core::linear_scenario();
  const core::PlatoonModel pm = core::build_platoon(s);
  const rt::Recording rec;
  const rt::PlatoonMetrics metrics;
  const auto v = proofs::claim("C5").check({s, pm, t, rec, metrics}).verdicts;
  ASSERT_EQ(v.size(), 1u);
  EXPECT_TRUE(v[0].pass) << v[0].detail;
  EXPECT_EQ(v[0].detail.find("BUG"), std::string::npos) << v[0].detail;
}

// V of a recording: with one vehicle at a hand-made state the series is that vehicle's V_i at
// every sample; an interval with a packet arrival is marked unclean and counted, and V̇ is the
// forward difference elsewhere.
TEST(LyapunovSeries, JumpIntervalsExcluded) {
  const core::Scenario s = core::linear_scenario();
  const core::PlatoonModel pm = core::build_platoon(s);
  rt::Recording rec;
  rec.samples.resize(1);
  rec.triggers.resize(1);
  rec.arrivals = {{0.0025}};
  for (int k = 0; k < 5; ++k) {
    rt::SampleRow r;
    r.t = 0.001 * k;
    r.z1[0] = 1.0 - 0.1 * k;  // ½ z1² decreases
    rec.samples[0].push_back(r);
  }
  std::vector<proofs::AxisWeights> ideal(1);
  for (auto& w : ideal[0]) w.w.assign(5, 0.0);
  const proofs::LyapunovSeries ls = proofs::lyapunov_series(pm, rec, ideal);
  ASSERT_EQ(ls.V.size(), 5u);
  EXPECT_NEAR(ls.V[0], 0.5, 1e-12);  // W̃ = Θ̃ = 0, e_o = 0: only ½ z1²
  EXPECT_NEAR(ls.Vdot[0], (0.5 * 0.81 - 0.5) / 0.001, 1e-9);
  EXPECT_EQ(ls.clean[2], 0);  // [2 ms, 3 ms] contains the arrival at 2.5 ms
  EXPECT_EQ(ls.clean[1], 1);
  EXPECT_EQ(ls.jumps, 1u);
}
