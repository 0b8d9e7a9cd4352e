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
