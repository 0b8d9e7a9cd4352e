#pragma once
// Internal to core: the built-in plants, each defined in its own file.
#include <memory>

#include "platoon/core/plant_model.hpp"

namespace platoon::core {

std::unique_ptr<PlantModel> make_point_mass_plant();
std::unique_ptr<PlantModel> make_linear_lag_plant();

}  // namespace platoon::core
