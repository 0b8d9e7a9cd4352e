// faults.sensor_spikes: at each sample in the window, independently per axis with
// `probability`, p̃ gets ±magnitude, sign and occurrence drawn from the seed (docs/model.md §4).
#include "builtin.hpp"
#include "platoon/core/noise.hpp"
#include "platoon/core/scenario.hpp"

namespace platoon::core {
namespace {

constexpr FaultField kFields[] = {
    {{"vehicle", ParameterKind::integer, {1}, 1, kMaxVehicles, false, false, "", "whose sensor"},
     true},
    {{"probability",
      ParameterKind::number,
      {0.01},
      0,
      1,
      false,
      false,
      "",
      "of a spike, per sample and axis"},
     false},
    {{"magnitude", ParameterKind::number, {1.0}, 0, 1e4, false, false, "m", "of a spike"}, false},
};
constexpr RobustnessCell kCells[] = {
    {"sensor", "AV2's sensor spikes ±1 m, 1% of samples",
     "faults.sensor_spikes=[{vehicle: 2, probability: 0.01, magnitude: 1, start: 0, end: .inf}]"},
};

class Spikes final : public SensorFault {
 public:
  Spikes(std::uint64_t seed, int vehicle, std::size_t index, double probability, double magnitude,
         TickWindow w)
      : seed_(seed),
        vehicle_(vehicle),
        index_(index),
        probability_(probability),
        magnitude_(magnitude),
        window_(w) {}
  bool sample(std::int64_t tick, std::int64_t k, double offset[2]) const noexcept override {
    if (window_.open(tick))
      for (int a = 0; a < 2; ++a)
        offset[a] += sensor_spike(seed_, vehicle_, a, k, index_, probability_, magnitude_);
    return true;
  }

 private:
  std::uint64_t seed_;
  int vehicle_;
  std::size_t index_;  // two spike entries of one vehicle draw from different streams
  double probability_, magnitude_;
  TickWindow window_;
};

class SensorSpikes final : public FaultModel {
 public:
  std::string_view name() const noexcept override { return "sensor_spikes"; }
  std::string_view summary() const noexcept override {
    return "at each sample in the window, per axis with that probability, p̃ gets ±magnitude "
           "(drawn from the seed)";
  }
  std::span<const FaultField> fields() const noexcept override { return kFields; }
  std::span<const RobustnessCell> robustness_cells() const noexcept override { return kCells; }
  void install(const FaultEntry& e, std::size_t index, FaultHooks& hooks) const override {
    hooks.add_sensor(e.vehicle(0),
                     std::make_unique<Spikes>(hooks.seed(), e.vehicle(0), index, e.number(1),
                                              e.number(2), hooks.window(e)));
  }
};

}  // namespace

std::unique_ptr<FaultModel> make_sensor_spikes_fault() {
  return std::make_unique<SensorSpikes>();
}

}  // namespace platoon::core
