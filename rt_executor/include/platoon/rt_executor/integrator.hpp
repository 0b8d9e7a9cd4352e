#pragma once
// Integrators of one vehicle's ODE between its events (MODEL.md §11). The right-hand side is
// smooth between events; the executor calls advance() up to exactly each event time.
#include <memory>
#include <string>
#include <vector>

#include "platoon/core/platoon.hpp"
#include "platoon/rt_executor/sink.hpp"

namespace platoon::rt {

struct IntegratorStats {
  std::uint64_t steps = 0, rhs_evals = 0, reinits = 0;
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  // Advances vehicle index i from v.tick to t1 (seconds t0 → t1, t1 > t0).
  virtual void advance(std::size_t i, const core::VehicleModel& m, VehicleRuntime& v, double t0,
                       double t1) = 0;
  virtual const IntegratorStats& stats() const noexcept = 0;
};

// Classic RK4 with a fixed step ≤ h_max: a segment of length Δ takes n = ⌈Δ/h_max⌉ even steps.
std::unique_ptr<Integrator> make_rk4(const core::ReferenceTrajectory& ref, double h_max,
                                     std::size_t vehicles);

// SUNDIALS CVODE, one instance per vehicle, CVodeSetStopTime at the vehicle's next event and
// CVodeReInit after every event that changed its right-hand side (SUNDIALS cvDisc example).
std::unique_ptr<Integrator> make_cvode(const core::PlatoonModel& pm,
                                       std::vector<VehicleRuntime>& vehicles,
                                       const core::IntegratorSpec& spec, double h_max);

}  // namespace platoon::rt
