#include "integrators/builtin.hpp"
#include "platoon/rt_executor/integrator.hpp"

namespace platoon::rt {

core::Registry<IntegratorType>& integrators() {
#define PLATOON_ADD_INTEGRATOR(n) r.add(make_##n##_integrator_type());
  static core::Registry<IntegratorType> registry(
      "integrator", [](core::Registry<IntegratorType>& r) {
        PLATOON_BUILTIN_INTEGRATORS(PLATOON_ADD_INTEGRATOR)
      });
#undef PLATOON_ADD_INTEGRATOR
  return registry;
}

}  // namespace platoon::rt
