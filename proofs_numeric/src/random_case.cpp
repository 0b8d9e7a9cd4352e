#include "platoon/proofs_numeric/random_case.hpp"

#include "platoon/core/noise.hpp"

namespace platoon::proofs {

RandomCase draw_case(std::uint64_t seed, int n_lo, int n_hi, double duration,
                     double extra_edge_probability, double pin_probability) {
  using R = RandomRanges;
  std::uint64_t counter = 0;
  auto u01 = [&] {
    return core::unit_uniform(core::counter_hash(seed, core::Stream::initial, 0, counter++, 0));
  };
  auto in = [&](double lo, double hi) { return lo + (hi - lo) * u01(); };
  RandomCase c;
  c.seed = seed;
  c.duration = duration;
  const int n = n_lo + static_cast<int>(u01() * (n_hi - n_lo + 1));
  c.vehicles.resize(static_cast<std::size_t>(std::min(n, n_hi)));
  for (auto& v : c.vehicles) {
    v.mass = in(R::mass_lo, R::mass_hi);
    v.offset = {in(-R::dp, R::dp),         in(-R::dpy, R::dpy),       in(-R::dv, R::dv),
                in(-R::dp_hat, R::dp_hat), in(-R::dp_hat, R::dp_hat), in(-R::dv_hat, R::dv_hat)};
  }
  c.edges = core::topology_edges(
      {core::TopologyKind::random, {}, {extra_edge_probability, pin_probability, seed}},
      static_cast<int>(c.vehicles.size()));
  c.s_sigma = in(R::s_sigma_lo, R::s_sigma_hi);
  c.s_D = in(R::s_D_lo, R::s_D_hi);
  c.s_Lambda = in(R::s_Lambda_lo, R::s_Lambda_hi);
  c.T_max = in(R::T_max_lo, R::T_max_hi);
  return c;
}

core::Scenario random_case(const RandomCase& c) {
  core::Scenario s = core::linear_scenario();
  s.name = "random-" + std::to_string(c.seed) + "-n" + std::to_string(c.vehicles.size());
  s.duration = c.duration;
  s.seed = c.seed;
  s.metrics.t_settle = c.duration / 2;
  s.trigger.s_sigma = c.s_sigma;
  s.trigger.s_D = c.s_D;
  s.trigger.s_Lambda = c.s_Lambda;
  s.trigger.T_max = c.T_max;
  apply_random_platoon(s, c);
  return s;
}

void apply_random_platoon(core::Scenario& s, const RandomCase& c) {
  s.topology = {core::TopologyKind::explicit_edges, c.edges, {}};
  s.vehicles.clear();
  const double x0 = s.reference_x.p0, y0 = s.reference_y.p0, v0 = s.reference_x.v0;
  for (std::size_t i = 0; i < c.vehicles.size(); ++i) {
    const RandomVehicle& r = c.vehicles[i];
    core::VehicleSpec v;
    v.mass = v.mass_actuator = r.mass;
    v.c_r = 0.01;
    v.cda = 0.7;
    v.delta = {-RandomRanges::spacing * static_cast<double>(i), 0.0};
    v.p0 = {x0 + v.delta[0] + r.offset[0], y0 + r.offset[1]};
    v.v0 = {v0 + r.offset[2], 0.0};
    v.p_hat0 = {v.p0[0] + r.offset[3], v.p0[1] + r.offset[4]};
    v.v_hat0 = {v.v0[0] + r.offset[5], 0.0};
    s.vehicles.push_back(v);
  }
}

}  // namespace platoon::proofs
