#pragma once
// Internal to rt_executor: the fault hooks of one run (core/fault_model.hpp), installed from
// the scenario's entries in registry order, and what the executor asks of them at its sample,
// trigger and delivery points. Empty for a run without faults, which then never calls in.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "platoon/core/fault_model.hpp"
#include "platoon/core/scenario.hpp"

namespace platoon::rt {

class FaultTable final : public core::FaultHooks {
 public:
  // `ticks` converts seconds to the executor's ticks.
  FaultTable(const core::Scenario& s, std::int64_t (*ticks)(double));

  bool sensor_faults() const noexcept { return any_sensor_; }
  bool channel_faults() const noexcept { return !channel_.empty(); }
  bool actuator_faults() const noexcept { return any_actuator_; }
  bool has_sensor(std::size_t i) const noexcept { return !sensor_[i].empty(); }
  bool has_actuator(std::size_t i) const noexcept { return !actuator_[i].empty(); }

  // Vehicle i's (index) sample k at tick: false when withheld, else offset[] is what the
  // faults add (it starts at 0).
  bool sample(std::size_t i, std::int64_t tick, std::int64_t k, double offset[2]) const noexcept {
    offset[0] = offset[1] = 0.0;
    bool taken = true;
    for (const auto& h : sensor_[i]) taken = h->sample(tick, k, offset) && taken;
    return taken;
  }
  // Vehicle ids.
  bool blocks_send(int sender, int receiver, std::int64_t tick) const noexcept {
    for (const auto& h : channel_)
      if (h->blocks_send(sender, receiver, tick)) return true;
    return false;
  }
  bool blocks_arrival(int sender, int receiver, std::int64_t tick) const noexcept {
    for (const auto& h : channel_)
      if (h->blocks_arrival(sender, receiver, tick)) return true;
    return false;
  }
  double actuate(std::size_t i, std::int64_t tick, int axis, double u) const noexcept {
    for (const auto& h : actuator_[i]) u = h->apply(tick, axis, u);
    return u;
  }

  // core::FaultHooks
  std::uint64_t seed() const noexcept override { return seed_; }
  core::TickWindow window(const core::FaultEntry& e) const noexcept override;
  void add_sensor(int vehicle, std::unique_ptr<core::SensorFault> hook) override;
  void add_channel(std::unique_ptr<core::ChannelFault> hook) override;
  void add_actuator(int vehicle, std::unique_ptr<core::ActuatorFault> hook) override;

 private:
  std::uint64_t seed_;
  double duration_;
  std::int64_t (*ticks_)(double);
  std::vector<std::vector<std::unique_ptr<core::SensorFault>>> sensor_;      // per vehicle
  std::vector<std::unique_ptr<core::ChannelFault>> channel_;                 // every link
  std::vector<std::vector<std::unique_ptr<core::ActuatorFault>>> actuator_;  // per vehicle
  bool any_sensor_ = false, any_actuator_ = false;
};

}  // namespace platoon::rt
