#pragma once
// Certified bounds on the outputs of a switched linear system with bounded inputs
// (docs/certification.md):
//   ẋ = A_q x + B_q w,   x(0) ∈ [x0_lo, x0_hi],   w(t) ∈ [w_lo, w_hi] measurable,
// the mode q(t) on a known schedule. For each output y = c x the result holds, for every
// admissible input and initial state and at every instant of [0, T] (not only on a grid):
//   certified_lo <= y(t) <= certified_hi,
// and some admissible input (piecewise constant on the grid, a corner of the initial box)
// reaches at least attained_hi and at most attained_lo at an instant of the grid — so the true
// extremes lie in [certified_lo, attained_lo] and [attained_hi, certified_hi], and the widths
// of those intervals are the method's tightness.
//
// The method is the support function of the reachable set (Le Guernic & Girard 2009): on the
// grid t_k = k T / N, ρ(ℓ, R(t_k)) = ρ(Φ(t_k, 0)ᵀℓ, X0) + Σ_i ∫ ρ(B_qᵀ Φ(t_k, s)ᵀ ℓ, W) ds, each
// step's integral taken exactly where its integrand keeps its sign; between grid instants the
// direction is enclosed over the step, e^{Aᵀτ}ℓ for τ ∈ [0, h]. Rounding is accounted for:
// matrix exponentials and their propagation in Arb's ball arithmetic, the long sums in double
// with a priori error bounds (Higham's γ_n); see docs/certification.md.
#include <Eigen/Dense>
#include <limits>
#include <string>
#include <vector>

namespace platoon::proofs {

struct LinearMode {
  std::string name;
  Eigen::MatrixXd A;  // n × n
  Eigen::MatrixXd B;  // n × p
  // Empty: A and B are the doubles of decimals (each x stands for x ± |x|·2⁻⁵³, integers
  // exact). Else, of A's and B's shapes: each entry stands for the interval A ± A_radius (a
  // matrix assembled in ball arithmetic, certified_loop.cpp).
  Eigen::MatrixXd A_radius = {}, B_radius = {};
};

// From `start` (s) on, the system is in mode `mode` (an index into modes).
struct ModeSwitch {
  double start = 0.0;
  int mode = 0;
};

// A bound to check on y = c x over [start, end]; lo/hi infinite where there is none.
struct OutputBound {
  std::string name;
  Eigen::RowVectorXd c;
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  double start = 0.0;
  double end = std::numeric_limits<double>::infinity();
  // As LinearMode's radii: empty, c holds decimals; else c ± c_radius.
  Eigen::RowVectorXd c_radius;
};

struct LinearReachProblem {
  std::string name;
  std::vector<LinearMode> modes;
  std::vector<ModeSwitch> schedule;  // the first at t = 0, starts increasing
  Eigen::VectorXd x0_lo, x0_hi;      // n
  Eigen::VectorXd w_lo, w_hi;        // p
  double duration = 0.0;
  int steps = 0;  // N: the grid t_k = k·duration/N; every switch must lie on it
  std::vector<OutputBound> outputs;
};

// Each problem a core::InputError naming the field (e.g. "modes[1].A[2][0]"); switch times are
// moved to the nearest grid instant, which must lie within 1e-9 s of them.
void validate(const LinearReachProblem& problem);

enum class CertifiedVerdict {
  certified,        // the bound holds for every admissible input: certified_lo >= lo and so on
  falsified,        // an admissible input breaks it: attained_lo < lo or attained_hi > hi
  inconclusive,     // neither: the bound lies between the attained and the certified values
  not_certifiable,  // the enclosure is not finite (the state leaves double's range)
};
const char* verdict_name(CertifiedVerdict v) noexcept;

struct OutputReach {
  std::string name;
  double certified_lo = 0.0, certified_hi = 0.0;            // over every instant of [start, end]
  double certified_lo_time = 0.0, certified_hi_time = 0.0;  // the step [t, t + h] it bounds
  double attained_lo = 0.0, attained_hi = 0.0;  // reached on the grid by some admissible input
  double attained_lo_time = 0.0, attained_hi_time = 0.0;
  CertifiedVerdict verdict = CertifiedVerdict::inconclusive;
  double margin = 0.0;           // certified: min(certified_lo − lo, hi − certified_hi)
  double attained_margin = 0.0;  // min(attained_lo − lo, hi − attained_hi): the best possible
};

struct LinearReachResult {
  std::vector<OutputReach> outputs;
  double step = 0.0;  // h = duration / steps
};

// Validates, then computes. Cost O(N² K / S) for N steps, S mode segments (the generators of
// earlier segments are summed once per later instant), O(N) without switches.
LinearReachResult certify_linear_reach(const LinearReachProblem& problem);

}  // namespace platoon::proofs
