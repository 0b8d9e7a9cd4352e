#include "plants/builtin.hpp"
#include "platoon/core/plant_model.hpp"

namespace platoon::core {

Registry<PlantModel>& plant_models() {
  static Registry<PlantModel> registry("plant", [](Registry<PlantModel>& r) {
    r.add(make_point_mass_plant());
    r.add(make_linear_lag_plant());
  });
  return registry;
}

const PlantModel& point_mass_plant() noexcept {
  static const PlantModel* const point_mass = plant_models().find("point-mass");
  return *point_mass;
}

}  // namespace platoon::core
