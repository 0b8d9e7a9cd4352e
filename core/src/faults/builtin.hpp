#pragma once
// The built-in fault models, one line each, in the order the schema, `platoon faults` and the
// fault matrix list them. A built-in is a file here defining make_<name>_fault() plus one entry
// in this list.
#include <memory>

#include "platoon/core/fault_model.hpp"

#define PLATOON_BUILTIN_FAULTS(X) \
  X(link_outages)                 \
  X(radio_outages) X(sensor_dropouts) X(sensor_biases) X(sensor_spikes) X(force_pulses)

namespace platoon::core {
#define PLATOON_DECLARE_FAULT(n) std::unique_ptr<FaultModel> make_##n##_fault();
PLATOON_BUILTIN_FAULTS(PLATOON_DECLARE_FAULT)
#undef PLATOON_DECLARE_FAULT
}  // namespace platoon::core
