// `point-mass`: the paper's vehicle, ṗ = v, v̇ = (m̂ u + f(v) + d(t)) / m (docs/model.md §3).
#include "builtin.hpp"

namespace platoon::core {

namespace {

class PointMass final : public PlantModel {
 public:
  std::string_view name() const noexcept override { return "point-mass"; }
  std::string_view summary() const noexcept override {
    return "the paper's: p' = v, v' = (m^ u + f(v) + d(t)) / m, resistance f and disturbance d";
  }
  int size() const noexcept override { return 2; }
  // Linear without resistance and disturbance on x: v̇ = (m̂/m) u.
  std::string linear_x_axis(const PlantParams& p, LinearPlantAxis& out) const override {
    if (p.c_r != 0.0) return "plant.c_r: rolling resistance is not linear (tanh(v/0.1)): set 0";
    if (p.cda != 0.0) return "plant.cda: air drag is not linear (v|v|): set 0";
    if (std::string why = linear_x_disturbance(p); !why.empty()) return why;
    out.A = Eigen::MatrixXd::Zero(2, 2);
    out.A(0, 1) = 1.0;
    out.b = Eigen::VectorXd::Zero(2);
    out.b(1) = p.mass_actuator / p.mass;
    return "";
  }
  void rhs(const PlantParams& p, int axis, const double* xa, double u, double d,
           double* dxa) const noexcept override {
    dxa[0] = xa[1];
    dxa[1] = plant_acceleration(p, axis, xa[1], u, d);
  }
};

}  // namespace

std::unique_ptr<PlantModel> make_point_mass_plant() {
  return std::make_unique<PointMass>();
}

}  // namespace platoon::core
