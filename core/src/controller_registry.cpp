#include "controllers/builtin.hpp"
#include "platoon/core/controller_family.hpp"

namespace platoon::core {

Registry<ControllerFamily>& controller_families() {
#define PLATOON_ADD_CONTROLLER(n) r.add(make_##n##_controller());
  static Registry<ControllerFamily> registry(
      "controller family",
      [](Registry<ControllerFamily>& r) { PLATOON_BUILTIN_CONTROLLERS(PLATOON_ADD_CONTROLLER) });
#undef PLATOON_ADD_CONTROLLER
  return registry;
}

std::string state_name(const VehicleModel& m, int j) {
  const int a = j / m.stride, k = j % m.stride;
  const PlantModel& plant = plant_of(m);
  const EntryName e =
      k < plant.size() ? EntryName{plant.entry_name(k)} : family_of(m).entry_name(m, k);
  std::string name(e.base);
  name += a == 0 ? "_x" : "_y";
  if (e.index >= 0) {
    name += '[';
    name += std::to_string(e.index);
    name += ']';
  }
  return name;
}

}  // namespace platoon::core
