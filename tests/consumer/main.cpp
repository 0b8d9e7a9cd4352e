#include <cstdio>

#include "platoon/core/platoon.hpp"

int main() {
  const platoon::core::PlatoonModel pm =
      platoon::core::build_platoon(platoon::core::linear_scenario());
  std::printf("%zu vehicles\n", pm.vehicles.size());
  return pm.vehicles.size() == 4 ? 0 : 1;
}
