// faults.sensor_dropouts: no new position sample in the window (docs/model.md §4).
#include "builtin.hpp"
#include "platoon/core/scenario.hpp"

namespace platoon::core {
namespace {

constexpr FaultField kFields[] = {
    {{"vehicle", ParameterKind::integer, {1}, 1, kMaxVehicles, false, false, "", "whose sensor"},
     true},
};
constexpr RobustnessCell kCells[] = {
    {"dropout", "AV2's sensor out for 50 ms (from 20 s)",
     "faults.sensor_dropouts=[{vehicle: 2, start: 20, end: 20.05}]"},
    {"dropout", "AV2's sensor out for 100 ms (from 20 s)",
     "faults.sensor_dropouts=[{vehicle: 2, start: 20, end: 20.1}]"},
    {"dropout", "AV2's sensor out for 200 ms (from 20 s)",
     "faults.sensor_dropouts=[{vehicle: 2, start: 20, end: 20.2}]"},
    {"dropout", "AV2's sensor out for 500 ms (from 20 s)",
     "faults.sensor_dropouts=[{vehicle: 2, start: 20, end: 20.5}]"},
};

class Dropout final : public SensorFault {
 public:
  explicit Dropout(TickWindow w) : window_(w) {}
  bool sample(std::int64_t tick, std::int64_t, double*) const noexcept override {
    return !window_.open(tick);
  }

 private:
  TickWindow window_;
};

class SensorDropouts final : public FaultModel {
 public:
  std::string_view name() const noexcept override { return "sensor_dropouts"; }
  std::string_view summary() const noexcept override {
    return "no new position sample: the zero-order hold keeps the last one";
  }
  std::span<const FaultField> fields() const noexcept override { return kFields; }
  std::span<const RobustnessCell> robustness_cells() const noexcept override { return kCells; }
  void install(const FaultEntry& e, std::size_t, FaultHooks& hooks) const override {
    hooks.add_sensor(e.vehicle(0), std::make_unique<Dropout>(hooks.window(e)));
  }
};

}  // namespace

std::unique_ptr<FaultModel> make_sensor_dropouts_fault() {
  return std::make_unique<SensorDropouts>();
}

}  // namespace platoon::core
