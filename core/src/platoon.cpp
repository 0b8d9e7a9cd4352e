#include "platoon/core/platoon.hpp"

#include <stdexcept>
#include <string>

#include "platoon/core/fault_model.hpp"
#include "platoon/core/noise.hpp"

namespace platoon::core {

PlatoonModel build_platoon(const Scenario& s) {
  std::optional<Topology> built;
  validate(s, &built);  // builds the topology once; an admissible scenario always yields it
  const Topology& topo = *built;
  PlatoonModel pm;
  pm.reference = ReferenceTrajectory(s.reference_x, s.reference_y);
  pm.trigger = s.trigger;
  pm.policy = &trigger_policy(s.trigger.policy);
  pm.policy->configure(s, pm.trigger);
  pm.T = s.measurement.T;
  pm.zeta_bar = s.measurement.zeta_bar;
  pm.udot_step = s.controller.udot_step;
  pm.innovation = s.observer.innovation;
  pm.family = &controller_family(s.controller.family);
  pm.plant = &plant_model(s.plant.kind);
  const int n = static_cast<int>(s.vehicles.size());
  pm.vehicles.resize(n);
  pm.out.resize(n);
  std::vector<std::pair<const FaultModel*, const std::vector<FaultEntry>*>> faults;
  for (const FaultModel* f : fault_models().all())
    if (!s.faults.list(f->name()).empty()) faults.emplace_back(f, &s.faults.list(f->name()));
  for (int i = 1; i <= n; ++i) {
    const VehicleSpec& vs = s.vehicles[i - 1];
    VehicleModel& m = pm.vehicles[i - 1];
    m.id = i;
    m.plant.mass = vs.mass;
    m.plant.mass_actuator = vs.mass_actuator;
    m.plant.c_r = vs.c_r;
    m.plant.cda = vs.cda;
    m.plant.g = s.plant.g;
    m.plant.rho = s.plant.rho;
    m.plant.k_y = s.plant.k_y;
    m.plant.d = s.plant.disturbance;
    m.plant.phase = i * s.plant.disturbance.phase_step;  // φ_i = iπ/4
    m.plant.saturate = s.plant.saturate;
    m.plant.u_max[0] = s.plant.u_max[0];
    m.plant.u_max[1] = s.plant.u_max[1];
    m.plant.rate_limit = s.plant.rate_limit;
    m.plant.du_max[0] = s.plant.du_max[0];
    m.plant.du_max[1] = s.plant.du_max[1];
    for (const auto& [fault, entries] : faults)  // the plant hook (core/fault_model.hpp)
      for (const FaultEntry& e : *entries) fault->configure_plant(e, i, m.plant);
    m.delta[0] = vs.delta[0];
    m.delta[1] = vs.delta[1];
    m.b = topo.pinned(i) ? 1.0 : 0.0;
    for (int j : topo.in_neighbours(i))
      m.in.push_back({j, {s.vehicles[j - 1].delta[0], s.vehicles[j - 1].delta[1]}});
    m.set_consensus_weight(static_cast<double>(m.in.size()) + m.b);
    pm.out[i - 1] = topo.out_neighbours(i);
    m.controller = pm.family;
    m.plant_model = pm.plant;
    pm.plant->configure(s, m.plant);
    pm.family->configure(s, m);
    m.stride = pm.family->axis_stride(m);
    if (m.stride < pm.plant->size() || m.stride > kMaxAxisStride)
      throw std::logic_error(
          "controller family '" + s.controller.family + "' lays out " + std::to_string(m.stride) +
          " entries per axis on plant '" + s.plant.kind + "' (" + std::to_string(pm.plant->size()) +
          " of them the plant's); a state block holds " + std::to_string(pm.plant->size()) +
          " to " + std::to_string(kMaxAxisStride));
  }
  pm.headway = n > 0 ? pm.family->headway(pm.vehicles.front()) : 0.0;
  return pm;
}

HeldInputs initial_held(const PlatoonModel& pm, const Scenario& s, int index) {
  const VehicleModel& m = pm.vehicles[index];
  HeldInputs h;
  for (int a = 0; a < kAxes; ++a) {
    // The sensed position (docs/model.md §6): own, or the predecessor's (the reference for AV1).
    const double p = pm.innovation == Innovation::own ? s.vehicles[index].p0[a]
                     : index == 0                     ? pm.reference.at(0.0, a).p
                                                      : s.vehicles[index - 1].p0[a];
    h.p_meas[a] = p + measurement_noise(s.seed, m.id, a, 0, pm.zeta_bar);
  }
  for (const NeighbourLink& l : m.in) {
    const VehicleSpec& vj = s.vehicles[l.j - 1];
    Packet pk;
    for (int a = 0; a < kAxes; ++a) {
      pk.p_hat[a] = vj.p_hat0[a];
      pk.v_hat[a] = vj.v_hat0[a];
    }
    h.neighbours.push_back(pk);
  }
  if (pm.family->senses_gap() && index > 0) {  // the range sensor's first sample (§13)
    const VehicleSpec &v = s.vehicles[index], &prev = s.vehicles[index - 1];
    h.gap = prev.p0[0] - v.p0[0] + (h.p_meas[0] - v.p0[0]);
    h.gap_rate = prev.v0[0] - v.v0[0];
  }
  return h;
}

StateVector initial_state(const PlatoonModel& pm, const Scenario& s, int index,
                          const HeldInputs& held) {
  StateVector x{};
  family_of(pm.vehicles[static_cast<std::size_t>(index)])
      .initial_state(pm, s, index, held, x.data());
  return x;
}

}  // namespace platoon::core
