// Whole runs: the paper's `linear` scenario with each integrator, and scaling to 10,000
// vehicles (1 simulated second each, no trajectory recorded).
#include <benchmark/benchmark.h>

#include <fmt/format.h>

#include "alloc_counter.hpp"
#include "platoon/core/controller_family.hpp"
#include "platoon/io/report.hpp"
#include "platoon/io/scenario_io.hpp"
#include "platoon/rt_executor/executor.hpp"
#include "platoon/rt_executor/metrics.hpp"

using namespace platoon;

namespace {

void BM_LinearScenario(benchmark::State& state) {
  core::Scenario s = core::linear_scenario();
  s.integrator.kind = state.range(0) == 0 ? "rk4" : "cvode";
  double triggers = 0, wall = 0;
  for (auto _ : state) {
    rt::Executor ex(s);
    rt::Sink none;
    const rt::RunResult r = ex.run(none);
    for (auto n : r.triggers) triggers += static_cast<double>(n);
    wall += r.wall_seconds;
  }
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(s.duration * static_cast<double>(state.iterations()) / wall);
  state.counters["triggers_per_s"] = benchmark::Counter(triggers / wall);
  state.SetLabel(state.range(0) == 0 ? "rk4" : "cvode");
}
BENCHMARK(BM_LinearScenario)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// `linear`/rk4 as `platoon run` computes it and `platoon.run(s, record=False)` returns it
// (docs/python.md): the metrics sink and summary.json, no files. The Python module's overhead is
// measured against this (scripts/bench_python.py).
void BM_LinearRunWithSummary(benchmark::State& state) {
  const core::Scenario s = core::linear_scenario();
  for (auto _ : state) {
    rt::Executor ex(s);
    rt::MetricsSink metrics;
    const rt::RunResult r = ex.run(metrics);
    benchmark::DoNotOptimize(
        io::summary_json(s, io::to_yaml_string(s), r, metrics.metrics()).size());
  }
}
BENCHMARK(BM_LinearRunWithSummary)->Unit(benchmark::kMillisecond)->UseRealTime();

// Whole runs of every registered controller family on its example scenario (`cacc-string` as
// `cacc-string-100`, 100 vehicles for 100 s: the 2-second target), with the cost per
// vehicle-sample; rk4, nothing recorded.
void BM_FamilyRun(benchmark::State& state, const core::ControllerFamily* family) {
  std::string name(family->example_scenario());
  if (name == "cacc-string") name = "cacc-string-100";
  core::Scenario s = core::builtin_scenario(name);
  s.controller.family = std::string(family->name());
  for (auto _ : state) {
    rt::Executor ex(s);
    rt::Sink none;
    benchmark::DoNotOptimize(ex.run(none).fingerprint);
  }
  const double vehicle_samples =
      static_cast<double>(s.vehicles.size()) * s.duration / s.measurement.T;
  state.counters["ns_per_vehicle_sample"] =
      benchmark::Counter(vehicle_samples * 1e-9, benchmark::Counter::kIsIterationInvariantRate |
                                                     benchmark::Counter::kInvert);
  state.SetLabel(s.name + ", " + std::to_string(s.vehicles.size()) + " vehicles, " +
                 fmt::format("{:g}", s.duration) + " s");
}
const bool kFamiliesRegistered = [] {
  for (const core::ControllerFamily* f : core::controller_families().all())
    benchmark::RegisterBenchmark(("BM_FamilyRun/" + std::string(f->name())).c_str(), BM_FamilyRun,
                                 f)
        ->Unit(benchmark::kMillisecond)
        ->MeasureProcessCPUTime()
        ->UseRealTime();
  return true;
}();

// The cost of a CVODE reinitialisation (issue 15 item 7): one vehicle of `linear` advanced in
// 1 ms segments, with (restart = 1) and without (0) CVODE being restarted before each segment,
// as the executor restarts it after every event that changes the vehicle's held values. The
// difference of the two per segment is the cost of a restart; a run's CVODE cost is then about
// reinits × that + rhs_evals × the cost of one right-hand side (BM_VehicleRhs), both reported
// in summary.json's integrator counts.
void BM_CvodeSegment(benchmark::State& state) {
  core::Scenario s = core::linear_scenario();
  s.integrator.kind = "cvode";
  const core::PlatoonModel pm = core::build_platoon(s);
  std::vector<rt::VehicleRuntime> vehicles(pm.vehicles.size());
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    vehicles[i].held = core::initial_held(pm, s, static_cast<int>(i));
    vehicles[i].x = core::initial_state(pm, s, static_cast<int>(i), vehicles[i].held);
  }
  auto integrator = rt::make_integrator(pm, vehicles, s.integrator);
  const bool restart = state.range(0) != 0;
  rt::VehicleRuntime& v = vehicles[0];
  double t = 0;
  for (auto _ : state) {
    if (restart) integrator->held_changed(0);
    integrator->advance(0, pm.vehicles[0], v, t, t + 1e-3);
    t += 1e-3;
    v.tick += 1000000;
  }
  const rt::IntegratorStats& st = integrator->stats();
  const double n = static_cast<double>(state.iterations());
  state.counters["rhs_per_segment"] = benchmark::Counter(static_cast<double>(st.rhs_evals) / n);
  state.counters["reinits_per_segment"] = benchmark::Counter(static_cast<double>(st.reinits) / n);
  state.SetLabel(restart ? "restart before every segment" : "continuing");
}
BENCHMARK(BM_CvodeSegment)->Arg(0)->Arg(1)->ArgName("restart");

// N vehicles in formation 10 m apart behind the paper's reference, small initial errors.
core::Scenario platoon_of(int n, bool random) {
  core::Scenario s = core::linear_scenario();
  s.name = (random ? "random-" : "chain-") + std::to_string(n);
  s.duration = 1.0;
  s.metrics.t_settle = 0.5;
  s.vehicles.clear();
  for (int i = 0; i < n; ++i) {
    core::VehicleSpec v;
    v.mass = v.mass_actuator = 1800.0 + 10.0 * (i % 7);
    v.delta = {-10.0 * i, 0.0};
    v.p0 = {50.0 + v.delta[0] + 0.3, 5.4};
    v.v0 = {12.0, 0.0};
    v.p_hat0 = {v.p0[0] - 0.2, 5.45};
    v.v_hat0 = {11.9, 0.0};
    s.vehicles.push_back(v);
  }
  if (random)
    s.topology = {
        core::TopologyKind::random, {}, {std::min(0.2, 2.0 / n), std::min(0.2, 1.0 / n), 7}};
  return s;
}

// Counts heap allocations between the sample instant t = 0.5 s and the last sample instant:
// the steady state, without set-up or the end-of-run bookkeeping.
struct SteadyAllocs final : rt::Sink {
  std::uint64_t at_half = 0, at_last = 0;
  bool marked = false;
  bool wants_samples() const override { return true; }
  void on_sample(const rt::RunView& v) override {
    const std::uint64_t now = bench::alloc_stats().allocations;
    if (!marked && v.t >= 0.5) {
      at_half = now;
      marked = true;
    }
    at_last = now;
  }
};

void BM_Scaling(benchmark::State& state) {
  const bool random = state.range(0) == 1;
  const int n = static_cast<int>(state.range(1));
  const core::Scenario s = platoon_of(n, random);
  double bytes = 0, steady_allocs = 0, events = 0;
  for (auto _ : state) {
    bench::reset_peak();
    const std::int64_t before = bench::alloc_stats().live_bytes;
    rt::Executor ex(s);
    SteadyAllocs sink;
    const rt::RunResult r = ex.run(sink);
    bytes = static_cast<double>(bench::alloc_stats().peak_bytes - before);
    steady_allocs = static_cast<double>(sink.at_last - sink.at_half);
    events = static_cast<double>(r.events);
  }
  const double vehicle_samples = static_cast<double>(n) * s.duration / s.measurement.T;
  state.counters["ns_per_vehicle_sample"] =
      benchmark::Counter(vehicle_samples * 1e-9, benchmark::Counter::kIsIterationInvariantRate |
                                                     benchmark::Counter::kInvert);
  state.counters["bytes_per_vehicle"] = bytes / n;
  state.counters["steady_allocs"] = steady_allocs;
  state.counters["events"] = events;
  state.SetComplexityN(n);
  state.SetLabel(random ? "random" : "chain");
}
BENCHMARK(BM_Scaling)
    ->ArgsProduct({{0}, {4, 16, 64, 256, 1024, 4096, 10000}})
    ->ArgNames({"random", "N"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Complexity(benchmark::oN);
BENCHMARK(BM_Scaling)
    ->ArgsProduct({{1}, {4, 16, 64, 256, 1024, 4096, 10000}})
    ->ArgNames({"random", "N"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Complexity(benchmark::oN);

}  // namespace
