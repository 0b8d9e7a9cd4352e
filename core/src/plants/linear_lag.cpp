// `linear-lag`: the plant of the string-stability literature (Ploeg et al., IEEE T-ITS 2014;
// docs/model.md §13), ṗ = v, v̇ = a + d/m, τȧ = −a + u: the input u is the desired acceleration,
// which the drive line follows with time constant τ. d is the external force of the fault
// model (force pulses; the sinusoidal disturbance when its amplitudes are not zero).
#include "builtin.hpp"
#include "platoon/core/scenario.hpp"

namespace platoon::core {

namespace {

constexpr Parameter kTau[] = {{"tau",
                               ParameterKind::number,
                               {0.1},
                               1e-4,
                               10,
                               false,
                               false,
                               "s",
                               "linear-lag's drive-line time constant tau"}};
constexpr ParameterBlock kBlocks[] = {{"plant", "", kTau}};

class LinearLag final : public PlantModel {
 public:
  std::string_view name() const noexcept override { return "linear-lag"; }
  std::string_view summary() const noexcept override {
    return "p' = v, v' = a + d/m, tau a' = -a + u (the CACC literature's drive-line lag)";
  }
  int size() const noexcept override { return 3; }
  std::span<const ParameterBlock> parameter_blocks() const noexcept override { return kBlocks; }
  void configure(const Scenario& s, PlantParams& p) const override {
    p.constants[0] = s.parameters.number("plant.tau");
  }
  int acceleration_slot() const noexcept override { return 2; }
  std::string linear_x_axis(const PlantParams& p, LinearPlantAxis& out) const override {
    if (std::string why = linear_x_disturbance(p); !why.empty()) return why;
    out.A = Eigen::MatrixXd::Zero(3, 3);
    out.A(0, 1) = 1.0;
    out.A(1, 2) = 1.0;
    out.A(2, 2) = -1.0 / p.constants[0];
    out.b = Eigen::VectorXd::Zero(3);
    out.b(2) = 1.0 / p.constants[0];
    return "";
  }
  std::string_view entry_name(int k) const noexcept override {
    return k == 2 ? "a" : PlantModel::entry_name(k);
  }
  void rhs(const PlantParams& p, int, const double* xa, double u, double d,
           double* dxa) const noexcept override {
    dxa[0] = xa[1];
    dxa[1] = xa[2] + d / p.mass;
    dxa[2] = (u - xa[2]) / p.constants[0];  // τ
  }
  void initial_state(double p0, double v0, double* xa) const noexcept override {
    xa[0] = p0;
    xa[1] = v0;
    xa[2] = 0.0;  // at rest in acceleration: a constant-speed start is an equilibrium
  }
};

}  // namespace

std::unique_ptr<PlantModel> make_linear_lag_plant() {
  return std::make_unique<LinearLag>();
}

}  // namespace platoon::core
