// A worked example of a fault model defined outside the framework (docs/extending.md): a
// partial loss of a vehicle's actuator — a brake circuit or a motor that delivers only a
// fraction of what it is commanded — in a window:
//   faults.actuator_losses: [{vehicle: 2, efficiency: 0.5, start: 20, end: 30}]
// applies u = efficiency · ū at every trigger in [start, end) (after the plant's saturation and
// rate limit). It uses the actuator hook, which no built-in fault does; the schema, validation,
// `platoon faults`, the fault matrix (scripts/robustness.py) and the conformance tests
// (tests/io/test_fault_conformance.cpp) pick it up from the registry.
//
// The whole fault model is this file plus its registration line at the bottom.
#include "platoon/core/fault_model.hpp"
#include "platoon/core/scenario.hpp"

namespace {

using namespace platoon::core;

constexpr FaultField kFields[] = {
    {{"vehicle", ParameterKind::integer, {1}, 1, kMaxVehicles, false, false, "", "whose actuator"},
     true},
    {{"efficiency",
      ParameterKind::number,
      {0.5},
      0,
      1,
      false,
      false,
      "",
      "the fraction of the command applied"},
     false},
};
constexpr RobustnessCell kCells[] = {
    {"actuator loss", "AV2's actuator at 50 % for 10 s (from 20 s)",
     "faults.actuator_losses=[{vehicle: 2, efficiency: 0.5, start: 20, end: 30}]"},
};

class Loss final : public ActuatorFault {
 public:
  Loss(double efficiency, TickWindow w) : efficiency_(efficiency), window_(w) {}
  double apply(std::int64_t tick, int, double u) const noexcept override {
    return window_.open(tick) ? efficiency_ * u : u;
  }

 private:
  double efficiency_;
  TickWindow window_;
};

class ActuatorLosses final : public FaultModel {
 public:
  std::string_view name() const noexcept override { return "actuator_losses"; }
  std::string_view summary() const noexcept override {
    return "example: the actuator applies efficiency × the command in the window";
  }
  std::span<const FaultField> fields() const noexcept override { return kFields; }
  std::span<const RobustnessCell> robustness_cells() const noexcept override { return kCells; }
  void install(const FaultEntry& e, std::size_t, FaultHooks& hooks) const override {
    hooks.add_actuator(e.vehicle(0), std::make_unique<Loss>(e.number(1), hooks.window(e)));
  }
};

}  // namespace

PLATOON_REGISTER_FAULT(ActuatorLosses);  // the registration line
