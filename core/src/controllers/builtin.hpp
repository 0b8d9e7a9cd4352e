#pragma once
// The built-in controller families, one line each, in the order help texts list them. A
// built-in family is a file here defining make_<name>_controller() plus one entry in this list.
#include <memory>

#include "platoon/core/controller_family.hpp"

#define PLATOON_BUILTIN_CONTROLLERS(X) X(paper) X(cacc) X(acc) X(lti)

namespace platoon::core {
#define PLATOON_DECLARE_CONTROLLER(n) std::unique_ptr<ControllerFamily> make_##n##_controller();
PLATOON_BUILTIN_CONTROLLERS(PLATOON_DECLARE_CONTROLLER)
#undef PLATOON_DECLARE_CONTROLLER
}  // namespace platoon::core
