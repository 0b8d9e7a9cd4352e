#pragma once
// The const model of a whole platoon built from a validated scenario (docs/architecture.md, point
// 2): per vehicle a VehicleModel, plus the reference, topology and trigger policy. The mutable
// state lives in the executor.
#include <vector>

#include "platoon/core/controller_family.hpp"
#include "platoon/core/plant_model.hpp"
#include "platoon/core/scenario.hpp"
#include "platoon/core/trigger_policy.hpp"
#include "platoon/core/vehicle.hpp"

namespace platoon::core {

struct PlatoonModel {
  ReferenceTrajectory reference;
  std::vector<VehicleModel> vehicles;  // index i-1 is AV<i>
  std::vector<std::vector<int>> out;   // out[i-1]: receivers of AV<i>'s packets (node ids)
  TriggerParams trigger;
  const TriggerPolicy* policy = nullptr;  // the registered policy trigger.policy names
  double T = 0.001;
  double zeta_bar = 0.0;
  double udot_step = 1e-4;
  Innovation innovation = Innovation::own;   // whose position vehicle i samples (ObserverSpec)
  const ControllerFamily* family = nullptr;  // controller.family (every vehicle runs it)
  const PlantModel* plant = nullptr;         // plant.kind
  double headway = 0.0;                      // the family's time headway h [s] (spacing errors)
};

// Formation errors of vehicle index i, one definition for the metrics, the figures, C3 and C7:
// longitudinal: AV1 to the reference, p_1x − (r_x + δ_1x); AVi (i ≥ 2) to its predecessor's
// spacing, (p_{i−1,x} − p_{i,x}) − (δ_{i−1,x} − δ_{i,x}) − h v_{i,x}, h the family's time headway
// (0 for the paper's controller: constant spacing; p_prev_x and v_x unused for AV1);
// lateral: p_iy − (r_y + δ_iy).
inline double longitudinal_error(const PlatoonModel& pm, std::size_t i, double p_x, double p_prev_x,
                                 double r_x, double v_x) noexcept {
  if (i == 0) return p_x - (r_x + pm.vehicles[0].delta[0]);
  const double e = (p_prev_x - p_x) - (pm.vehicles[i - 1].delta[0] - pm.vehicles[i].delta[0]);
  return pm.headway == 0.0 ? e : e - pm.headway * v_x;
}
inline double lateral_error(const PlatoonModel& pm, std::size_t i, double p_y,
                            double r_y) noexcept {
  return p_y - (r_y + pm.vehicles[i].delta[1]);
}

// Validates first (throws InputError); then builds.
PlatoonModel build_platoon(const Scenario& s);

// x(0) of vehicle i (index into s.vehicles), by its controller family (ControllerFamily::
// initial_state), with the neighbours' initial estimates and u_j = 0 (docs/model.md §5).
StateVector initial_state(const PlatoonModel& pm, const Scenario& s, int index,
                          const HeldInputs& held);
// The initial held values: measurement p(0) + ζ(0), u = 0, neighbour packets at t = 0 and, for
// a family that senses the gap, the gap and closing speed to the predecessor at t = 0.
HeldInputs initial_held(const PlatoonModel& pm, const Scenario& s, int index);

}  // namespace platoon::core
