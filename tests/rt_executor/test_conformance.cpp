// Registry-driven conformance suites: every registered controller family, plant and integrator
// passes the same tests, so one registered later (a built-in, or a user's linked into this
// binary) is tested by being registered (Drake's generic integrator tests, manif's typed
// suites). What each interface promises (core/controller_family.hpp, core/plant_model.hpp,
// rt_executor/integrator.hpp) is checked here; what a family's law computes is checked
// against the plain equations in tests/core/test_reference_rhs.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "platoon/core/controller_family.hpp"
#include "platoon/core/plant_model.hpp"
#include "platoon/core/platoon.hpp"
#include "platoon/rt_executor/executor.hpp"
#include "platoon/rt_executor/integrator.hpp"

using namespace platoon;

namespace {

// The family's example scenario (ControllerFamily::example_scenario), short.
core::Scenario example_of(const core::ControllerFamily& f) {
  core::Scenario s = core::builtin_scenario(std::string(f.example_scenario()));
  s.controller.family = std::string(f.name());
  s.duration = 2.0;
  s.metrics.t_settle = 1.0;
  return s;
}

// Entries of order 1–10 around the initial state (x0 + U(−1, 1)·(1 + |x0|)).
core::StateVector perturbed(const core::StateVector& x0, int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  core::StateVector x = x0;
  for (int j = 0; j < n; ++j) x[j] += u(rng) * (1.0 + 0.01 * std::fabs(x0[j]));
  return x;
}

std::string text(std::string_view v) {
  return std::string(v);
}

}  // namespace

// A family's layout fits the state, every entry has a name of its own, its estimate slots are
// inside the block, and its initial state, right-hand side and control are finite.
TEST(Conformance, EveryFamilyLaysOutAndNamesItsState) {
  for (const core::ControllerFamily* f : core::controller_families().all()) {
    const core::Scenario s = example_of(*f);
    const core::PlatoonModel pm = core::build_platoon(s);
    for (std::size_t i = 0; i < pm.vehicles.size(); ++i) {
      const core::VehicleModel& m = pm.vehicles[i];
      const std::string what = text(f->name()) + " AV" + std::to_string(m.id);
      ASSERT_EQ(m.controller, f) << what;
      ASSERT_GE(m.axis_stride(), core::plant_of(m).size()) << what;
      ASSERT_LE(m.axis_stride(), core::kMaxAxisStride) << what;
      for (int which : {0, 1}) {
        EXPECT_GE(f->estimate_slot(which), 0) << what;
        EXPECT_LT(f->estimate_slot(which), m.axis_stride()) << what;
      }
      std::set<std::string> names;
      for (int j = 0; j < m.state_size(); ++j) {
        const std::string n = core::state_name(m, j);
        EXPECT_FALSE(n.empty()) << what << " entry " << j;
        EXPECT_EQ(n.find("plant_state"), std::string::npos) << what << ": a plant left " << n;
        names.insert(n);
      }
      EXPECT_EQ(names.size(), static_cast<std::size_t>(m.state_size())) << what;
      const core::HeldInputs held = core::initial_held(pm, s, static_cast<int>(i));
      const core::StateVector x = core::initial_state(pm, s, static_cast<int>(i), held);
      core::StateVector dx{};
      core::TimeTermsCache tt;
      f->rhs(m, pm.reference, held, tt, 0.0, x.data(), dx.data());
      core::AxisTerms terms[2];
      f->control(m, pm.reference, held, 0.0, x.data(), terms);
      for (int j = 0; j < m.state_size(); ++j) {
        EXPECT_TRUE(std::isfinite(x[j])) << what << " x0 " << core::state_name(m, j);
        EXPECT_TRUE(std::isfinite(dx[j])) << what << " dx " << core::state_name(m, j);
      }
      for (int a = 0; a < 2; ++a) EXPECT_TRUE(std::isfinite(terms[a].u_bar)) << what;
    }
  }
}

// rhs_two (the integrators' lockstep pairs) must give each vehicle rhs()'s bits, whether a
// family fuses the pair or takes the default: two vehicles at two instants, random states.
TEST(Conformance, EveryFamilysPairedRhsGivesEachVehiclesBits) {
  for (const core::ControllerFamily* f : core::controller_families().all()) {
    const core::Scenario s = example_of(*f);
    const core::PlatoonModel pm = core::build_platoon(s);
    ASSERT_GE(pm.vehicles.size(), 3u);
    const std::size_t ia = 1, ib = 2;
    const core::VehicleModel &a = pm.vehicles[ia], &b = pm.vehicles[ib];
    const core::HeldInputs ha = core::initial_held(pm, s, 1), hb = core::initial_held(pm, s, 2);
    const core::StateVector xa0 = core::initial_state(pm, s, 1, ha),
                            xb0 = core::initial_state(pm, s, 2, hb);
    std::mt19937_64 rng(17);
    for (int trial = 0; trial < 200; ++trial) {
      const core::StateVector xa = perturbed(xa0, a.state_size(), rng),
                              xb = perturbed(xb0, b.state_size(), rng);
      const double ta = 0.01 * trial, tb = 0.013 * trial + 0.002;
      core::StateVector one_a{}, one_b{}, two_a{}, two_b{};
      core::TimeTermsCache ca, cb, pa, pb;
      f->rhs(a, pm.reference, ha, ca, ta, xa.data(), one_a.data());
      f->rhs(b, pm.reference, hb, cb, tb, xb.data(), one_b.data());
      const core::VehicleModel* const m[2] = {&a, &b};
      const core::HeldInputs* const in[2] = {&ha, &hb};
      core::TimeTermsCache* const tt[2] = {&pa, &pb};
      const double t[2] = {ta, tb};
      const double* const x[2] = {xa.data(), xb.data()};
      double* const dx[2] = {two_a.data(), two_b.data()};
      f->rhs_two(m, pm.reference, in, tt, t, x, dx);
      ASSERT_EQ(std::memcmp(one_a.data(), two_a.data(), sizeof one_a), 0) << f->name() << trial;
      ASSERT_EQ(std::memcmp(one_b.data(), two_b.data(), sizeof one_b), 0) << f->name() << trial;
    }
  }
}

// A plant owns position then velocity (sinks, metrics and claims read them for every plant):
// ṗ = v exactly, x(0) starts at (p0, v0), and its entries have distinct names.
TEST(Conformance, EveryPlantKeepsPositionAndVelocityFirst) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  const core::Scenario s;  // the declared defaults
  for (const core::PlantModel* plant : core::plant_models().all()) {
    core::PlantParams p;
    plant->configure(s, p);
    const int n = plant->size();
    ASSERT_GE(n, 2) << plant->name();
    ASSERT_LE(n, core::kMaxAxisStride) << plant->name();
    std::set<std::string> names;
    for (int k = 0; k < n; ++k) names.insert(std::string(plant->entry_name(k)));
    EXPECT_EQ(names.size(), static_cast<std::size_t>(n)) << plant->name();
    EXPECT_EQ(plant->entry_name(0), "p");
    EXPECT_EQ(plant->entry_name(1), "v");
    if (plant->acceleration_slot() >= 0) {
      EXPECT_LT(plant->acceleration_slot(), n);
    }
    for (int trial = 0; trial < 100; ++trial) {
      double xa[core::kMaxAxisStride], dxa[core::kMaxAxisStride];
      for (int k = 0; k < n; ++k) xa[k] = u(rng);
      plant->rhs(p, trial % 2, xa, u(rng), 100.0 * u(rng), dxa);
      EXPECT_EQ(dxa[0], xa[1]) << plant->name();
      for (int k = 0; k < n; ++k) EXPECT_TRUE(std::isfinite(dxa[k])) << plant->name() << k;
    }
    double x0[core::kMaxAxisStride];
    plant->initial_state(3.5, -1.25, x0);
    EXPECT_EQ(x0[0], 3.5) << plant->name();
    EXPECT_EQ(x0[1], -1.25) << plant->name();
  }
}

// advance_two (a pair at a sample instant) gives the bits of two advances, for every
// integrator and every family's layout: equal and unequal step counts, unequal starts.
TEST(Conformance, EveryIntegratorAdvancesPairsAsSingles) {
  for (const rt::IntegratorType* type : rt::integrators().all())
    for (const core::ControllerFamily* f : core::controller_families().all()) {
      core::Scenario s = example_of(*f);
      s.integrator.kind = std::string(type->name());
      const core::PlatoonModel pm = core::build_platoon(s);
      std::vector<rt::VehicleRuntime> one(pm.vehicles.size());
      for (std::size_t i = 0; i < one.size(); ++i) {
        one[i].held = core::initial_held(pm, s, static_cast<int>(i));
        one[i].x = core::initial_state(pm, s, static_cast<int>(i), one[i].held);
      }
      std::vector<rt::VehicleRuntime> two = one;
      auto a = rt::make_integrator(pm, one, s.integrator),
           b = rt::make_integrator(pm, two, s.integrator);
      const double segments[][3] = {
          {0.0, 0.0003, 0.001}, {0.001, 0.0012, 0.0035}, {0.0035, 0.0021, 0.004}};
      double t0[2] = {0.0, 0.0};
      const std::size_t vi[2] = {1, 2};
      const std::string what = text(type->name()) + " / " + text(f->name());
      for (const auto& seg : segments) {
        for (int v = 0; v < 2; ++v) {
          const std::size_t i = vi[v];
          if (seg[v] > t0[v]) {
            a->advance(i, pm.vehicles[i], one[i], t0[v], seg[v]);
            b->advance(i, pm.vehicles[i], two[i], t0[v], seg[v]);
          }
          t0[v] = seg[v];
        }
        a->advance(vi[0], pm.vehicles[vi[0]], one[vi[0]], seg[0], seg[2]);
        a->advance(vi[1], pm.vehicles[vi[1]], one[vi[1]], seg[1], seg[2]);
        b->advance_two(vi[0], pm.vehicles[vi[0]], two[vi[0]], seg[0], vi[1], pm.vehicles[vi[1]],
                       two[vi[1]], seg[1], seg[2]);
        t0[0] = t0[1] = seg[2];
        for (std::size_t i : vi)
          ASSERT_EQ(std::memcmp(one[i].x.data(), two[i].x.data(), sizeof one[i].x), 0)
              << what << ", vehicle " << i << ", t1 = " << seg[2];
      }
      EXPECT_EQ(a->stats().rhs_evals, b->stats().rhs_evals) << what;
    }
}

// Every integrator solves the same ODE: on every family's example under `periodic`, the
// positions after 2 s agree with rk4's to 1e-4 m (rk4's error at h = 1 ms is far below that;
// an adaptive method at its default tolerances too).
TEST(Conformance, EveryIntegratorAgreesWithRk4) {
  struct Last final : rt::Sink {
    std::vector<double> p;
    bool wants_samples() const override { return true; }
    void on_sample(const rt::RunView& v) override {
      p.clear();
      for (std::size_t i = 0; i < v.vehicles.size(); ++i)
        for (int a = 0; a < 2; ++a) p.push_back(v.state(i, a, core::slot::p));
    }
  };
  for (const core::ControllerFamily* f : core::controller_families().all()) {
    core::Scenario s = example_of(*f);
    s.trigger.policy = "periodic";
    Last reference;
    rt::Executor(s).run(reference);
    for (const rt::IntegratorType* type : rt::integrators().all()) {
      s.integrator.kind = std::string(type->name());
      Last got;
      rt::Executor(s).run(got);
      ASSERT_EQ(got.p.size(), reference.p.size());
      for (std::size_t k = 0; k < got.p.size(); ++k)
        EXPECT_NEAR(got.p[k], reference.p[k], 1e-4) << type->name() << " / " << f->name() << k;
    }
  }
}
