// faults.force_pulses: an extra force on a vehicle's plant in the window (docs/model.md §3).
#include "builtin.hpp"
#include "platoon/core/plant.hpp"
#include "platoon/core/scenario.hpp"

namespace platoon::core {
namespace {

constexpr FaultField kFields[] = {
    {{"vehicle", ParameterKind::integer, {1}, 1, kMaxVehicles, false, false, "", "whose plant"},
     true},
    {{"force", ParameterKind::pair, {0, 0}, -1e7, 1e7, false, false, "N", "[x, y]"}, false},
};
constexpr RobustnessCell kCells[] = {
    {"braking", "AV1 brakes: -9000 N for 2 s at 25 s (-5 m/s²)",
     "faults.force_pulses=[{vehicle: 1, force: [-9000, 0], start: 25, end: 27}]"},
};

class ForcePulses final : public FaultModel {
 public:
  std::string_view name() const noexcept override { return "force_pulses"; }
  std::string_view summary() const noexcept override {
    return "an extra force on the plant in the window: a hard-braking lead vehicle is "
           "`vehicle: 1` with `force: [-9000, 0]`";
  }
  std::span<const FaultField> fields() const noexcept override { return kFields; }
  std::span<const RobustnessCell> robustness_cells() const noexcept override { return kCells; }
  void configure_plant(const FaultEntry& e, int vehicle, PlantParams& p) const override {
    if (e.vehicle(0) == vehicle) p.pulses.push_back({e.start, e.end, {e.pair(1)[0], e.pair(1)[1]}});
  }
};

}  // namespace

std::unique_ptr<FaultModel> make_force_pulses_fault() {
  return std::make_unique<ForcePulses>();
}

}  // namespace platoon::core
