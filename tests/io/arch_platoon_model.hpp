#pragma once
// ARCH-COMP's Platoon benchmark as the benchmark defines it (docs/benchmarks-external.md): its
// 9-state matrices A_c (connected) and A_n (disconnected), typed here from the benchmark, not
// from scripts/arch_platoon.py, and PLAD01's switching. The state is (e_1, ė_1, a_1, e_2, ė_2,
// a_2, e_3, ė_3, a_3); the leader's acceleration u enters ė_1 (B = e_2).
#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

namespace arch_platoon {

using Matrix9 = Eigen::Matrix<double, 9, 9>;
using Vector9 = Eigen::Matrix<double, 9, 1>;

inline Matrix9 benchmark_matrix(bool connected) {
  Matrix9 A = Matrix9::Zero();
  A(0, 1) = 1;
  A(1, 2) = -1;
  A(3, 4) = 1;
  A(4, 2) = 1, A(4, 5) = -1;
  A(6, 7) = 1;
  A(7, 5) = 1, A(7, 8) = -1;
  const double r3[] = {1.6050, 4.8680, -3.5754, -0.8198, 0.4270, -0.0450, -0.1942, 0.3626, -0.0946};
  const double r6[] = {0.8718, 3.8140, -0.0754, 1.1936, 3.6258, -3.2396, -0.5950, 0.1294, -0.0796};
  const double r9[] = {0.7132, 3.5730, -0.0964, 0.8472, 3.2568, -0.0876, 1.2726, 3.0720, -3.1356};
  for (int c = 0; c < 9; ++c) {
    A(2, c) = connected || c < 3 ? r3[c] : 0.0;
    A(5, c) = connected || (c >= 3 && c < 6) ? r6[c] : 0.0;
    A(8, c) = r9[c];
  }
  return A;
}

inline bool plad01_connected_at(double t) {
  return t < 5.0 || (t >= 10.0 && t < 15.0);
}

// One step of length h of ẋ = A x + B u with u constant on it, exact: x ← Φ x + G u, from the
// matrix exponential of the augmented system [[A, B], [0, 0]].
struct ExactStep {
  Matrix9 Phi;
  Vector9 G;
  ExactStep(bool connected, double h) {
    Eigen::Matrix<double, 10, 10> M = Eigen::Matrix<double, 10, 10>::Zero();
    M.topLeftCorner<9, 9>() = benchmark_matrix(connected);
    M(1, 9) = 1.0;
    const Eigen::Matrix<double, 10, 10> E = (M * h).exp();
    Phi = E.topLeftCorner<9, 9>();
    G = E.block<9, 1>(0, 9);
  }
};

// The smallest e_j (j = 1, 2, 3) PLAD01 reaches at any instant of the grid t = m·every·h,
// m·every·h <= duration, from x(0) = 0 over every input u in [lo, hi] constant on the steps
// of length h. e_j(t) is linear in the input: e_j(t) = Σ_i w_i u_i with w_i = c^T Φ(t, s_{i+1})
// G_i, so its minimum over the box is Σ_i min(lo·w_i, hi·w_i) — the support function of the
// reachable set in direction −c, the input bang-bang with switches where w changes sign. The
// weights come from the adjoint λ(s_i) = Φ_i^T λ(s_{i+1}), λ(t) = c, run backwards from each t.
// As h → 0 it converges to the minimum over every measurable input (first order in h).
struct ReachableMin {
  double value = 0.0, time = 0.0;
};
inline ReachableMin plad01_reachable_min(int j, double h, int every, double duration, double lo,
                                         double hi) {
  const ExactStep c_step(true, h), n_step(false, h);
  const int steps = static_cast<int>(duration / h + 0.5);
  ReachableMin best{0.0, 0.0};
  for (int m = every; m <= steps; m += every) {
    Vector9 lambda = Vector9::Zero();
    lambda(3 * (j - 1)) = 1.0;
    double e = 0.0;
    for (int i = m - 1; i >= 0; --i) {
      const ExactStep& st = plad01_connected_at(i * h) ? c_step : n_step;
      const double w = lambda.dot(st.G);
      e += std::min(lo * w, hi * w);
      lambda = st.Phi.transpose() * lambda;
    }
    if (e < best.value) best = {e, m * h};
  }
  return best;
}

}  // namespace arch_platoon
