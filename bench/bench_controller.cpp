// Per-trigger computation of one vehicle: ū, u̇̂ (Euler copy), the next-trigger rule; and the
// observer + controller right-hand side alone.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "platoon/core/platoon.hpp"

using namespace platoon;

namespace {

struct OneVehicle {
  core::Scenario s = core::linear_scenario();
  core::PlatoonModel pm = core::build_platoon(s);
  core::HeldInputs held = core::initial_held(pm, s, 1);
  core::StateVector x = core::initial_state(pm, s, 1, held);
  const core::VehicleModel& m() const { return pm.vehicles[1]; }
};

// ū + u̇̂ + rule, as the executor's trigger handler does (without the broadcast).
inline double trigger_compute(OneVehicle& v, double t, core::TriggerPolicy policy) {
  double ub[2], ud[2] = {0, 0};
  core::ideal_control(v.m(), v.pm.reference, v.held, t, v.x.data(), ub);
  v.held.u[0] = ub[0];
  v.held.u[1] = ub[1];
  if (policy == core::TriggerPolicy::self || policy == core::TriggerPolicy::self_guard) {
    core::control_derivative(v.m(), v.pm.reference, v.held, t, v.x.data(), ub, 1e-4, ud);
    return core::self_trigger_interval(v.pm.trigger, v.held.u, ud).interval;
  }
  if (policy == core::TriggerPolicy::event)
    return core::hold_error_reached(v.pm.trigger, v.held.u, ub) ? 1.0 : 0.0;
  return v.pm.trigger.T_p;
}

void BM_TriggerComputation(benchmark::State& state) {
  const auto policy = static_cast<core::TriggerPolicy>(state.range(0));
  OneVehicle v;
  double t = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(trigger_compute(v, t, policy));
    t += 1e-6;  // keep the compiler from hoisting: a new instant each call
  }
  state.SetLabel(std::string(core::to_string(policy)));
}
BENCHMARK(BM_TriggerComputation)->DenseRange(0, 3)->Unit(benchmark::kNanosecond);

// Latency distribution over 10^6 individually timed calls (steady_clock; its own ~20 ns cost is
// included in every sample, so p50 here is an upper bound of BM_TriggerComputation's mean).
void BM_TriggerLatencyDistribution(benchmark::State& state) {
  OneVehicle v;
  std::vector<double> ns(1000000);
  for (auto _ : state) {
    double t = 0;
    for (double& d : ns) {
      const auto a = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(trigger_compute(v, t, core::TriggerPolicy::self));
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
