// faults.sensor_biases: p̃ = p + ζ + bias in the window (docs/model.md §4).
#include "builtin.hpp"
#include "platoon/core/scenario.hpp"

namespace platoon::core {
namespace {

constexpr FaultField kFields[] = {
    {{"vehicle", ParameterKind::integer, {1}, 1, kMaxVehicles, false, false, "", "whose sensor"},
     true},
    {{"bias", ParameterKind::pair, {0, 0}, -1e4, 1e4, false, false, "m", "added to p̃ [x, y]"},
     false},
};
constexpr RobustnessCell kCells[] = {
    {"sensor", "AV2's sensor biased 0.5 m in x (from 20 s)",
     "faults.sensor_biases=[{vehicle: 2, bias: [0.5, 0], start: 20, end: .inf}]"},
};

class Bias final : public SensorFault {
 public:
  Bias(std::array<double, 2> bias, TickWindow w) : bias_(bias), window_(w) {}
  bool sample(std::int64_t tick, std::int64_t, double offset[2]) const noexcept override {
    if (window_.open(tick))
      for (int a = 0; a < 2; ++a) offset[a] += bias_[static_cast<std::size_t>(a)];
    return true;
  }

 private:
  std::array<double, 2> bias_;
  TickWindow window_;
};

class SensorBiases final : public FaultModel {
 public:
  std::string_view name() const noexcept override { return "sensor_biases"; }
  std::string_view summary() const noexcept override { return "p̃ = p + ζ + bias in the window"; }
  std::span<const FaultField> fields() const noexcept override { return kFields; }
  std::span<const RobustnessCell> robustness_cells() const noexcept override { return kCells; }
  void install(const FaultEntry& e, std::size_t, FaultHooks& hooks) const override {
    hooks.add_sensor(e.vehicle(0), std::make_unique<Bias>(e.pair(1), hooks.window(e)));
  }
};

}  // namespace

std::unique_ptr<FaultModel> make_sensor_biases_fault() {
  return std::make_unique<SensorBiases>();
}

}  // namespace platoon::core
