#include "fault_table.hpp"

#include <stdexcept>
#include <string>

namespace platoon::rt {

FaultTable::FaultTable(const core::Scenario& s, std::int64_t (*ticks)(double))
    : seed_(s.seed),
      duration_(s.duration),
      ticks_(ticks),
      sensor_(s.vehicles.size()),
      actuator_(s.vehicles.size()) {
  for (const core::FaultModel* m : core::fault_models().all()) {
    const std::vector<core::FaultEntry>& entries = s.faults.list(m->name());
    for (std::size_t k = 0; k < entries.size(); ++k) m->install(entries[k], k, *this);
  }
}

core::TickWindow FaultTable::window(const core::FaultEntry& e) const noexcept {
  // An end at or past the duration (or .inf) never closes; a start at or past it never opens
  // (and is not converted: start·1e9 past 2^63 ns would overflow the ticks).
  if (e.start >= duration_) return {INT64_MAX, INT64_MAX};
  return {ticks_(e.start), e.end >= duration_ ? INT64_MAX : ticks_(e.end)};
}

namespace {
std::size_t index_of(int vehicle, std::size_t n) {
  if (vehicle < 1 || static_cast<std::size_t>(vehicle) > n)
    throw std::logic_error("a fault hook installed on AV" + std::to_string(vehicle) +
                           ", not a vehicle of the scenario (validation checks vehicle fields)");
  return static_cast<std::size_t>(vehicle - 1);
}
}  // namespace

void FaultTable::add_sensor(int vehicle, std::unique_ptr<core::SensorFault> hook) {
  sensor_[index_of(vehicle, sensor_.size())].push_back(std::move(hook));
  any_sensor_ = true;
}

void FaultTable::add_channel(std::unique_ptr<core::ChannelFault> hook) {
  channel_.push_back(std::move(hook));
}

void FaultTable::add_actuator(int vehicle, std::unique_ptr<core::ActuatorFault> hook) {
  actuator_[index_of(vehicle, actuator_.size())].push_back(std::move(hook));
  any_actuator_ = true;
}

}  // namespace platoon::rt
