#include "controllers/builtin.hpp"
#include "platoon/core/controller_family.hpp"

namespace platoon::core {

Registry<ControllerFamily>& controller_families() {
  static Registry<ControllerFamily> registry("controller family",
                                             [](Registry<ControllerFamily>& r) {
                                               r.add(make_paper_controller());
                                               r.add(make_cacc_controller());
                                               r.add(make_acc_controller());
                                             });
  return registry;
}

const ControllerFamily& family_of(const VehicleModel& m) noexcept {
  if (m.controller) return *m.controller;
  static const ControllerFamily* const paper = controller_families().find("paper");
  return *paper;
}

}  // namespace platoon::core
