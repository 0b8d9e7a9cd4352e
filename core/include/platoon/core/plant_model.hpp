#pragma once
// A plant: the vehicle dynamics the executor integrates and the controller never reads except
// through its sensors (docs/model.md §3, §13). Each plant is one file (the built-ins in
// core/src/plants/) implementing this interface, registered by name (`plant.kind`);
// docs/extending.md shows how to add one.
//
// State layout: a plant owns the first size() entries of each axis block of a vehicle's state
// vector, position then velocity first (sinks, metrics and claims read slot::p and slot::v of
// every plant); the controller family's entries follow.
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "platoon/core/linear_form.hpp"
#include "platoon/core/parameters.hpp"
#include "platoon/core/plant.hpp"
#include "platoon/core/registry.hpp"

namespace platoon::core {

struct Scenario;

class PlantModel {
 public:
  virtual ~PlantModel() = default;
  virtual std::string_view name() const noexcept = 0;
  virtual std::string_view summary() const noexcept = 0;
  // Entries per axis (≥ 2: p, v, then the plant's own).
  virtual int size() const noexcept = 0;
  // The plant's own constants, declared once (core/parameters.hpp; linear-lag's τ), and where
  // a vehicle's copy of them goes: configure() writes PlantParams::constants from the
  // scenario, rhs() reads them there.
  virtual std::span<const ParameterBlock> parameter_blocks() const noexcept { return {}; }
  virtual void configure(const Scenario&, PlantParams&) const {}
  // Problems with the scenario's values of those constants that their declared ranges do not
  // catch (a matrix's shape), each "field: must be ..., got ..."; validation refuses a scenario
  // with any. Called only for the plant the scenario runs.
  virtual std::vector<std::string> validation_errors(const Scenario&) const { return {}; }
  // The name of entry k of an axis block (k < size()), for diagnostics: "p" and "v", then the
  // plant's own.
  virtual std::string_view entry_name(int k) const noexcept {
    static constexpr std::string_view common[] = {"p", "v"};
    return k < 2 ? common[k] : "plant_state";
  }
  // The slot of the acceleration state, or −1 when the plant has none (a controller that reads
  // its own acceleration needs one).
  virtual int acceleration_slot() const noexcept { return -1; }
  // d(x_a)/dt for the plant entries of one axis block xa, with the held input u and the external
  // force d [N] (disturbance and fault pulses) on that axis.
  virtual void rhs(const PlantParams& p, int axis, const double* xa, double u, double d,
                   double* dxa) const noexcept = 0;
  // Writes the x axis's linear form (linear_form.hpp) and returns "", or returns why the plant
  // is not linear in this configuration ("plant.cda: ..."): what the certifier needs.
  virtual std::string linear_x_axis(const PlantParams&, LinearPlantAxis&) const {
    return "plant.kind: " + std::string(name()) + " declares no linear form";
  }
  // The plant entries of xa at t = 0 from the vehicle's p0, v0 on that axis.
  virtual void initial_state(double p0, double v0, double* xa) const noexcept {
    xa[0] = p0;
    xa[1] = v0;
  }
};

// The registry; the built-ins (point-mass, linear-lag) are in it from the start.
Registry<PlantModel>& plant_models();

// @throws InputError("plant.kind", ...) naming the known ones.
inline const PlantModel& plant_model(std::string_view name) {
  return plant_models().get(name, "plant.kind");
}

// The built-in point-mass plant (the paper's family inlines its right-hand side).
const PlantModel& point_mass_plant() noexcept;

// Registers a plant defined outside core from its own file:
//   PLATOON_REGISTER_PLANT(MyPlant);
#define PLATOON_REGISTER_PLANT(Type)                                          \
  static const ::platoon::core::PlantModel& platoon_registered_plant_##Type = \
      ::platoon::core::plant_models().add(std::make_unique<Type>())

}  // namespace platoon::core
