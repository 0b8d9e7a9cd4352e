#pragma once
// ARCH-COMP PLAD01 as a certify problem from the benchmark's own matrices (typed independently
// in tests/io/arch_platoon_model.hpp): connected [0, 5) and [10, 15), disconnected otherwise,
// x(0) = 0, u ∈ [−9, 1] m/s², outputs e_1, e_2, e_3 >= lo over [0, 20] s on `steps` steps.
#include <string>

#include "../io/arch_platoon_model.hpp"
#include "platoon/proofs_numeric/linear_reach.hpp"

namespace platoon_test {

inline platoon::proofs::LinearReachProblem plad01_problem(int steps, double lo) {
  platoon::proofs::LinearReachProblem p;
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(9, 1);
  B(1, 0) = 1;
  p.modes = {{"connected", arch_platoon::benchmark_matrix(true), B},
             {"disconnected", arch_platoon::benchmark_matrix(false), B}};
  p.schedule = {{0, 0}, {5, 1}, {10, 0}, {15, 1}};
  p.x0_lo = p.x0_hi = Eigen::VectorXd::Zero(9);
  p.w_lo = Eigen::VectorXd::Constant(1, -9);
  p.w_hi = Eigen::VectorXd::Constant(1, 1);
  p.duration = 20;
  p.steps = steps;
  for (int j = 0; j < 3; ++j) {
    platoon::proofs::OutputBound b;
    b.name = "e" + std::to_string(j + 1);
    b.c = Eigen::RowVectorXd::Unit(9, 3 * j);
    b.lo = lo;
    p.outputs.push_back(b);
  }
  return p;
}

}  // namespace platoon_test
