#include "integrators/builtin.hpp"
#include "platoon/rt_executor/integrator.hpp"

namespace platoon::rt {

namespace {
struct WithBuiltins {
  core::Registry<IntegratorType> registry{"integrator"};
  WithBuiltins() {
#define PLATOON_ADD_INTEGRATOR(n) registry.add(make_##n##_integrator_type());
    PLATOON_BUILTIN_INTEGRATORS(PLATOON_ADD_INTEGRATOR)
#undef PLATOON_ADD_INTEGRATOR
  }
};
}  // namespace

core::Registry<IntegratorType>& integrators() {
  static WithBuiltins r;  // first use, also from another file's static registrar
  return r.registry;
}

}  // namespace platoon::rt
