#pragma once
// The mutable state of one vehicle (docs/architecture.md "State and models"): the models are
// const, this is what changes. Only the executor writes it; integrators advance x, sinks read.
#include <cstdint>

#include "platoon/core/vehicle.hpp"
#include "platoon/core/trigger.hpp"
#include "platoon/rt_executor/event_queue.hpp"

namespace platoon::rt {

struct VehicleRuntime {
  core::StateVector x{};     // the plant's and the family's entries at time `tick`
  core::HeldInputs held;     // ZOH measurement, applied input, neighbour packets
  std::int64_t tick = 0;     // ns; the time x is at
  EventHandle next_trigger;  // pending scheduled trigger (self, periodic)
  core::TriggerTerm pending_term = core::TriggerTerm::start;  // what set that trigger's time
  std::int64_t last_trigger_tick = -1;
  std::uint64_t triggers = 0;
  std::uint64_t packets_sent = 0;
};

}  // namespace platoon::rt
