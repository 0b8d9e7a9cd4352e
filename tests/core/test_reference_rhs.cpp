// The optimised right-hand sides against a plain reference (tests/reference/reference_rhs.hpp:
// scalar code written from docs/model.md's equations, std::exp/std::tanh/std::sin, no lanes, no
// caches). Bit equality with an earlier build (the fingerprints) catches change; this catches
// wrongness. Each family is evaluated through the registry (ControllerFamily::rhs, rhs_two and
// control, as the executor calls them), under SSE2 and, where the CPU has it, AVX2, at random
// states, held values, packets and times.
//
// The bound: |fast − reference| ≤ 16 ε S per entry, ε = 2⁻⁵², S the magnitude of the largest
// term the entry sums (and at least |reference| and 1): an entry that cancels terms of 100 to a
// result of 1 carries their rounding, not its own. The two differ by the project's own
// exp/expm1/tanh (≤ 2.5 ulp, tests/core/test_simd.cpp), the RBF's recurrence for Ψ (whose
// error, like the direct formula's, is that of the rounded exponents: paper_scales below
// counts it) and the order of a few sums, which stays inside 16 ulp of the largest term. Each test
// prints the worst ratio it saw to that bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "../reference/reference_rhs.hpp"
#include "platoon/core/controller_family.hpp"
#include "platoon/core/fault_model.hpp"
#include "platoon/core/isa.hpp"
#include "platoon/core/paper_controller.hpp"
#include "platoon/core/platoon.hpp"

using namespace platoon;
namespace ref = platoon_reference;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kUlps = 16.0;

// The worst |fast − reference| / (16 ε max(|reference|, scale, 1)) seen by a test, and where.
struct Agreement {
  double worst = 0.0;
  std::string where;
  void compare(const std::string& what, int j, double fast, double reference, double scale = 0) {
    const double r =
        std::fabs(fast - reference) / (kUlps * kEps * std::max({std::fabs(reference), scale, 1.0}));
    if (!(r <= worst)) {  // a NaN on either side is the worst
      worst = std::isnan(r) ? HUGE_VAL : r;
      where = what + " entry " + std::to_string(j) + ": fast " + std::to_string(fast) +
              ", reference " + std::to_string(reference);
    }
  }
};

// Runs f once with each instruction set the CPU has (core/isa.hpp), restoring the choice.
template <class F>
void under_each_isa(F f) {
  const bool had = core::avx2();
  for (int avx2 : {0, 1}) {
    if (avx2 && core::isa() != core::Isa::avx2 && !had) continue;  // no AVX2 here
    core::detail::avx2_chosen.store(avx2, std::memory_order_relaxed);
    f(avx2 ? "avx2" : "sse2");
  }
  core::detail::avx2_chosen.store(had ? 1 : 0, std::memory_order_relaxed);
}

ref::RefSample sample(const core::ReferenceTrajectory& r, double t, int axis) {
  const core::ReferenceSample s = r.at(t, axis);
  return {s.p, s.v, s.a};
}

// The external force on a vehicle's axis as docs/model.md §3 defines it, evaluated directly.
double external_force(const core::VehicleModel& m, int axis, double t) {
  const core::DisturbanceSpec& d = m.plant.d;
  const ref::Disturbance dist{d.ax1, d.wx1, d.ax2, d.wx2, d.ay, d.wy, m.plant.phase};
  double f = ref::disturbance_force(dist, axis, t);
  for (const core::ForceWindow& w : m.plant.pulses)
    if (t >= w.start && t < w.end) f += w.force[axis];
  return f;
}

ref::PointMassParams point_mass(const core::PlantParams& p) {
  return {p.mass, p.mass_actuator, p.c_r, p.cda, p.g, p.rho, p.k_y};
}

ref::Packet packet(const core::Packet& p) {
  return {p.t_s, {p.p_hat[0], p.p_hat[1]}, {p.v_hat[0], p.v_hat[1]}, {p.u[0], p.u[1]}};
}

// A random state of vehicle i of a run near its formation point at t: truth within a few metres
// and m/s, the family's entries of order 1–10.
struct Draw {
  std::mt19937_64 rng;
  double u(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
};

void draw_packets(Draw& g, const core::PlatoonModel& pm, const core::VehicleModel& m, double t,
                  core::HeldInputs& held) {
  held.neighbours.resize(m.in.size());
  for (std::size_t k = 0; k < m.in.size(); ++k) {
    core::Packet& p = held.neighbours[k];
    p.t_s = t - g.u(0.0, 0.3);
    for (int a = 0; a < 2; ++a) {
      const core::ReferenceSample r = pm.reference.at(p.t_s, a);
      p.p_hat[a] = r.p + m.in[k].delta[a] + g.u(-2.0, 2.0);
      p.v_hat[a] = r.v + g.u(-1.0, 1.0);
      p.u[a] = g.u(-3.0, 3.0);
    }
  }
}

// The paper's vehicle m of scenario s as the reference takes it: the constants from the
// scenario (not from the optimised code's model), the geometry from the model.
ref::PaperVehicle paper_reference(const core::Scenario& s, const core::VehicleModel& m) {
  const core::ParameterValues& v = s.parameters;
  const auto K1 = v.pair("controller.K1"), K2 = v.pair("controller.K2");
  ref::PaperVehicle veh;
  veh.plant = point_mass(m.plant);
  veh.gains = {{K1[0], K1[1]},
               {K2[0], K2[1]},
               v.number("controller.C1"),
               v.number("controller.C2"),
               v.number("observer.L1"),
               v.number("observer.L2"),
               v.number("controller.Gamma"),
               v.number("controller.sigma_W"),
               v.number("controller.gamma_Theta"),
               v.number("controller.sigma_Theta"),
               v.number("controller.epsilon")};
  veh.rbf = ref::evenly_spaced_rbf(static_cast<int>(v.number("controller.rbf.count")),
                                   v.number("controller.rbf.lo"), v.number("controller.rbf.hi"),
                                   v.number("controller.rbf.width"));
  veh.delta[0] = m.delta[0];
  veh.delta[1] = m.delta[1];
  veh.b = m.b;
  veh.c = m.c;
  return veh;
}
std::vector<ref::Neighbour> neighbours_of(const core::VehicleModel& m,
                                          const core::HeldInputs& held) {
  std::vector<ref::Neighbour> nb;
  for (std::size_t k = 0; k < m.in.size(); ++k)
    nb.push_back({packet(held.neighbours[k]), {m.in[k].delta[0], m.in[k].delta[1]}});
  return nb;
}

// The largest term each entry of the paper's dx/dt sums, and ū's (docs/model.md §3, §6, §8),
// from the reference's own terms.
void paper_scales(const ref::PaperVehicle& veh, const std::vector<ref::Neighbour>& nb,
                  const ref::RefSample r[2], const ref::PaperHeld& h, const double d[2], double t,
                  const double* x, double* scale, double u_scale[2]) {
  namespace ps = ref::paper_slot;
  const ref::PaperGains& g = veh.gains;
  const int st = ref::paper_stride(veh.rbf.count);
  for (int a = 0; a < 2; ++a) {
    const ref::PaperAxisTerms at = ref::paper_axis_terms(veh, nb, r, a, t, x);
    const double* xa = x + a * st;
    double* s = scale + a * st;
    const double innov = std::fabs(h.p_meas[a] - xa[ps::p_hat]);
    const double f = std::fabs(ref::resistance_force(veh.plant, a, xa[ps::v]));
    s[ps::p] = std::fabs(xa[ps::v]);
    s[ps::v] = std::max({std::fabs(veh.plant.mass_actuator * h.u[a]), f, std::fabs(d[a])}) /
               veh.plant.mass;
    s[ps::p_hat] = std::max(std::fabs(xa[ps::v_hat]), g.L1 * innov);
    s[ps::v_hat] = std::max({std::fabs(h.u[a]), std::fabs(at.nn), g.L2 * innov});
    s[ps::phi] = g.C1 * std::max(std::fabs(at.q_dot), std::fabs(xa[ps::phi]));
    s[ps::varphi] = g.C2 * std::max(std::fabs(at.alpha), std::fabs(xa[ps::varphi]));
    s[ps::theta] = g.gamma_Theta * std::max(std::fabs(at.z2 * at.tanh_z2),
                                            g.sigma_Theta * std::fabs(xa[ps::theta]));
    // ψ_k = exp(−d_k²), d_k = (v̂ − μ_k)/η, carries the rounding of its exponent: the direct
    // formula's, d_k², and the recurrence's (core/rbf.hpp), ψ_0 = exp(−d_0²) times k factors
    // exp(2Δd_0 − Δ²) s^j: relative errors of about (d_0² + k|2Δd_0| + k²Δ²) ε. Ŵᵀ Ψ sums the
    // terms W_k ψ_k.
    const double spacing =
        veh.rbf.count > 1 ? (veh.rbf.centres[1] - veh.rbf.centres[0]) / veh.rbf.width : 0.0;
    const double d0 = (xa[ps::v_hat] - veh.rbf.centres[0]) / veh.rbf.width;
    double w_terms = 0;
    for (int k = 0; k < veh.rbf.count; ++k) {
      const double dk = (xa[ps::v_hat] - veh.rbf.centres[k]) / veh.rbf.width;
      const double cond =
          1.0 + dk * dk + d0 * d0 + k * std::fabs(2.0 * spacing * d0) + k * k * spacing * spacing;
      s[ps::w + k] = g.Gamma * std::max(std::fabs(at.psi[k] * at.z2) * cond,
                                        g.sigma_W * std::fabs(xa[ps::w + k]));
      w_terms = std::max(w_terms, std::fabs(xa[ps::w + k] * at.psi[k]) * cond);
    }
    s[ps::v_hat] = std::max(s[ps::v_hat], w_terms);
    u_scale[a] = std::max({std::fabs(at.z1), g.K2[a] * std::fabs(at.z2),
                           g.C1 * std::fabs(at.q_dot - xa[ps::phi]),
                           g.C2 * std::fabs(at.alpha - xa[ps::varphi]), std::fabs(at.nn), w_terms,
                           std::fabs(xa[ps::theta] * at.tanh_z2)});
  }
}

// The paper's family (docs/model.md §3, §6–§8) on `linear`, with disturbances, a force pulse
// and every vehicle's own links.
TEST(ReferenceRhs, PaperFamilyAgreesWithThePlainEquations) {
  core::Scenario s = core::linear_scenario();
  core::add_fault(s, "force_pulses", {{"vehicle", 2}, {"force", {-3000.0, 500.0}}}, 0.0, 100.0);
  const core::PlatoonModel pm = core::build_platoon(s);
  const core::ControllerFamily& family = core::controller_family("paper");
  Agreement rhs, control;
  under_each_isa([&](const char* isa) {
    Draw g{std::mt19937_64(11)};
    for (int trial = 0; trial < 2000; ++trial) {
      const std::size_t i = static_cast<std::size_t>(trial) % pm.vehicles.size();
      const core::VehicleModel& m = pm.vehicles[i];
      const double t = g.u(0.0, 50.0);
      const int st = m.axis_stride();
      core::StateVector x{};
      core::HeldInputs held;
      for (int a = 0; a < 2; ++a) {
        const core::ReferenceSample r = pm.reference.at(t, a);
        double* xa = x.data() + a * st;
        xa[core::paper_slot::p] = r.p + m.delta[a] + g.u(-5.0, 5.0);
        xa[core::paper_slot::v] = r.v + g.u(-3.0, 3.0);
        xa[core::paper_slot::p_hat] = xa[core::paper_slot::p] + g.u(-1.0, 1.0);
        // v̂ beyond the centres now and then: the RBF's direct formula instead of the recurrence
        xa[core::paper_slot::v_hat] =
            trial % 9 == 0 ? g.u(-40.0, 40.0) : xa[core::paper_slot::v] + g.u(-1.0, 1.0);
        xa[core::paper_slot::phi] = g.u(-5.0, 5.0);
        xa[core::paper_slot::varphi] = g.u(-5.0, 5.0);
        xa[core::paper_slot::theta] = g.u(-2.0, 2.0);
        for (int k = 0; k < core::paper_constants(m).rbf.count; ++k)
          xa[core::paper_slot::w + k] = g.u(-3.0, 3.0);
        held.p_meas[a] = xa[core::paper_slot::p] + g.u(-0.05, 0.05);
        held.u[a] = g.u(-5.0, 5.0);
      }
      draw_packets(g, pm, m, t, held);

      // The plain equations, from the scenario's constants.
      const ref::PaperVehicle veh = paper_reference(s, m);
      const std::vector<ref::Neighbour> nb = neighbours_of(m, held);
      const ref::RefSample r[2] = {sample(pm.reference, t, 0), sample(pm.reference, t, 1)};
      const ref::PaperHeld h{{held.p_meas[0], held.p_meas[1]}, {held.u[0], held.u[1]}};
      const double d[2] = {external_force(m, 0, t), external_force(m, 1, t)};
      double want[core::kMaxStateSize] = {}, want_u[2], scale[core::kMaxStateSize] = {}, u_scale[2];
      ref::paper_rhs(veh, nb, r, h, d, t, x.data(), want);
      ref::paper_control(veh, nb, r, t, x.data(), want_u);
      paper_scales(veh, nb, r, h, d, t, x.data(), scale, u_scale);

      core::StateVector got{};
      core::TimeTermsCache tt;
      family.rhs(m, pm.reference, held, tt, t, x.data(), got.data());
      const std::string what =
          std::string(isa) + " AV" + std::to_string(m.id) + " t=" + std::to_string(t) + " rhs";
      for (int j = 0; j < m.state_size(); ++j) rhs.compare(what, j, got[j], want[j], scale[j]);
      core::AxisTerms terms[2];
      family.control(m, pm.reference, held, t, x.data(), terms);
      for (int a = 0; a < 2; ++a)
        control.compare(what + " u_bar", a, terms[a].u_bar, want_u[a], u_scale[a]);

      // The fused pair (rhs_two) with the same vehicle twice at two instants: each lane its own
      // (lane 1 against the reference at the later instant).
      core::StateVector got2{}, other{};
      core::TimeTermsCache t0, t1;
      const core::VehicleModel* const mm[2] = {&m, &m};
      const core::HeldInputs* const hh[2] = {&held, &held};
      core::TimeTermsCache* const cc[2] = {&t0, &t1};
      const double ts[2] = {t, t + 0.25};
      const double* const xs[2] = {x.data(), x.data()};
      double* const dxs[2] = {got2.data(), other.data()};
      family.rhs_two(mm, pm.reference, hh, cc, ts, xs, dxs);
      const double t2 = ts[1];
      const ref::RefSample r2[2] = {sample(pm.reference, t2, 0), sample(pm.reference, t2, 1)};
      const double d2[2] = {external_force(m, 0, t2), external_force(m, 1, t2)};
      double want2[core::kMaxStateSize] = {}, scale2[core::kMaxStateSize] = {}, u_scale2[2];
      ref::paper_rhs(veh, nb, r2, h, d2, t2, x.data(), want2);
      paper_scales(veh, nb, r2, h, d2, t2, x.data(), scale2, u_scale2);
      for (int j = 0; j < m.state_size(); ++j) {
        rhs.compare(what + " (pair, lane 0)", j, got2[j], want[j], scale[j]);
        rhs.compare(what + " (pair, lane 1)", j, other[j], want2[j], scale2[j]);
      }
    }
  });
  std::printf("paper rhs: worst %.3g of the bound (%s); u_bar: worst %.3g (%s)\n", rhs.worst,
              rhs.where.c_str(), control.worst, control.where.c_str());
  EXPECT_LE(rhs.worst, 1.0) << rhs.where;
  EXPECT_LE(control.worst, 1.0) << control.where;
}

// The linear CACC and ACC (docs/model.md §13) on the linear-lag plant, with a time headway, and
// with h = 0 (the algebraic law), with a disturbance on.
TEST(ReferenceRhs, CaccAndAccAgreeWithThePlainEquations) {
  for (const char* name : {"cacc", "acc"})
    for (double h : {0.5, 0.0}) {
      core::Scenario s = core::cacc_string_scenario(6);
      s.controller.family = name;
      s.parameters.set("controller.cacc.h", h);
      s.plant.disturbance.ax1 = 120.0;
      s.plant.disturbance.ay = 40.0;
      const core::PlatoonModel pm = core::build_platoon(s);
      const core::ControllerFamily& family = core::controller_family(name);
      Agreement rhs, control;
      under_each_isa([&](const char* isa) {
        Draw g{std::mt19937_64(7)};
        for (int trial = 0; trial < 1000; ++trial) {
          const std::size_t i = static_cast<std::size_t>(trial) % pm.vehicles.size();
          const core::VehicleModel& m = pm.vehicles[i];
          const double t = g.u(0.0, 100.0);
          core::StateVector x{};
          core::HeldInputs held;
          for (int a = 0; a < 2; ++a) {
            const core::ReferenceSample r = pm.reference.at(t, a);
            double* xa = x.data() + a * m.axis_stride();
            xa[0] = r.p + m.delta[a] + g.u(-3.0, 3.0);
            xa[1] = r.v + g.u(-2.0, 2.0);
            xa[2] = g.u(-2.0, 2.0);
            xa[3] = g.u(-2.0, 2.0);
            held.p_meas[a] = xa[0] + g.u(-0.05, 0.05);
            held.u[a] = g.u(-3.0, 3.0);
          }
          held.gap = g.u(5.0, 30.0);
          held.gap_rate = g.u(-2.0, 2.0);
          draw_packets(g, pm, m, t, held);

          const auto c = [&](const char* key) {
            return s.parameters.number(std::string("controller.cacc.") + key);
          };
          ref::CaccVehicle veh;
          veh.id = m.id;
          veh.plant = {m.plant.mass, s.parameters.number("plant.tau")};
          const double d_r =
              m.id > 1 ? s.vehicles[static_cast<std::size_t>(m.id - 2)].delta[0] - m.delta[0] : 0.0;
          veh.gains = {c("k_p"),
                       c("k_d"),
                       c("h"),
                       c("lane_kp"),
                       c("lane_kd"),
                       d_r,
                       std::string(name) == "cacc"};
          veh.delta[0] = m.delta[0];
          veh.delta[1] = m.delta[1];
          const ref::Packet* pred = nullptr;
          ref::Packet pred_packet;
          for (std::size_t k = 0; k < m.in.size(); ++k)
            if (m.in[k].j == m.id - 1)
              pred_packet = packet(held.neighbours[k]), pred = &pred_packet;
          if (!veh.gains.feedforward) pred = nullptr;
          const ref::CaccHeld hd{
              {held.p_meas[0], held.p_meas[1]}, held.gap, held.gap_rate, {held.u[0], held.u[1]}};
          const ref::RefSample r[2] = {sample(pm.reference, t, 0), sample(pm.reference, t, 1)};
          const double d[2] = {external_force(m, 0, t), external_force(m, 1, t)};
          double want[core::kMaxStateSize] = {}, want_u[2];
          ref::cacc_rhs(veh, hd, pred, d, x.data(), want);
          ref::cacc_control(veh, hd, pred, r, x.data(), want_u);

          core::StateVector got{};
          core::TimeTermsCache tt;
          family.rhs(m, pm.reference, held, tt, t, x.data(), got.data());
          const std::string what = std::string(isa) + " " + name + " h=" + std::to_string(h) +
                                   " AV" + std::to_string(m.id) + " rhs";
          for (int j = 0; j < m.state_size(); ++j) rhs.compare(what, j, got[j], want[j]);
          core::AxisTerms terms[2];
          family.control(m, pm.reference, held, t, x.data(), terms);
          for (int a = 0; a < 2; ++a)
            control.compare(what + " u_bar", a, terms[a].u_bar, want_u[a]);
        }
      });
      std::printf("%s h=%g rhs: worst %.3g of the bound; u_bar: worst %.3g\n", name, h, rhs.worst,
                  control.worst);
      EXPECT_LE(rhs.worst, 1.0) << name << " h=" << h << ": " << rhs.where;
      EXPECT_LE(control.worst, 1.0) << name << " h=" << h << ": " << control.where;
    }
}

// The registered plants against theirs, entry by entry, at random speeds, inputs and forces.
TEST(ReferenceRhs, PlantsAgreeWithThePlainEquations) {
  core::Scenario s;
  s.parameters.set("plant.tau", 0.37);
  core::PlantParams p;
  core::plant_model("linear-lag").configure(s, p);
  Draw g{std::mt19937_64(3)};
  Agreement agree;
  for (int trial = 0; trial < 5000; ++trial) {
    const int axis = trial % 2;
    double xa[3] = {g.u(-500.0, 500.0), g.u(-40.0, 40.0), g.u(-9.0, 9.0)};
    if (trial % 5 == 0) xa[1] = g.u(-0.3, 0.3);  // the rolling resistance's smooth sign
    const double u = g.u(-9.0, 9.0), d = g.u(-500.0, 500.0);
    double got[3], want[3];
    core::plant_model("point-mass").rhs(p, axis, xa, u, d, got);
    want[0] = xa[1];
    want[1] = ref::point_mass_acceleration(point_mass(p), axis, xa[1], u, d);
    for (int j = 0; j < 2; ++j) agree.compare("point-mass", j, got[j], want[j]);
    core::plant_model("linear-lag").rhs(p, axis, xa, u, d, got);
    ref::linear_lag_rhs({p.mass, 0.37}, xa, u, d, want);
    for (int j = 0; j < 3; ++j) agree.compare("linear-lag", j, got[j], want[j]);
  }
  std::printf("plants: worst %.3g of the bound (%s)\n", agree.worst, agree.where.c_str());
  EXPECT_LE(agree.worst, 1.0) << agree.where;
}

// The comparison can fail: a reference whose gain K2_x differs by 1e-12 relative (a few
// thousand ulp, far less than any coding mistake) is told apart from the optimised code.
TEST(ReferenceRhs, TheBoundSeesARelativeChangeOf1e12) {
  const core::Scenario s = core::linear_scenario();
  const core::PlatoonModel pm = core::build_platoon(s);
  const core::VehicleModel& m = pm.vehicles[1];
  core::HeldInputs held = core::initial_held(pm, s, 1);
  core::StateVector x = core::initial_state(pm, s, 1, held);
  x[core::paper_slot::v_hat] += 0.5;  // z2 ≠ 0, so K2 matters
  ref::PaperVehicle veh = paper_reference(s, m);
  veh.gains.K2[0] *= 1 + 1e-12;
  const std::vector<ref::Neighbour> nb = neighbours_of(m, held);
  const ref::RefSample r[2] = {sample(pm.reference, 0.0, 0), sample(pm.reference, 0.0, 1)};
  double want_u[2];
  ref::paper_control(veh, nb, r, 0.0, x.data(), want_u);
  core::AxisTerms terms[2];
  core::controller_family("paper").control(m, pm.reference, held, 0.0, x.data(), terms);
  Agreement a;
  a.compare("u_bar_x", 0, terms[0].u_bar, want_u[0]);
  EXPECT_GT(a.worst, 1.0) << a.where;
}

}  // namespace
