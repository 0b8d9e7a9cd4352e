#pragma once
// A controller family: the per-vehicle control law the executor runs between and at events
// (docs/model.md §8 for the paper's, §13 for the linear CACC). Each family is one file (the
// built-ins in core/src/controllers/) implementing this interface, registered by name
// (`controller.family`); docs/extending.md walks through adding one.
//
// What a family supplies, and when the executor calls it (rt_executor/executor.hpp):
//   its state: axis_stride() entries per axis block, after the plant's (plant_model.hpp), set
//     at t = 0 by initial_state();
//   between events: rhs() — dx/dt of the whole block (it calls the plant for the plant entries),
//     with the held values (ZOH measurement, applied input u, newest neighbour packets);
//   at a trigger t_k: control() — ū(t_k), which the actuator applies and holds, and the terms
//     the sinks log; control_derivative() — u̇̂(t_k), only when the trigger policy asks;
//   at a sample: control() again when the policy checks the hold error;
//   what it broadcasts: the packet's p̂, v̂ come from the slots estimate_slot() names, u is the
//     applied input; what it reads of its neighbours' packets is its own business in rhs() and
//     control().
// Every trigger policy works with every family: a policy sees only u, ū and u̇̂.
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "platoon/core/linear_form.hpp"
#include "platoon/core/parameters.hpp"
#include "platoon/core/plant_model.hpp"
#include "platoon/core/reference.hpp"
#include "platoon/core/registry.hpp"
#include "platoon/core/time_terms.hpp"
#include "platoon/core/vehicle.hpp"

namespace platoon::core {

struct PlatoonModel;
struct Scenario;
class Topology;

// The name of a state entry within an axis block: `base`, and an index for an entry of an
// array (state_name adds the axis: "v_hat_x", "W_hat_y[2]").
struct EntryName {
  std::string_view base;
  int index = -1;
};

// A signal of a family's own state whose ultimate bound C3 reports beside the formation errors
// (the paper's observer errors, ‖Ŵ‖, Θ̂): a label, and its value at a vehicle's state x.
struct ReportedSignal {
  std::string_view label;
  double (*value)(const VehicleModel& m, const double* x) noexcept;
};

class ControllerFamily {
 public:
  virtual ~ControllerFamily() = default;
  virtual std::string_view name() const noexcept = 0;
  virtual std::string_view summary() const noexcept = 0;

  // A built-in scenario that runs this family (its name for builtin_scenario): the tests and
  // benchmarks that iterate the registry start from it.
  virtual std::string_view example_scenario() const noexcept = 0;

  // The constants the family reads from a scenario, declared once (core/parameters.hpp): the
  // schema, `--set`, validation's range checks and the docs' tables come from them. configure()
  // reads their values with s.parameters.number(path) / pair(path).
  virtual std::span<const ParameterBlock> parameter_blocks() const noexcept { return {}; }

  // Why this family cannot drive `plant` (a message naming plant.kind), or "" when it can.
  virtual std::string plant_mismatch(const PlantModel& plant) const = 0;
  // Problems with the scenario that only this family has (relations between its constants, the
  // topology it needs; the declared ranges are checked for every family), each "field: must
  // be ..., got ..."; build_platoon refuses a scenario with any.
  // `topology` is the scenario's, or nullptr when it is not admissible.
  virtual std::vector<std::string> validation_errors(const Scenario&, const Topology*) const {
    return {};
  }
  // Why this family's law cannot run under the `continuous` trigger policy in this scenario (a
  // message "field: ..."), or "" when it can. A family that can evaluates control() from the
  // true states at every instant: the executor then writes into HeldInputs, before each
  // evaluation, the exact position (t_meas = t), gap and gap rate, and a packet per link at t
  // (t_s = t) whose u is the sender's ū at t, which it computes first with the packets' u of
  // the stage before; so ū must not read any u (own or received) for the loop to be
  // well-posed. By default a family runs on held values only.
  virtual std::string continuous_mismatch(const Scenario&) const {
    return "controller.family: " + std::string(name()) +
           " evaluates its law on held values only; trigger.policy continuous needs a family "
           "that evaluates it at every instant (lti)";
  }
  // What is valid but likely not what the user meant (an lti law whose closed loop is not
  // Hurwitz), each "field: ...": the commands print them on stderr and run anyway. Called only
  // on a valid scenario (scenario_warnings, scenario.hpp).
  virtual std::vector<std::string> warnings(const Scenario&) const { return {}; }
  // Vehicle m's law on the x axis as linear rows (linear_form.hpp), every link of m.in up, when
  // the law is linear and reads the true states under `continuous` (lti); nullopt otherwise:
  // the certifier then says "not certifiable" (docs/certification.md).
  virtual std::optional<LinearLaw> linear_law(const VehicleModel&) const { return std::nullopt; }
  // Writes the family's constants into m.constants from the scenario (after the common fields,
  // the plant and the links are set).
  virtual void configure(const Scenario&, VehicleModel&) const {}

  // Entries per axis block: the plant's, then the family's (at most kMaxAxisStride).
  virtual int axis_stride(const VehicleModel& m) const noexcept = 0;
  // The name of the family's entry k of an axis block (plant_of(m).size() <= k < stride), for
  // diagnostics (state_name).
  virtual EntryName entry_name(const VehicleModel& m, int k) const noexcept = 0;
  // Whether the sample instants refresh HeldInputs::gap and gap_rate (a range sensor).
  virtual bool senses_gap() const noexcept { return false; }
  // The slots of p̂ and v̂ within an axis block: what the packets carry and the csv/metrics call
  // the estimate (a family without an observer names the plant's p, v).
  virtual int estimate_slot(int which /* 0: p̂, 1: v̂ */) const noexcept { return which; }
  // The constant time headway h of the spacing policy p_{i−1} − p_i = d_r + h v_i (0: constant
  // spacing); the spacing error of metrics, C3 and C7 subtracts h v_i (platoon.hpp).
  virtual double headway(const VehicleModel&) const noexcept { return 0.0; }
  // The signals of the family's state whose ultimate bounds C3 reports (none by default).
  virtual std::span<const ReportedSignal> reported_signals() const noexcept { return {}; }

  // x(0) of vehicle `index` (the whole state vector, plant entries included).
  virtual void initial_state(const PlatoonModel& pm, const Scenario& s, int index,
                             const HeldInputs& held, double* x) const = 0;
  // dx/dt at t; tt is the vehicle's time-terms cache (the integrator keeps one per vehicle).
  virtual void rhs(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
                   TimeTermsCache& tt, double t, const double* x, double* dx) const noexcept = 0;
  // rhs() of two vehicles (each at its own t, with its own cache) in one call: what an
  // integrator advancing two vehicles in lockstep calls (rt::Integrator::advance_two). A family
  // may fuse the two evaluations (the paper's does, in four AVX2 lanes); the results must be
  // rhs()'s, bit for bit.
  virtual void rhs_two(const VehicleModel* const m[2], const ReferenceTrajectory& ref,
                       const HeldInputs* const in[2], TimeTermsCache* const tt[2],
                       const double t[2], const double* const x[2],
                       double* const dx[2]) const noexcept {
    for (int v = 0; v < 2; ++v) rhs(*m[v], ref, *in[v], *tt[v], t[v], x[v], dx[v]);
  }
  // ū(t) on both axes and the terms sinks log (z1: the tracking or spacing error, z2: its
  // rate, d: the desired trajectory).
  virtual void control(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
                       double t, const double* x, AxisTerms terms[2]) const noexcept = 0;
  // u̇̂(t): the derivative of ū along the closed-loop flow with the held values (whose u is the
  // new one); h is controller.udot_step for families that difference.
  virtual void control_derivative(const VehicleModel& m, const ReferenceTrajectory& ref,
                                  const HeldInputs& in, double t, const double* x,
                                  const AxisTerms terms[2], double h,
                                  double u_dot[2]) const noexcept = 0;
};

// The registry; the built-ins (paper, cacc, acc, lti) are in it from the start.
Registry<ControllerFamily>& controller_families();

// @throws InputError("controller.family", ...) naming the known ones.
inline const ControllerFamily& controller_family(std::string_view name) {
  return controller_families().get(name, "controller.family");
}

// A vehicle's family. Inline: sinks ask for it at every sample.
inline const ControllerFamily& family_of(const VehicleModel& m) noexcept {
  assert(m.controller != nullptr);
  return *m.controller;
}

// Registers a family defined outside core from its own file:
//   PLATOON_REGISTER_CONTROLLER(MyFamily);
#define PLATOON_REGISTER_CONTROLLER(Type)                                                \
  static const ::platoon::core::ControllerFamily& platoon_registered_controller_##Type = \
      ::platoon::core::controller_families().add(std::make_unique<Type>())

}  // namespace platoon::core
