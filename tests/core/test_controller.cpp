#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <random>

#include "platoon/core/paper_controller.hpp"
#include "platoon/core/plant_model.hpp"
#include "platoon/core/platoon.hpp"

using namespace platoon::core;

namespace {

// A vehicle with no neighbours, pinned to a reference at rest at 0, and no learning.
VehicleModel lone_vehicle() {
  VehicleModel m = paper_vehicle(RbfNetwork::evenly_spaced(5, -12, 12, 2.5));
  m.b = 1.0;
  m.c = 1.0;
  return m;
}
ReferenceTrajectory still_reference() {
  return ReferenceTrajectory({0.0, 0.0, {}}, {0.0, 0.0, {}});
}
// A packet sent at t_s with p̂, v̂, u on (x, y).
Packet sent(double t_s, std::array<double, 2> p_hat, std::array<double, 2> v_hat,
            std::array<double, 2> u) {
  Packet pk;
  pk.t_s = t_s;
  for (int a = 0; a < 2; ++a) pk.p_hat[a] = p_hat[a], pk.v_hat[a] = v_hat[a], pk.u[a] = u[a];
  return pk;
}

}  // namespace

// With u = 0 and Ŵ = 0 the observer error e = (p − p̂, v − v̂) of a constant-speed truth obeys
// ė = A_o e, A_o = [[−L1, 1], [−L2, 0]] = [[−20, 1], [−100, 0]], a double pole at −10:
// e_p(t) = (e_p0 + (e_v0 − 10 e_p0) t) e^{−10 t}. The 1 ms hold perturbs the measurement by at
// most v T; the measurement → p̂ filter (L1 s + L2)/(s + 10)² has impulse response
// (20 − 100 t) e^{−10 t}, whose L1 norm is 1 + 2e^{−2} ≈ 1.271, so |e_p − curve| ≤ 1.271 v T.
TEST(Observer, ErrorDecaysLikeDoublePoleAtMinusTen) {
  VehicleModel m = lone_vehicle();
  paper_constants(m).gains.Gamma = 0.0;
  const auto ref = still_reference();
  HeldInputs in;
  const double v = 10.0, ep0 = 1.0, ev0 = 0.5;
  StateVector x{};
  const int s = m.axis_stride();
  x[paper_slot::p_hat] = -ep0;  // truth p(0) = 0
  x[paper_slot::v_hat] = v - ev0;
  const double T = 1e-3, h = T / 10;
  for (int k = 0; k < 1000; ++k) {
    in.p_meas[0] = v * k * T;  // exact sample of the truth, held for one period
    for (int j = 0; j < 10; ++j) {
      // RK4 on the observer slots only; the truth is analytic.
      StateVector k1, k2, k3, k4, y = x;
      const double t = k * T + j * h;
      vehicle_rhs(m, ref, in, t, x.data(), k1.data());
      for (int i = 0; i < 2 * s; ++i) y[i] = x[i] + 0.5 * h * k1[i];
      vehicle_rhs(m, ref, in, t + h / 2, y.data(), k2.data());
      for (int i = 0; i < 2 * s; ++i) y[i] = x[i] + 0.5 * h * k2[i];
      vehicle_rhs(m, ref, in, t + h / 2, y.data(), k3.data());
      for (int i = 0; i < 2 * s; ++i) y[i] = x[i] + h * k3[i];
      vehicle_rhs(m, ref, in, t + h, y.data(), k4.data());
      for (int i = paper_slot::p_hat; i <= paper_slot::v_hat; ++i)
        x[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
    const double t = (k + 1) * T;
    const double ep = v * t - x[paper_slot::p_hat];
    const double want = (ep0 + (ev0 - 10 * ep0) * t) * std::exp(-10 * t);
    ASSERT_NEAR(ep, want, (1.0 + 2.0 * std::exp(-2.0)) * v * T) << "t = " << t;
  }
}

// One neighbour and no pinning: q = δ_i + (p̂_{j|i} − δ_j), q̇ = v̂_{j|i}, with the prediction
// p̂_j + v̂_j s + ½ u_j s² (docs/model.md §5, §8).
TEST(Controller, DesiredTrajectoryFromOneNeighbour) {
  VehicleModel m = lone_vehicle();
  m.b = 0.0;
  m.in = {NeighbourLink{1, {0.0, 0.0}}};
  m.c = 1.0;
  m.delta[0] = -10.0;
  HeldInputs in;
  in.neighbours = {sent(2.0, {100.0, 0.0}, {12.0, 0.0}, {0.5, 0.0})};
  const Desired d = desired_trajectory(m, still_reference(), in, 4.0, 0);
  EXPECT_DOUBLE_EQ(d.q, -10.0 + 100.0 + 12.0 * 2.0 + 0.5 * 0.5 * 4.0);
  EXPECT_DOUBLE_EQ(d.qdot, 12.0 + 0.5 * 2.0);
}

// ū at a hand-made state: z1 = p̂ − q = 1, α = −1.5, z2 = v̂ − φ − ϕ = 2 − 0 − (−1) = 3,
// Ŵ = 0, Θ̂ = 0.5: ū = −1 − 35·3 + 8(0 − 0) + 8(−1.5 − (−1)) − 0 − 0.5 tanh(30).
TEST(Controller, IdealControlByHand) {
  VehicleModel m = lone_vehicle();
  HeldInputs in;
  StateVector x{};
  x[paper_slot::p_hat] = 1.0;
  x[paper_slot::v_hat] = 2.0;
  x[paper_slot::varphi] = -1.0;
  x[paper_slot::theta] = 0.5;
  double u[2];
  ideal_control(m, still_reference(), in, 0.0, x.data(), u);
  EXPECT_NEAR(u[0], -1.0 - 105.0 + 8.0 * (-0.5) - 0.5 * std::tanh(30.0), 1e-12);
  EXPECT_DOUBLE_EQ(u[1], 0.0);  // the y axis sits at its equilibrium
}

// u̇̂ by the Euler copy is a first-order estimate of dū/dt along the flow; shrinking h must
// converge to the same slope as a fine central difference along an RK4 flow.
TEST(Controller, ControlDerivativeMatchesFlowDerivative) {
  const Scenario s = linear_scenario();
  const PlatoonModel pm = build_platoon(s);
  HeldInputs in = initial_held(pm, s, 1);
  const StateVector x = initial_state(pm, s, 1, in);
  const VehicleModel& m = pm.vehicles[1];
  double ub[2];
  ideal_control(m, pm.reference, in, 0.0, x.data(), ub);
  in.u[0] = ub[0];
  in.u[1] = ub[1];
  double d_coarse[2], d_fine[2];
  control_derivative(m, pm.reference, in, 0.0, x.data(), ub, 1e-4, d_coarse);
  control_derivative(m, pm.reference, in, 0.0, x.data(), ub, 1e-7, d_fine);
  // Central difference along the exact controller flow with tiny Euler substeps.
  auto flow = [&](double h) {
    StateVector y = x, d;
    const int n = 1000;
    for (int k = 0; k < n; ++k) {
      vehicle_rhs(m, pm.reference, in, h * k / n, y.data(), d.data());
      for (int i = 0; i < m.state_size(); ++i) y[i] += h / n * d[i];
    }
    double u[2];
    ideal_control(m, pm.reference, in, h, y.data(), u);
    return u[0];
  };
  const double h = 1e-6;
  const double slope = (flow(h) - ub[0]) / h;
  EXPECT_NEAR(d_fine[0], slope, 1e-3 * std::fabs(slope) + 1e-6);
  EXPECT_NEAR(d_coarse[0], slope, 0.05 * std::fabs(slope) + 1e-3);
}

// Resistance: at rest only tanh(0) = 0; at 20 m/s rolling ≈ m g c_r and drag ½ρ CdA v².
TEST(Plant, ResistanceForces) {
  PlantParams p;
  EXPECT_DOUBLE_EQ(resistance(p, 0, 0.0), 0.0);
  EXPECT_NEAR(resistance(p, 0, 20.0), -(1800 * 9.81 * 0.01 + 0.5 * 1.225 * 0.68 * 400), 1e-6);
  EXPECT_DOUBLE_EQ(resistance(p, 1, 2.0), -1800.0);
  p.saturate = true;
  p.u_max[0] = 3.0;
  EXPECT_DOUBLE_EQ(saturate_input(p, 0, -7.0), -3.0);
}

// The plant's tanh(v/0.1) skips glibc where the result is ±1 (plant.hpp): the same bits as
// std::tanh on both sides of |y| = 22 and beyond, and NaN and ±inf still go to libm.
TEST(Plant, SmoothSignIsGlibcTanh) {
  const auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  for (double y = -60.0; y <= 60.0; y += 0.0078125) ASSERT_TRUE(same(smooth_sign(y), std::tanh(y)));
  for (double y : {21.999999999999996, 22.0, 1e300, 1.7976931348623157e308})
    EXPECT_TRUE(same(smooth_sign(y), std::tanh(y)) && same(smooth_sign(-y), std::tanh(-y))) << y;
  EXPECT_TRUE(std::isnan(smooth_sign(std::nan(""))));
  EXPECT_EQ(smooth_sign(HUGE_VAL), 1.0);
  EXPECT_EQ(smooth_sign(-HUGE_VAL), -1.0);
}

// q, q̇ with c_i a power of two use the reciprocal, which must give the division's bits; other
// c_i divide.
TEST(Controller, ConsensusWeightReciprocalGivesTheDivisionsBits) {
  VehicleModel m = lone_vehicle();
  m.in = {NeighbourLink{1, {-3.0, 0.5}}};
  HeldInputs in;
  in.neighbours = {sent(0.3, {101.7, 5.1}, {12.3, -0.2}, {0.07, 0.0})};
  for (double c : {1.0, 2.0, 3.0, 4.0, 0.5}) {
    m.set_consensus_weight(c);
    EXPECT_EQ(m.inv_c != 0.0, c != 3.0) << c;
    VehicleModel divide = m;
    divide.inv_c = 0.0;
    for (double t = 0.3; t < 2.0; t += 0.0137)
      for (int a = 0; a < kAxes; ++a) {
        const Desired fast = desired_trajectory(m, still_reference(), in, t, a),
                      slow = desired_trajectory(divide, still_reference(), in, t, a);
        ASSERT_EQ(std::memcmp(&fast, &slow, sizeof fast), 0) << "c = " << c << ", t = " << t;
      }
  }
}

// The cached time terms give the plain right-hand side: q, q̇ exactly (at repeated and new times
// and after the held packets change, via held_changed; without that call q would still be the
// old packet's, which is why the executor calls it at every delivery), the disturbance to
// rounding (it is rotated from an anchor time).
TEST(Controller, TimeTermsCacheMatchesTheDirectRhs) {
  const Scenario s = linear_scenario();
  const PlatoonModel pm = build_platoon(s);
  const VehicleModel& m = pm.vehicles[1];  // AV2 listens to AV1
  HeldInputs in = initial_held(pm, s, 1);
  const StateVector x = initial_state(pm, s, 1, in);
  ASSERT_FALSE(in.neighbours.empty());
  TimeTermsCache cache;
  // Largest difference of the cached RHS from the direct one, over all state slots.
  const auto diff = [&](double t) {
    StateVector direct{}, cached{};
    vehicle_rhs(m, pm.reference, in, t, x.data(), direct.data());
    cache.update(m, pm.reference, in, t);
    vehicle_rhs(m, in, cache, x.data(), cached.data());
    double d = 0;
    for (int i = 0; i < m.state_size(); ++i) d = std::fmax(d, std::fabs(direct[i] - cached[i]));
    return d;
  };
  EXPECT_EQ(diff(0.3), 0.0);  // a new anchor: direct evaluation
  EXPECT_EQ(diff(0.3), 0.0);  // served from the cache
  // Rotated disturbance: |d| ≤ 200 N, divided by m = 1900 kg into v̇, so rounding-level
  // differences are ~1e-17 m/s²; 1e-14 leaves room for a few ulp of every term.
  EXPECT_LT(diff(0.30025), 1e-14);
  EXPECT_LT(diff(0.3041), 1e-14);    // near the end of the rotation window
  EXPECT_LT(diff(0.31), 1e-14);      // beyond it: a new anchor
  EXPECT_LT(diff(0.2), 1e-14);       // backwards: a new anchor
  in.neighbours[0].p_hat[0] += 1.0;  // a new packet at the same instant
  cache.held_changed();
  EXPECT_LT(diff(0.2), 1e-14);
  in.neighbours[0].p_hat[0] += 1.0;  // ... and without telling the cache
  EXPECT_GT(diff(0.2), 1e-3);
}

// The rotation against sin() directly over a long run of small forward steps, as an integrator
// makes them, including re-anchoring; also at a frequency high enough that the window shrinks
// to microseconds.
TEST(Controller, RotatedDisturbanceMatchesDirectSines) {
  const Scenario s = linear_scenario();
  const PlatoonModel pm = build_platoon(s);
  for (double w : {0.0, 2.1, 900.0}) {
    VehicleModel m = pm.vehicles[2];
    m.plant.d.wx2 = w;
    TimeTermsCache cache;
    HeldInputs in = initial_held(pm, s, 2);
    double worst = 0;
    for (double t = 0.0; t < 60.0; t += 0.000377) {
      cache.update(m, pm.reference, in, t);
      for (int axis = 0; axis < 2; ++axis)
        worst =
            std::fmax(worst, std::fabs(cache.disturbance(axis) - disturbance(m.plant, axis, t)));
    }
    // |d| ≤ 200 N and the angles reach ~|ω|·60 rad, whose own rounding is ~|θ|·1.1e-16.
    EXPECT_LT(worst, 200.0 * (60.0 * std::fmax(w, 2.1) + 10.0) * 4e-16) << "w = " << w;
  }
}

// The paper's right-hand side inlines the point-mass plant (PaperConstants::inline_point_mass);
// through the registered plant it must give the same bits.
TEST(Controller, InlinedPointMassEqualsTheRegisteredPlant) {
  VehicleModel m = lone_vehicle();
  const auto ref = still_reference();
  HeldInputs in;
  in.p_meas[0] = 0.3;
  in.u[0] = 0.7;
  in.u[1] = -0.2;
  StateVector x{};
  for (int j = 0; j < m.state_size(); ++j) x[static_cast<std::size_t>(j)] = 0.1 * (j + 1);
  StateVector inlined{}, dispatched{};
  vehicle_rhs(m, ref, in, 1.25, x.data(), inlined.data());
  paper_constants(m).inline_point_mass = false;
  vehicle_rhs(m, ref, in, 1.25, x.data(), dispatched.data());
  EXPECT_EQ(std::memcmp(inlined.data(), dispatched.data(), sizeof inlined), 0);
}

// The fused pair (vehicle_rhs_two: two vehicles in four AVX2 lanes, or one by one) gives each
// vehicle's vehicle_rhs bits: two different vehicles of `linear` at different times and random
// states, inputs far from the centres (the recurrence's fallback), and ℓ = 3 (not fused).
TEST(Controller, PairedRhsGivesEachVehiclesBits) {
  const Scenario s = linear_scenario();
  const PlatoonModel pm = build_platoon(s);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int basis : {5, 3}) {
    VehicleModel a = pm.vehicles[1], b = pm.vehicles[3];
    paper_constants(b).gains.K1[0] = 2.5;  // the lanes carry each vehicle's own gains
    paper_constants(b).gains.Gamma = 7.0;
    if (basis != 5)
      paper_constants(a).rbf = paper_constants(b).rbf =
          RbfNetwork::evenly_spaced(basis, -12, 12, 2.5);
    const HeldInputs ha = initial_held(pm, s, 1), hb = initial_held(pm, s, 3);
    for (int trial = 0; trial < 300; ++trial) {
      StateVector xa{}, xb{};
      for (int j = 0; j < a.state_size(); ++j) {
        xa[static_cast<std::size_t>(j)] = 10.0 * u(rng);
        xb[static_cast<std::size_t>(j)] = 10.0 * u(rng);
      }
      if (trial % 7 == 0) xa[paper_slot::v_hat] = 200.0;  // |d_0| > 26: the direct formula
      const double ta = 0.37 + 0.01 * trial, tb = 0.5 + 0.013 * trial;
      StateVector one_a{}, one_b{}, two_a{}, two_b{};
      TimeTermsCache ca, cb, pa, pb;
      vehicle_rhs(a, pm.reference, ha, ca, ta, xa.data(), one_a.data());
      vehicle_rhs(b, pm.reference, hb, cb, tb, xb.data(), one_b.data());
      const VehicleModel* const m[2] = {&a, &b};
      const HeldInputs* const in[2] = {&ha, &hb};
      TimeTermsCache* const tt[2] = {&pa, &pb};
      const double t[2] = {ta, tb};
      const double* const x[2] = {xa.data(), xb.data()};
      double* const dx[2] = {two_a.data(), two_b.data()};
      vehicle_rhs_two(m, pm.reference, in, tt, t, x, dx);
      ASSERT_EQ(std::memcmp(one_a.data(), two_a.data(), sizeof one_a), 0) << basis << " " << trial;
      ASSERT_EQ(std::memcmp(one_b.data(), two_b.data(), sizeof one_b), 0) << basis << " " << trial;
    }
  }
}
