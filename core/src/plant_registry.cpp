#include "plants/builtin.hpp"
#include "platoon/core/plant_model.hpp"

namespace platoon::core {

Registry<PlantModel>& plant_models() {
#define PLATOON_ADD_PLANT(n) r.add(make_##n##_plant());
  static Registry<PlantModel> registry(
      "plant", [](Registry<PlantModel>& r) { PLATOON_BUILTIN_PLANTS(PLATOON_ADD_PLANT) });
#undef PLATOON_ADD_PLANT
  return registry;
}

const PlantModel& point_mass_plant() noexcept {
  static const PlantModel* const point_mass = plant_models().find("point-mass");
  return *point_mass;
}

}  // namespace platoon::core
