#pragma once
// A fault model: a list under `faults:` in a scenario (`faults.<name>`, fault_spec.hpp), each
// entry the fields the model declares and a window [start, end), and what it does at the four
// points a run offers it (docs/model.md §3–§5):
//   the sensor   — at a vehicle's sample instant, withhold the sample (the zero-order hold keeps
//                  the last one) or add to it (SensorFault);
//   the channel  — lose a packet when it is sent, or when a delayed one arrives (ChannelFault);
//   the actuator — change the input a vehicle applies (ActuatorFault);
//   the plant    — windows of extra force on a vehicle's plant (configure_plant: the
//                  integrators step across them exactly, as they do the disturbance).
// Each built-in is one file in core/src/faults/; a user's own is one file and one registration
// line (PLATOON_REGISTER_FAULT), like a controller family or a trigger policy: the schema, the
// validation, `platoon faults`, the executor and scripts/robustness.py's fault matrix all
// iterate this registry, so none of them names a fault. docs/extending.md walks through one.
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "platoon/core/fault_spec.hpp"
#include "platoon/core/parameters.hpp"
#include "platoon/core/registry.hpp"
#include "platoon/core/topology.hpp"

namespace platoon::core {

struct Scenario;
struct PlantParams;
class Topology;

// A field of an entry, declared like a parameter: key, kind, range, unit and meaning (every
// field is required in a scenario file; the default is what add_fault() fills in for a field a
// C++ caller leaves out).
struct FaultField {
  Parameter parameter;
  bool vehicle = false;  // a vehicle id: an integer in [1, N] for the scenario's N vehicles
};

// An entry's window in the executor's ticks (ns): one whose end is at or past the run's
// duration never closes.
struct TickWindow {
  std::int64_t start = 0, end = 0;
  bool open(std::int64_t tick) const noexcept { return tick >= start && tick < end; }
};

// At each sample instant k (at `tick`) of the vehicle it was installed on.
class SensorFault {
 public:
  virtual ~SensorFault() = default;
  // false withholds the sample (the hold keeps the last p̃, and a range sensor's reading);
  // otherwise the fault may add to offset[axis], the error p̃ (and the range sensor's gap, on
  // x) gets beyond the measurement noise ζ. Hooks run in registry order, then entry order.
  virtual bool sample(std::int64_t tick, std::int64_t k, double offset[2]) const noexcept = 0;
};

// Packets between vehicles (ids 1..N).
class ChannelFault {
 public:
  virtual ~ChannelFault() = default;
  // A packet sender → receiver sent at tick: true loses it (nothing goes on the air;
  // summary.json counts it in channel.lost_to_faults).
  virtual bool blocks_send(int sender, int receiver, std::int64_t tick) const noexcept = 0;
  // A delayed packet reaching `receiver` at tick: true loses it on arrival.
  virtual bool blocks_arrival(int /*sender*/, int /*receiver*/,
                              std::int64_t /*tick*/) const noexcept {
    return false;
  }
};

// At each trigger of the vehicle it was installed on.
class ActuatorFault {
 public:
  virtual ~ActuatorFault() = default;
  // The input applied on `axis` from the command u (after the plant's saturation and rate
  // limit, docs/model.md §3); the vehicle holds it until its next trigger.
  virtual double apply(std::int64_t tick, int axis, double u) const noexcept = 0;
};

// Where a fault's hooks go when a run is built (rt_executor implements it).
class FaultHooks {
 public:
  virtual ~FaultHooks() = default;
  virtual std::uint64_t seed() const noexcept = 0;  // the scenario's: for a fault's own draws
  virtual TickWindow window(const FaultEntry& e) const noexcept = 0;
  virtual void add_sensor(int vehicle, std::unique_ptr<SensorFault> hook) = 0;
  virtual void add_channel(std::unique_ptr<ChannelFault> hook) = 0;
  virtual void add_actuator(int vehicle, std::unique_ptr<ActuatorFault> hook) = 0;
};

// A row of the fault matrix (scripts/robustness.py, docs/robustness.md): what the row shows
// and the `--set` assignment that gives it (on the built-in `linear`, faults from 20 s).
struct RobustnessCell {
  std::string_view group;  // rows of one model share it ("radio")
  std::string_view label;
  std::string_view set;  // "faults.radio_outages=[{vehicle: 2, start: 20, end: 21}]"
};

class FaultModel {
 public:
  virtual ~FaultModel() = default;
  // The key of its list: `faults.<name>` (sensor_biases).
  virtual std::string_view name() const noexcept = 0;
  // Its effect, one line (`platoon faults`, docs/scenario-format.md's table).
  virtual std::string_view summary() const noexcept = 0;
  // Each entry's fields, in the order values[] holds them; start and end follow.
  virtual std::span<const FaultField> fields() const noexcept = 0;
  // Problems only this model sees, each "path...: must be ..., got ..." (path is
  // "faults.<name>[k]"; the declared ranges, vehicle ids and the window are checked for every
  // model). `topology`: the scenario's, or nullptr when it is not admissible.
  virtual std::vector<std::string> validation_errors(const FaultEntry&, const std::string& /*path*/,
                                                     const Scenario&, const Topology*) const {
    return {};
  }
  // The plant hook, when the platoon is built: what the entry changes in vehicle `vehicle`'s
  // plant (a window of force: PlantParams::pulses).
  virtual void configure_plant(const FaultEntry&, int /*vehicle*/, PlantParams&) const {}
  // The sensor, channel and actuator hooks, when a run is built; `index` is the entry's place
  // in its list (a fault's own random stream).
  virtual void install(const FaultEntry&, std::size_t /*index*/, FaultHooks&) const {}
  // The links (from → to) the entry takes down over its window, when that is all it does (a
  // link or a radio outage): the certifier's mode switches. nullopt: it does something else.
  virtual std::optional<std::vector<Edge>> links_taken_down(const FaultEntry&,
                                                            const Topology&) const {
    return std::nullopt;
  }
  // Its rows of the fault matrix (at least one, so that every model is in it).
  virtual std::span<const RobustnessCell> robustness_cells() const noexcept = 0;
};

// The registry; the built-ins (core/src/faults/builtin.hpp) are in it from the start.
Registry<FaultModel>& fault_models();

// The index of field `key` in m.fields(). @throws std::logic_error when m has none.
std::size_t field_index(const FaultModel& m, std::string_view key);

// A field's value for add_fault: a number (a vehicle id) or a pair.
struct FaultValue {
  FaultValue(std::string_view k, double v) : key(k), value{v, 0.0} {}
  FaultValue(std::string_view k, int v) : key(k), value{static_cast<double>(v), 0.0} {}
  FaultValue(std::string_view k, std::array<double, 2> v) : key(k), value(v) {}
  std::string_view key;
  std::array<double, 2> value;
};
// Appends an entry to s.faults' list of model `model`, the fields not given at their declared
// defaults: add_fault(s, "sensor_biases", {{"vehicle", 2}, {"bias", {0.5, 0.0}}}, 20, INFINITY).
// @throws std::logic_error for a model or field no one registered: a programming error.
FaultEntry& add_fault(Scenario& s, std::string_view model, std::initializer_list<FaultValue> values,
                      double start, double end);

// Registers a fault model defined outside core from its own file:
//   PLATOON_REGISTER_FAULT(MyFault);
#define PLATOON_REGISTER_FAULT(Type)                                          \
  static const ::platoon::core::FaultModel& platoon_registered_fault_##Type = \
      ::platoon::core::fault_models().add(std::make_unique<Type>())

}  // namespace platoon::core
