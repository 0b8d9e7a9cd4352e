#pragma once
// Internal to core: the built-in controller families, each defined in its own file.
#include <memory>

#include "platoon/core/controller_family.hpp"

namespace platoon::core {

std::unique_ptr<ControllerFamily> make_paper_controller();
std::unique_ptr<ControllerFamily> make_cacc_controller();
std::unique_ptr<ControllerFamily> make_acc_controller();

}  // namespace platoon::core
