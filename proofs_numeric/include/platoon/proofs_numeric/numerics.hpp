#pragma once
// The numerical pieces the claim checkers need (docs/claims.md), each small and separately tested.
#include <Eigen/Dense>
#include <vector>

#include "platoon/core/platoon.hpp"
#include "platoon/core/rbf.hpp"
#include "platoon/rt_executor/recorder.hpp"

namespace platoon::proofs {

// P solving Aᵀ P + P A = −Q (continuous Lyapunov equation) by the Kronecker form
// (I ⊗ Aᵀ + Aᵀ ⊗ I) vec(P) = −vec(Q). A must be Hurwitz. O(n⁶): meant for small n.
Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q);

// The observer error matrix A_o = [[−L1, 1], [−L2, 0]] and P_o with A_oᵀ P_o + P_o A_o = −I.
Eigen::Matrix2d observer_matrix(double L1, double L2);
Eigen::Matrix2d observer_lyapunov(double L1, double L2);

// W* = argmin Σ (Δ(v) − Wᵀ Ψ(v))² over a grid of the visited velocity range, with
// Δ(v) = f(v)/m the true lumped resistance (the disturbance is not a function of v); Θ* is the
// largest residual |Δ − W*ᵀ Ψ| on the grid (docs/claims.md C4).
struct IdealWeights {
  std::vector<double> w;
  double theta = 0.0;
  double v_min = 0.0, v_max = 0.0;
};
IdealWeights fit_ideal_weights(const core::RbfNetwork& rbf, const core::PlantParams& p, int axis,
                               double v_min, double v_max, int grid = 401);
using AxisWeights = std::array<IdealWeights, 2>;

// One vehicle's Lyapunov term V_i at one sample (docs/claims.md C4). Without the weights it is the
// tracking and observer part ½z1² + ½z2² + ½e_oᵀP_o e_o only (a diagnostic of C4).
double lyapunov_term(const core::VehicleModel& m, const rt::SampleRow& row,
                     const Eigen::Matrix2d& P_o, const AxisWeights& ideal,
                     bool with_weights = true);

// V(t) = Σ_i V_i at every recorded sample, and V̇ by forward differences over the sample
// intervals in which no vehicle received a packet (q_i jumps there); `clean[k]` says whether
// the interval [t_k, t_{k+1}] was such.
struct LyapunovSeries {
  std::vector<double> t, V, Vdot;
  std::vector<char> clean;
  std::size_t jumps = 0;  // intervals excluded
};
LyapunovSeries lyapunov_series(const core::PlatoonModel& pm, const rt::Recording& rec,
                               const std::vector<AxisWeights>& ideal, bool with_weights = true);

// The (α, β) of V̇ ≤ −αV + β: for α on a log grid in [1e-4, 1e3], β(α) = max over clean
// instants of (V̇ + αV); the largest α with β(α)/α ≤ V_settle is chosen. found = false when no α
// on the grid qualifies (then α is the grid point minimising β/α).
struct AlphaBeta {
  double alpha = 0, beta = 0;
  bool found = false;
};
AlphaBeta fit_alpha_beta(const LyapunovSeries& s, double V_settle);

// Υ = sup |dū/dt| along the trajectory by differences of ū between consecutive samples,
// excluding intervals with a packet arrival at the vehicle (jumps, counted in `jumps`).
struct Upsilon {
  double value[2] = {0, 0};  // per axis
  double time[2] = {0, 0};
  std::size_t jumps = 0;
};
Upsilon estimate_upsilon(const std::vector<rt::SampleRow>& samples,
                         const std::vector<double>& arrivals);

// Eigenvalues of H and the smallest real part.
double min_real_eigenvalue(const Eigen::MatrixXd& H);

}  // namespace platoon::proofs
