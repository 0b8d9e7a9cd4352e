// A worked example of a plant with a parameter, defined outside the framework
// (docs/extending.md): a point mass with linear drag,
//   ṗ = v,   v̇ = u − (b/m) v + d/m,
// u the held acceleration command, d the external force (disturbance and fault pulses), m the
// vehicle's mass (`vehicles[i].mass`) and b a drag coefficient the plant declares,
// `plant.drag.b` [N s/m]. Two states per axis, so every family that drives a point mass drives
// it (the paper's included).
//
// The whole plant is this file plus its registration line at the bottom.
#include "platoon/core/plant_model.hpp"
#include "platoon/core/scenario.hpp"

namespace {

using namespace platoon::core;

constexpr Parameter kDrag[] = {
    {"b", ParameterKind::number, {50.0}, 0, 1e5, false, false, "N s/m", "linear drag b"},
};
constexpr ParameterBlock kBlocks[] = {{"plant", "drag", kDrag}};

class LinearDrag final : public PlantModel {
 public:
  std::string_view name() const noexcept override { return "linear-drag"; }
  std::string_view summary() const noexcept override {
    return "example: p' = v, v' = u - (b/m) v + d/m";
  }
  int size() const noexcept override { return 2; }
  std::span<const ParameterBlock> parameter_blocks() const noexcept override { return kBlocks; }
  // The vehicle's copy of b/m (m per vehicle, b per scenario).
  void configure(const Scenario& s, PlantParams& p) const override {
    p.constants[0] = s.parameters.number("plant.drag.b") / p.mass;
  }
  void rhs(const PlantParams& p, int, const double* xa, double u, double d,
           double* dxa) const noexcept override {
    dxa[0] = xa[1];
    dxa[1] = u - p.constants[0] * xa[1] + d / p.mass;
  }
};

}  // namespace

PLATOON_REGISTER_PLANT(LinearDrag);  // the registration line
