#include "platoon/proofs_numeric/numerics.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "platoon/core/paper_controller.hpp"

namespace platoon::proofs {

// The Lyapunov function of the paper's proof reads the paper family's state and gains.
using core::paper_slot::p;
using core::paper_slot::p_hat;
using core::paper_slot::theta;
using core::paper_slot::v;
using core::paper_slot::v_hat;
using core::paper_slot::w;

Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q) {
  const Eigen::Index n = A.rows();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd K(n * n, n * n);
  // vec(Aᵀ P) = (I ⊗ Aᵀ) vec(P); vec(P A) = (Aᵀ ⊗ I) vec(P).
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      K.block(i * n, j * n, n, n) = I(i, j) * A.transpose() + A(j, i) * I;
  const Eigen::VectorXd q = -Eigen::Map<const Eigen::VectorXd>(Q.data(), n * n);
  const Eigen::VectorXd x = K.fullPivLu().solve(q);
  Eigen::MatrixXd P = Eigen::Map<const Eigen::MatrixXd>(x.data(), n, n);
  return 0.5 * (P + P.transpose());
}

Eigen::Matrix2d observer_matrix(double L1, double L2) {
  Eigen::Matrix2d A;
  A << -L1, 1.0, -L2, 0.0;
  return A;
}

Eigen::Matrix2d observer_lyapunov(double L1, double L2) {
  return solve_lyapunov(observer_matrix(L1, L2), Eigen::Matrix2d::Identity());
}

IdealWeights fit_ideal_weights(const core::RbfNetwork& rbf, const core::PlantParams& pp, int axis,
                               double v_min, double v_max, int grid) {
  IdealWeights out;
  out.v_min = v_min;
  out.v_max = v_max;
  if (v_max <= v_min) v_max = v_min + 1e-6;
  Eigen::MatrixXd Psi(grid, rbf.count);
  Eigen::VectorXd d(grid);
  for (int k = 0; k < grid; ++k) {
    const double vel = v_min + (v_max - v_min) * k / (grid - 1);
    for (int j = 0; j < rbf.count; ++j) Psi(k, j) = rbf.basis(j, vel);
    d(k) = core::lumped_uncertainty(pp, axis, vel);
  }
  // A narrow visited range (the lateral axis: |v_y| of a few cm/s) makes Ψ nearly rank
  // deficient, and plain least squares returns huge cancelling weights that would dominate V.
  // A tiny ridge term λ‖W‖² (λ = 1e-6 per grid point) picks the small-norm approximator; its
  // extra residual is counted in Θ*.
  const double lambda = 1e-6 * grid;
  const Eigen::MatrixXd G =
      Psi.transpose() * Psi + lambda * Eigen::MatrixXd::Identity(rbf.count, rbf.count);
  const Eigen::VectorXd W = G.ldlt().solve(Psi.transpose() * d);
  out.w.assign(W.data(), W.data() + W.size());
  out.theta = (Psi * W - d).cwiseAbs().maxCoeff();
  return out;
}

double lyapunov_term(const core::VehicleModel& m, const rt::SampleRow& row,
                     const Eigen::Matrix2d& P_o, const AxisWeights& ideal, bool with_weights) {
  const int stride = m.axis_stride();
  const core::PaperConstants& pc = core::paper_constants(m);
  double V = 0;
  for (int a = 0; a < core::kAxes; ++a) {
    const double* x = row.x.data() + a * stride;
    Eigen::Vector2d e(x[p] - x[p_hat], x[v] - x[v_hat]);
    V += 0.5 * row.z1[a] * row.z1[a] + 0.5 * row.z2[a] * row.z2[a] + 0.5 * e.dot(P_o * e);
    if (!with_weights) continue;
    if (pc.gains.Gamma > 0)
      for (int k = 0; k < pc.rbf.count; ++k) {
        const double wt = ideal[a].w[static_cast<std::size_t>(k)] - x[w + k];
        V += 0.5 * wt * wt / pc.gains.Gamma;
      }
    if (pc.gains.gamma_Theta > 0) {
      const double tt = ideal[a].theta - x[theta];
      V += 0.5 * tt * tt / pc.gains.gamma_Theta;
    }
  }
  return V;
}

LyapunovSeries lyapunov_series(const core::PlatoonModel& pm, const rt::Recording& rec,
                               const std::vector<AxisWeights>& ideal, bool with_weights) {
  LyapunovSeries s;
  const std::size_t n = rec.samples.size();
  if (n == 0) return s;
  const std::size_t K = rec.samples[0].size();
  s.t.resize(K);
  s.V.assign(K, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Matrix2d P_o = observer_lyapunov(core::paper_constants(pm.vehicles[i]).gains.L1,
                                                  core::paper_constants(pm.vehicles[i]).gains.L2);
    for (std::size_t k = 0; k < K; ++k)
      s.V[k] += lyapunov_term(pm.vehicles[i], rec.samples[i][k], P_o, ideal[i], with_weights);
  }
  for (std::size_t k = 0; k < K; ++k) s.t[k] = rec.samples[0][k].t;
  s.Vdot.assign(K, 0.0);
  s.clean.assign(K, 0);
  std::vector<std::size_t> next(n, 0);  // per vehicle, first arrival not yet passed
  for (std::size_t k = 0; k + 1 < K; ++k) {
    bool clean = true;
    for (std::size_t i = 0; i < n; ++i) {
      const auto& arr = rec.arrivals[i];
      while (next[i] < arr.size() && arr[next[i]] <= s.t[k]) ++next[i];
      if (next[i] < arr.size() && arr[next[i]] <= s.t[k + 1]) clean = false;
    }
    s.Vdot[k] = (s.V[k + 1] - s.V[k]) / (s.t[k + 1] - s.t[k]);
    s.clean[k] = clean ? 1 : 0;
    if (!clean) ++s.jumps;
  }
  return s;
}

AlphaBeta fit_alpha_beta(const LyapunovSeries& s, double V_settle) {
  AlphaBeta best, fallback;
  double best_ratio = std::numeric_limits<double>::infinity();
  for (int g = 0; g <= 700; ++g) {
    const double alpha = std::pow(10.0, -4.0 + 7.0 * g / 700.0);
    double beta = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < s.V.size(); ++k)
      if (s.clean[k]) beta = std::max(beta, s.Vdot[k] + alpha * s.V[k]);
    if (!std::isfinite(beta)) continue;
    beta = std::max(beta, 0.0);  // the claim has β > 0; a negative max only strengthens it
    const double ratio = beta / alpha;
    if (ratio <= V_settle) best = {alpha, beta, true};
    if (ratio < best_ratio) best_ratio = ratio, fallback = {alpha, beta, false};
  }
  return best.found ? best : fallback;
}

Upsilon estimate_upsilon(const std::vector<rt::SampleRow>& samples,
                         const std::vector<double>& arrivals) {
  Upsilon u;
  std::size_t next = 0;
  for (std::size_t k = 0; k + 1 < samples.size(); ++k) {
    const double t0 = samples[k].t, t1 = samples[k + 1].t;
    while (next < arrivals.size() && arrivals[next] <= t0) ++next;
    if (next < arrivals.size() && arrivals[next] <= t1) {
      ++u.jumps;
      continue;
    }
    for (int a = 0; a < core::kAxes; ++a) {
      const double d = std::fabs(samples[k + 1].u_bar[a] - samples[k].u_bar[a]) / (t1 - t0);
      if (d > u.value[a]) u.value[a] = d, u.time[a] = t0;
    }
  }
  return u;
}

double min_real_eigenvalue(const Eigen::MatrixXd& H) {
  if (H.size() == 0) return 0.0;
  // Eigen's real Schur iteration does not converge on some admissible H (a 5-vehicle tree with
  // eigenvalues {1, 1, 1, 2, 2}: tests/proofs_numeric/test_numerics.cpp) and then returns
  // zeros, which made C5 report a disagreement that was not there. Its result is used only
  // when it converged; otherwise the complex Schur form's, and never a number from neither.
  const Eigen::EigenSolver<Eigen::MatrixXd> real(H, false);
  if (real.info() == Eigen::Success) return real.eigenvalues().real().minCoeff();
  const Eigen::ComplexEigenSolver<Eigen::MatrixXcd> complex(H.cast<std::complex<double>>(), false);
  if (complex.info() == Eigen::Success) return complex.eigenvalues().real().minCoeff();
  throw std::runtime_error(
      "the eigenvalues of H did not converge (Eigen's real and complex "
      "Schur iterations both failed)");
}

}  // namespace platoon::proofs
