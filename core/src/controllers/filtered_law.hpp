#pragma once
// What the families with one filter state after the plant's entries share (cacc, acc, lti):
// x(0) and the self-trigger's u̇̂ by an Euler difference (docs/model.md §9, §13, §14).
#include "platoon/core/controller_family.hpp"
#include "platoon/core/platoon.hpp"

namespace platoon::core {

// The plant's entries of each axis block from the vehicle's p0, v0, then the filter state 0
// (the last entry of the block): a start at constant speed is at rest in the filter.
inline void initial_plant_and_filter(const PlatoonModel& pm, const Scenario& s, int index,
                                     double* x) {
  const VehicleModel& m = pm.vehicles[static_cast<std::size_t>(index)];
  const VehicleSpec& vs = s.vehicles[static_cast<std::size_t>(index)];
  const int stride = m.axis_stride();
  for (int a = 0; a < kAxes; ++a) {
    plant_of(m).initial_state(vs.p0[a], vs.v0[a], x + a * stride);
    x[a * stride + stride - 1] = 0.0;
  }
}

// u̇̂ as the difference of ū along one explicit Euler step of the whole vehicle state (the law
// reads the own speed and acceleration), the held values fixed; terms: ū at (t, x).
inline void euler_control_derivative(const ControllerFamily& f, const VehicleModel& m,
                                     const ReferenceTrajectory& ref, const HeldInputs& in, double t,
                                     const double* x, const AxisTerms terms[2], double h,
                                     double u_dot[2]) noexcept {
  StateVector dx, y;
  TimeTermsCache tt;
  f.rhs(m, ref, in, tt, t, x, dx.data());
  const int n = m.state_size();
  for (int j = 0; j < n; ++j) y[j] = x[j] + h * dx[j];
  AxisTerms next[2];
  f.control(m, ref, in, t + h, y.data(), next);
  for (int a = 0; a < kAxes; ++a) u_dot[a] = (next[a].u_bar - terms[a].u_bar) / h;
}

}  // namespace platoon::core
