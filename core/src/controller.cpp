#include "platoon/core/controller.hpp"

#include "platoon/core/controller_family.hpp"
#include "platoon/core/plant_model.hpp"

#include <cmath>

namespace platoon::core {

namespace {
// The paper's layout (axis_size): what VehicleModel::axis_stride() is for this family, without
// its branch for hand-built models (one per call of axis_terms, ~1 % of a run).
int paper_stride(const VehicleModel& m) noexcept {
  return axis_size(m.rbf.count);
}
}  // namespace

std::string state_name(int j, int stride) {
  static const char* const names[] = {"p", "v", "p_hat", "v_hat", "phi", "varphi", "Theta_hat"};
  const int a = j / stride, k = j % stride;
  const std::string axis = a == 0 ? "x" : "y";
  if (k < slot::w) return std::string(names[k]) + "_" + axis;
  return "W_hat_" + axis + "[" + std::to_string(k - slot::w) + "]";
}

Desired desired_trajectory(const VehicleModel& m, const ReferenceTrajectory& ref,
                           const HeldInputs& in, double t, int axis) noexcept {
  double sp = 0.0, sv = 0.0;
  for (std::size_t k = 0; k < m.in.size(); ++k) {
    double p, v;
    predict_neighbour(in.neighbours[k], axis, t, p, v);
    sp += p - m.in[k].delta[axis];
    sv += v;
  }
  if (m.b != 0.0) {
    const ReferenceSample r = ref.at(t, axis);
    sp += m.b * r.p;
    sv += m.b * r.v;
  }
  return {m.delta[axis] + sp / m.c, sv / m.c};
}

AxisTerms axis_terms(const VehicleModel& m, int axis, const double* x, Desired d) noexcept {
  const double* xa = x + axis * paper_stride(m);
  const ControllerGains& g = m.gains;
  AxisTerms a;
  a.d = d;
  a.z1 = xa[slot::p_hat] - d.q;
  a.alpha = -g.K1[axis] * a.z1;
  a.z2 = xa[slot::v_hat] - xa[slot::phi] - xa[slot::varphi];
  a.nn = m.rbf.evaluate(xa[slot::v_hat], xa + slot::w, a.psi.data());
  a.tanh_z2 = std::tanh(a.z2 / g.epsilon);
  // ū = −z1 − K2 z2 + C1(q̇ − φ) + C2(α − ϕ) − Ŵᵀ Ψ(v̂) − Θ̂ tanh(z2/ε)  (docs/model.md §8)
  a.u_bar = -a.z1 - g.K2[axis] * a.z2 + g.C1 * (d.qdot - xa[slot::phi]) +
            g.C2 * (a.alpha - xa[slot::varphi]) - a.nn - xa[slot::theta] * a.tanh_z2;
  return a;
}

namespace {

// Observer (§6), command filters and adaptive laws (§8) on one axis.
void controller_rhs_axis(const VehicleModel& m, int axis, const HeldInputs& in, const double* xa,
                         const AxisTerms& a, double* dxa) noexcept {
  const ControllerGains& g = m.gains;
  const double innov = in.p_meas[axis] - xa[slot::p_hat];
  dxa[slot::p_hat] = xa[slot::v_hat] + g.L1 * innov;
  dxa[slot::v_hat] = in.u[axis] + a.nn + g.L2 * innov;
  dxa[slot::phi] = g.C1 * (a.d.qdot - xa[slot::phi]);
  dxa[slot::varphi] = g.C2 * (a.alpha - xa[slot::varphi]);
  dxa[slot::theta] = g.gamma_Theta * (a.z2 * a.tanh_z2 - g.sigma_Theta * xa[slot::theta]);
  for (int k = 0; k < m.rbf.count; ++k)
    dxa[slot::w + k] = g.Gamma * (a.psi[k] * a.z2 - g.sigma_W * xa[slot::w + k]);
}

}  // namespace

void TimeTermsCache::rotate_disturbance(const PlantParams& p, double t) noexcept {
  const DisturbanceSines d = disturbance_sines(p);
  double s[3];
  const double dt = t - t_anchor_;
  const double w_max =
      std::fmax(std::fabs(d.omega[0]), std::fmax(std::fabs(d.omega[1]), std::fabs(d.omega[2])));
  if (anchored_ && dt >= 0.0 && w_max * dt <= 0.01) {
    for (int k = 0; k < 3; ++k) {
      const double x = d.omega[k] * dt, x2 = x * x;
      const double sx = x * (1.0 - x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0)));
      const double cx = 1.0 - x2 / 2.0 * (1.0 - x2 / 12.0 * (1.0 - x2 / 30.0 * (1.0 - x2 / 56.0)));
      s[k] = anchor_sin_[k] * cx + anchor_cos_[k] * sx;
    }
  } else {
    for (int k = 0; k < 3; ++k) {
      ::sincos(d.omega[k] * t + d.phase[k], &anchor_sin_[k], &anchor_cos_[k]);
      s[k] = anchor_sin_[k];
    }
    t_anchor_ = t;
    anchored_ = true;
  }
  for (int axis = 0; axis < kAxes; ++axis) disturbance_[axis] = disturbance_from_sines(d, axis, s);
  if (!p.pulses.empty())  // a fault (docs/model.md §3)
    for (int axis = 0; axis < kAxes; ++axis) disturbance_[axis] += pulse_force(p, axis, t);
}

void TimeTermsCache::update(const VehicleModel& m, const ReferenceTrajectory& ref,
                            const HeldInputs& in, double t) noexcept {
  update_disturbance(m.plant, t);
  if (!desired_valid_ || t != t_desired_) {
    for (int axis = 0; axis < kAxes; ++axis)
      desired_[axis] = desired_trajectory(m, ref, in, t, axis);
    t_desired_ = t;
    desired_valid_ = true;
  }
}

void vehicle_rhs(const VehicleModel& m, const HeldInputs& in, const TimeTermsCache& tt,
                 const double* x, double* dx) noexcept {
  const int stride = paper_stride(m);
  // Both axes' terms first: their libm calls are independent, and issuing them back to back
  // lets the out-of-order core overlap them (same operations, same results).
  const AxisTerms a[kAxes] = {axis_terms(m, 0, x, tt.desired(0)),
                              axis_terms(m, 1, x, tt.desired(1))};
  if (m.point_mass) {  // the point-mass plant's rhs, inlined (docs/model.md §3)
    for (int axis = 0; axis < kAxes; ++axis) {
      const double* xa = x + axis * stride;
      double* dxa = dx + axis * stride;
      dxa[slot::p] = xa[slot::v];
      dxa[slot::v] =
          plant_acceleration(m.plant, axis, xa[slot::v], in.u[axis], tt.disturbance(axis));
    }
  } else {
    const PlantModel& plant = plant_of(m);
    for (int axis = 0; axis < kAxes; ++axis)
      plant.rhs(m.plant, axis, x + axis * stride, in.u[axis], tt.disturbance(axis),
                dx + axis * stride);
  }
  for (int axis = 0; axis < kAxes; ++axis)
    controller_rhs_axis(m, axis, in, x + axis * stride, a[axis], dx + axis * stride);
}

void vehicle_rhs(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
                 double t, const double* x, double* dx) noexcept {
  TimeTermsCache tt;
  tt.update(m, ref, in, t);
  vehicle_rhs(m, in, tt, x, dx);
}

void ideal_control(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
                   double t, const double* x, double u_bar[2]) noexcept {
  for (int axis = 0; axis < kAxes; ++axis)
    u_bar[axis] = axis_terms(m, axis, x, desired_trajectory(m, ref, in, t, axis)).u_bar;
}

void ideal_control(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
                   double t, const double* x, AxisTerms terms[2]) noexcept {
  for (int axis = 0; axis < kAxes; ++axis)
    terms[axis] = axis_terms(m, axis, x, desired_trajectory(m, ref, in, t, axis));
}

void control_derivative(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
                        double t, const double* x, const double u_bar[2], double h,
                        double u_dot[2]) noexcept {
  AxisTerms terms[2];
  ideal_control(m, ref, in, t, x, terms);
  terms[0].u_bar = u_bar[0];
  terms[1].u_bar = u_bar[1];
  control_derivative(m, ref, in, t, x, terms, h, u_dot);
}

void control_derivative(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
                        double t, const double* x, const AxisTerms terms[2], double h,
                        double u_dot[2]) noexcept {
  // One explicit Euler step of the controller state only (the controller never reads the
  // truth); the held measurement stays, the reference and predictions move to t + h.
  StateVector y;
  const int stride = paper_stride(m);
  for (int axis = 0; axis < kAxes; ++axis) {
    const double* xa = x + axis * stride;
    double* ya = y.data() + axis * stride;
    double d[axis_size(kMaxBasis)];
    controller_rhs_axis(m, axis, in, xa, terms[axis], d);
    ya[slot::p] = xa[slot::p];
    ya[slot::v] = xa[slot::v];
    for (int s = slot::p_hat; s < stride; ++s) ya[s] = xa[s] + h * d[s];
  }
  for (int axis = 0; axis < kAxes; ++axis) {
    const double ub =
        axis_terms(m, axis, y.data(), desired_trajectory(m, ref, in, t + h, axis)).u_bar;
    u_dot[axis] = (ub - terms[axis].u_bar) / h;
  }
}

}  // namespace platoon::core
