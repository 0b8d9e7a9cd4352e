// Per-trigger computation of one vehicle: ū, u̇̂ (Euler copy), the next-trigger rule; and the
// observer + controller right-hand side alone.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "platoon/core/platoon.hpp"
#include "platoon/core/trigger_policy.hpp"

using namespace platoon;

namespace {

struct OneVehicle {
  core::Scenario s = core::linear_scenario();
  core::PlatoonModel pm = core::build_platoon(s);
  core::HeldInputs held = core::initial_held(pm, s, 1);
  core::StateVector x = core::initial_state(pm, s, 1, held);
  const core::VehicleModel& m() const { return pm.vehicles[1]; }
};

// What the executor's trigger handler computes for a policy (without the broadcast): ū, u̇̂ by
// the Euler copy when the policy needs it (a flag read once, as the executor does), and its
// next-trigger rule.
inline double trigger_compute(OneVehicle& v, double t, const core::TriggerPolicy& policy,
                              bool needs_udot) {
  double ub[2], ud[2] = {NAN, NAN};
  core::ideal_control(v.m(), v.pm.reference, v.held, t, v.x.data(), ub);
  v.held.u[0] = ub[0];
  v.held.u[1] = ub[1];
  if (needs_udot)
    core::control_derivative(v.m(), v.pm.reference, v.held, t, v.x.data(), ub, 1e-4, ud);
  const core::NextTrigger n = policy.next_trigger({v.pm.trigger, t, v.pm.T, v.held.u, ud});
  return n.scheduled() ? n.interval : 0.0;
}

void BM_TriggerComputation(benchmark::State& state, const core::TriggerPolicy* policy) {
  OneVehicle v;
  const bool needs_udot = policy->needs_control_derivative();
  double t = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(trigger_compute(v, t, *policy, needs_udot));
    t += 1e-6;  // keep the compiler from hoisting: a new instant each call
  }
  state.SetLabel(std::string(policy->name()));
}

// A policy's check at one sample instant (event, self+guard): ū and the check, what the
// executor's check handler computes per vehicle and sample.
void BM_SampleCheck(benchmark::State& state, const core::TriggerPolicy* policy) {
  OneVehicle v;
  double ub[2];
  core::ideal_control(v.m(), v.pm.reference, v.held, 0.0, v.x.data(), ub);
  v.held.u[0] = ub[0];
  v.held.u[1] = ub[1];
  double t = 0;
  for (auto _ : state) {
    core::ideal_control(v.m(), v.pm.reference, v.held, t, v.x.data(), ub);
    benchmark::DoNotOptimize(policy->check(v.pm.trigger, v.held.u, ub));
    t += 1e-6;
  }
  state.SetLabel(std::string(policy->name()));
}

// One benchmark per registered policy (and one check benchmark per policy that checks): a
// policy added to the registry is benchmarked with no bench code of its own.
const bool kPoliciesRegistered = [] {
  for (const core::TriggerPolicy* p : core::trigger_policies().all()) {
    benchmark::RegisterBenchmark(("BM_TriggerComputation/" + std::string(p->name())).c_str(),
                                 BM_TriggerComputation, p)
        ->Unit(benchmark::kNanosecond);
    if (p->checks_at_samples())
      benchmark::RegisterBenchmark(("BM_SampleCheck/" + std::string(p->name())).c_str(),
                                   BM_SampleCheck, p)
          ->Unit(benchmark::kNanosecond);
  }
  return true;
}();

// Latency distribution over 10^6 individually timed calls (steady_clock; its own ~20 ns cost is
// included in every sample, so p50 here is an upper bound of BM_TriggerComputation's mean).
void BM_TriggerLatencyDistribution(benchmark::State& state) {
  OneVehicle v;
  const core::TriggerPolicy& self = core::trigger_policy("self");
  std::vector<double> ns(1000000);
  for (auto _ : state) {
    double t = 0;
    for (double& d : ns) {
      const auto a = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(trigger_compute(v, t, self, true));
      const auto b = std::chrono::steady_clock::now();
      d = std::chrono::duration<double, std::nano>(b - a).count();
      t += 1e-6;
    }
  }
  std::sort(ns.begin(), ns.end());
  state.counters["p50_ns"] = ns[ns.size() / 2];
  state.counters["p99_ns"] = ns[ns.size() * 99 / 100];
  state.counters["max_ns"] = ns.back();
}
BENCHMARK(BM_TriggerLatencyDistribution)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_VehicleRhs(benchmark::State& state) {
  OneVehicle v;
  core::StateVector dx;
  double t = 0;
  for (auto _ : state) {
    core::vehicle_rhs(v.m(), v.pm.reference, v.held, t, v.x.data(), dx.data());
    benchmark::DoNotOptimize(dx);
    t += 1e-6;
  }
}
BENCHMARK(BM_VehicleRhs);

}  // namespace
