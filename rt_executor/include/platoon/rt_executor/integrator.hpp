#pragma once
// Integrators of one vehicle's ODE between its events (docs/model.md §11). The right-hand side
// is smooth between a vehicle's events and jumps at them; the executor calls advance() up to
// exactly each event time and held_changed() after every event that changed the vehicle's
// held values.
//
// Drake's IntegratorBase style (non-virtual interface): the base owns the per-segment
// invariants — the time-terms cache is invalidated when the held packets change, every
// right-hand side evaluation goes through rhs() and is counted — and an implementation supplies the
// integration of one segment (do_advance), or, for a fixed-step method, one step
// (FixedStepIntegrator: the base also owns the loop of ⌈Δ/h_max⌉ even steps). Integrators are
// registered by name (`integrator.kind`); docs/extending.md shows how to add one.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "platoon/core/platoon.hpp"
#include "platoon/core/prefetch.hpp"
#include "platoon/core/registry.hpp"
#include "platoon/rt_executor/vehicle_runtime.hpp"

namespace platoon::rt {

struct IntegratorStats {
  std::uint64_t steps = 0, rhs_evals = 0, reinits = 0;
};

class Integrator {
 public:
  Integrator(const core::PlatoonModel& pm, std::size_t vehicles)
      : ref_(pm.reference), cache_(vehicles) {}
  virtual ~Integrator() = default;
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  // Advances vehicle index i from t0 to t1 (seconds, t1 > t0; v.tick is t0) with its held
  // values. @throws std::runtime_error naming the failing solver call.
  void advance(std::size_t i, const core::VehicleModel& m, VehicleRuntime& v, double t0,
               double t1) {
    do_advance(i, m, v, t0, t1);
  }
  // Advances vehicles i and j (i ≠ j), each from its own t0 (its v.tick) to t1: the same
  // results as advance(i, …) then advance(j, …), bit for bit. The executor calls it at sample
  // instants, where every vehicle is advanced to the same time; a fixed-step method steps the
  // two in lockstep when they take the same number of steps, so that the controller family can
  // evaluate both right-hand sides together (ControllerFamily::rhs_two).
  void advance_two(std::size_t i, const core::VehicleModel& mi, VehicleRuntime& vi, double t0i,
                   std::size_t j, const core::VehicleModel& mj, VehicleRuntime& vj, double t0j,
                   double t1) {
    do_advance_two(i, mi, vi, t0i, j, mj, vj, t0j, t1);
  }
  // A packet changed vehicle i's held predictions: q and q̇ in its time-terms cache depend on
  // them and are recomputed at the next evaluation. Nothing else is needed at a segment start:
  // the cache is keyed on the exact t, and samples and triggers change only the measurement and
  // the input, which it does not hold — so the first stage of a segment reuses the last stage
  // of the one before, bit for bit (a third of the q, q̇ evaluations of a run).
  void packets_changed(std::size_t i) noexcept { cache_[i].held_changed(); }
  // The held values of vehicle i changed at its current time (a sample, a trigger, a packet):
  // its solution is not smooth there. Multistep methods restart; one-step methods need not.
  virtual void held_changed(std::size_t /*i*/) noexcept {}
  const IntegratorStats& stats() const noexcept { return stats_; }
  // Asks for vehicle i's time-terms cache ahead of its use (core/prefetch.hpp).
  void prefetch(std::size_t i) const noexcept { core::prefetch(cache_[i]); }

 protected:
  virtual void do_advance(std::size_t i, const core::VehicleModel& m, VehicleRuntime& v, double t0,
                          double t1) = 0;
  // Two vehicles to t1; by default one after the other.
  virtual void do_advance_two(std::size_t i, const core::VehicleModel& mi, VehicleRuntime& vi,
                              double t0i, std::size_t j, const core::VehicleModel& mj,
                              VehicleRuntime& vj, double t0j, double t1) {
    do_advance(i, mi, vi, t0i, t1);
    do_advance(j, mj, vj, t0j, t1);
  }
  // dx/dt of vehicle i at t from its controller family (docs/model.md §3, §6, §8, §13),
  // through its time-terms cache, so that repeated evaluations at one t (RK4's midpoint
  // stages, CVODE's corrector) share the sines and the neighbour predictions. m comes from
  // build_platoon, which always sets m.controller.
  void rhs(std::size_t i, const core::VehicleModel& m, const core::HeldInputs& held, double t,
           const double* x, double* dx) {
    m.controller->rhs(m, ref_, held, cache_[i], t, x, dx);
    ++stats_.rhs_evals;
  }
  // rhs() of vehicles i and j (at ti and tj) in one call of their family's rhs_two (both
  // vehicles of one platoon share the family).
  void rhs_two(std::size_t i, std::size_t j, const core::VehicleModel& mi,
               const core::VehicleModel& mj, const core::HeldInputs& hi, const core::HeldInputs& hj,
               double ti, double tj, const double* xi, const double* xj, double* dxi, double* dxj) {
    const core::VehicleModel* const m[2] = {&mi, &mj};
    const core::HeldInputs* const held[2] = {&hi, &hj};
    core::TimeTermsCache* const tt[2] = {&cache_[i], &cache_[j]};
    const double t[2] = {ti, tj};
    const double* const x[2] = {xi, xj};
    double* const dx[2] = {dxi, dxj};
    mi.controller->rhs_two(m, ref_, held, tt, t, x, dx);
    stats_.rhs_evals += 2;
  }
  IntegratorStats stats_;

 private:
  const core::ReferenceTrajectory& ref_;
  std::vector<core::TimeTermsCache> cache_;  // per vehicle
};

// A fixed-step method: a segment of length Δ takes n = ⌈Δ/h_max⌉ even steps of Δ/n. Derived
// supplies `void step(i, m, held, t, h, x)` (CRTP, so the step inlines into the loop).
template <class Derived>
class FixedStepIntegrator : public Integrator {
 public:
  FixedStepIntegrator(const core::PlatoonModel& pm, std::size_t vehicles, double h_max)
      : Integrator(pm, vehicles), h_max_(h_max) {}

 private:
  void do_advance(std::size_t i, const core::VehicleModel& m, VehicleRuntime& v, double t0,
                  double t1) final {
    const auto [n, h] = steps(t1 - t0);
    for (long s = 0; s < n; ++s)
      static_cast<Derived*>(this)->step(i, m, v.held, t0 + h * static_cast<double>(s), h,
                                        v.x.data());
    stats_.steps += static_cast<std::uint64_t>(n);
  }
  // In lockstep when both segments take the same number of steps (Derived::step_two), else one
  // after the other.
  void do_advance_two(std::size_t i, const core::VehicleModel& mi, VehicleRuntime& vi, double t0i,
                      std::size_t j, const core::VehicleModel& mj, VehicleRuntime& vj, double t0j,
                      double t1) final {
    const auto [ni, hi] = steps(t1 - t0i);
    const auto [nj, hj] = steps(t1 - t0j);
    if (ni != nj || mi.controller != mj.controller) {
      do_advance(i, mi, vi, t0i, t1);
      do_advance(j, mj, vj, t0j, t1);
      return;
    }
    for (long s = 0; s < ni; ++s)
      static_cast<Derived*>(this)->step_two(i, mi, vi.held, t0i + hi * static_cast<double>(s), hi,
                                            vi.x.data(), j, mj, vj.held,
                                            t0j + hj * static_cast<double>(s), hj, vj.x.data());
    stats_.steps += 2 * static_cast<std::uint64_t>(ni);
  }
  // A Derived without a fused step: the two steps one after the other.
  void step_two(std::size_t i, const core::VehicleModel& mi, const core::HeldInputs& heldi,
                double ti, double hi, double* xi, std::size_t j, const core::VehicleModel& mj,
                const core::HeldInputs& heldj, double tj, double hj, double* xj) {
    static_cast<Derived*>(this)->step(i, mi, heldi, ti, hi, xi);
    static_cast<Derived*>(this)->step(j, mj, heldj, tj, hj, xj);
  }
  // A segment's ⌈span/h_max⌉ even steps and their length. The 1e-9 keeps an exact multiple of
  // h_max from gaining a step to rounding. Most segments are shorter than h_max (a sample
  // interval split by events): one step, and the two divisions skipped give the same n and h.
  struct Steps {
    long n;
    double h;
  };
  Steps steps(double span) const noexcept {
    const long n =
        span <= h_max_ ? 1L : std::max(1L, static_cast<long>(std::ceil(span / h_max_ - 1e-9)));
    return {n, n == 1 ? span : span / static_cast<double>(n)};
  }
  double h_max_;
};

// A registered integrator: its name, a line for help and docs, and a factory.
class IntegratorType {
 public:
  virtual ~IntegratorType() = default;
  virtual std::string_view name() const noexcept = 0;
  virtual std::string_view summary() const noexcept = 0;
  // `vehicles` is never resized while the integrator lives (an implementation may wrap each
  // vehicle's x in place).
  virtual std::unique_ptr<Integrator> make(const core::PlatoonModel& pm,
                                           std::vector<VehicleRuntime>& vehicles,
                                           const core::IntegratorSpec& spec) const = 0;
};

// The registry; the built-ins (rk4, cvode) are in it from the start.
core::Registry<IntegratorType>& integrators();

// The integrator a scenario names. @throws InputError("integrator.kind", ...).
inline const IntegratorType& integrator_type(std::string_view name) {
  return integrators().get(name, "integrator.kind");
}

inline std::unique_ptr<Integrator> make_integrator(const core::PlatoonModel& pm,
                                                   std::vector<VehicleRuntime>& vehicles,
                                                   const core::IntegratorSpec& spec) {
  return integrator_type(spec.kind).make(pm, vehicles, spec);
}

// Registers an integrator defined outside rt_executor from its own file:
//   PLATOON_REGISTER_INTEGRATOR(MyIntegratorType);
#define PLATOON_REGISTER_INTEGRATOR(Type)                                            \
  static const ::platoon::rt::IntegratorType& platoon_registered_integrator_##Type = \
      ::platoon::rt::integrators().add(std::make_unique<Type>())

}  // namespace platoon::rt
