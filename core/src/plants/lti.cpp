// `lti`: a linear plant from the scenario, ẋ = A x + B u + e₂ d/m on each axis, x = (p, v, x₃,
// x₄) (docs/model.md §3): a user's linear system with no C++ (Tabuada 2007's example,
// examples/benchmarks/tabuada2007.yaml). The first two states are the vehicle's position and
// velocity, so the first row of A must be ṗ = v; up to kStates states, a smaller A padded with
// zero rows (its extra states stay 0). d is the external force (disturbance, force pulses) on
// the velocity, as for every plant. Both axes run the same A and B.
#include <cmath>
#include <string>

#include "builtin.hpp"
#include "platoon/core/names.hpp"
#include "platoon/core/scenario.hpp"

namespace platoon::core {

namespace {

constexpr int kStates = 4;

constexpr Parameter kMatrices[] = {
    {"A",
     ParameterKind::matrix,
     {0.0},
     -1e6,
     1e6,
     false,
     false,
     "",
     "n x n (2 <= n <= 4), x = (p, v, x3, x4); its first row must be [0, 1, 0, ..] (p' = v)"},
    {"B", ParameterKind::matrix, {0.0}, -1e6, 1e6, false, false, "", "n x 1, B[0] = 0"},
};
constexpr ParameterBlock kBlocks[] = {{"plant", "lti", kMatrices}};

class LtiPlant final : public PlantModel {
 public:
  std::string_view name() const noexcept override { return "lti"; }
  std::string_view summary() const noexcept override {
    return "x' = A x + B u from the scenario, x = (p, v, ..) (plant.lti.A, plant.lti.B)";
  }
  int size() const noexcept override { return kStates; }
  std::span<const ParameterBlock> parameter_blocks() const noexcept override { return kBlocks; }

  std::vector<std::string> validation_errors(const Scenario& s) const override {
    const Matrix& a = s.parameters.matrix("plant.lti.A");
    const Matrix& b = s.parameters.matrix("plant.lti.B");
    const int n = a.rows;
    if (n < 2 || n > kStates || a.cols != n)
      return {"plant.lti.A: plant.kind lti needs a square matrix of 2 to " +
              std::to_string(kStates) + " rows (x = p, v, ..), got " + std::to_string(a.rows) +
              " x " + std::to_string(a.cols)};
    std::vector<std::string> errors;
    for (int c = 0; c < n; ++c)
      if (a(0, c) != (c == 1 ? 1.0 : 0.0)) {
        errors.push_back("plant.lti.A[0][" + std::to_string(c) +
                         "]: the first state is the position and the second the velocity, so "
                         "the first row must be p' = v, [0, 1, 0, ..]: must be " +
                         (c == 1 ? "1" : "0") + ", got " + number_text(a(0, c)));
        break;
      }
    if (b.rows != n || b.cols != 1)
      errors.push_back("plant.lti.B: must be " + std::to_string(n) + " x 1 (a column, as A has " +
                       std::to_string(n) + " rows), got " + std::to_string(b.rows) + " x " +
                       std::to_string(b.cols));
    else if (b(0, 0) != 0.0)
      errors.push_back("plant.lti.B[0][0]: the input does not act on p' = v: must be 0, got " +
                       number_text(b(0, 0)));
    return errors;
  }
  // A padded to kStates × kStates, then B padded to kStates. Matrices of the wrong shape, which
  // validation refuses before any run, leave the double integrator p'' = u (rhs() stays
  // defined for whoever calls it on the declared defaults).
  void configure(const Scenario& s, PlantParams& p) const override {
    const Matrix& a = s.parameters.matrix("plant.lti.A");
    const Matrix& b = s.parameters.matrix("plant.lti.B");
    p.matrices.assign(kStates * kStates + kStates, 0.0);
    if (!validation_errors(s).empty()) {
      p.matrices[1] = 1.0;                      // p' = v
      p.matrices[kStates * kStates + 1] = 1.0;  // v' = u
      return;
    }
    for (int r = 0; r < a.rows; ++r) {
      for (int c = 0; c < a.cols; ++c)
        p.matrices[static_cast<std::size_t>(r * kStates + c)] = a(r, c);
      p.matrices[static_cast<std::size_t>(kStates * kStates + r)] = b(r, 0);
    }
  }
  std::string_view entry_name(int k) const noexcept override {
    static constexpr std::string_view names[] = {"p", "v", "x3", "x4"};
    return names[k];
  }
  void rhs(const PlantParams& p, int, const double* xa, double u, double d,
           double* dxa) const noexcept override {
    const double* m = p.matrices.data();
    for (int r = 0; r < kStates; ++r) {
      double sum = m[kStates * kStates + r] * u;
      for (int c = 0; c < kStates; ++c) sum += m[r * kStates + c] * xa[c];
      dxa[r] = sum;
    }
    dxa[1] += d / p.mass;
  }
  std::string linear_x_axis(const PlantParams& p, LinearPlantAxis& out) const override {
    if (std::string why = linear_x_disturbance(p); !why.empty()) return why;
    out.A = Eigen::MatrixXd::Zero(kStates, kStates);
    out.b = Eigen::VectorXd::Zero(kStates);
    for (int r = 0; r < kStates; ++r) {
      for (int c = 0; c < kStates; ++c)
        out.A(r, c) = p.matrices[static_cast<std::size_t>(r * kStates + c)];
      out.b(r) = p.matrices[static_cast<std::size_t>(kStates * kStates + r)];
    }
    return "";
  }
  void initial_state(double p0, double v0, double* xa) const noexcept override {
    xa[0] = p0;
    xa[1] = v0;
    for (int k = 2; k < kStates; ++k) xa[k] = 0.0;
  }
};

}  // namespace

std::unique_ptr<PlantModel> make_lti_plant() {
  return std::make_unique<LtiPlant>();
}

}  // namespace platoon::core
