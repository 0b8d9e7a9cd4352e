#pragma once
// The built-in integrators, one line each, in the order help texts list them. A built-in
// integrator is a file here defining make_<name>_integrator_type() plus one entry in this list.
#include <memory>

#include "platoon/rt_executor/integrator.hpp"

#define PLATOON_BUILTIN_INTEGRATORS(X) X(rk4) X(cvode)

namespace platoon::rt {
#define PLATOON_DECLARE_INTEGRATOR(n) std::unique_ptr<IntegratorType> make_##n##_integrator_type();
PLATOON_BUILTIN_INTEGRATORS(PLATOON_DECLARE_INTEGRATOR)
#undef PLATOON_DECLARE_INTEGRATOR
}  // namespace platoon::rt
