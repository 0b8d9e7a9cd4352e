#pragma once
// The paper's family (`controller.family: paper`): the per-vehicle observer (docs/model.md §6),
// backstepping controller with command filters and adaptive laws (docs/model.md §8), as pure
// functions of a const VehicleModel, the vehicle's held values (HeldInputs) and its continuous
// state x. Nothing here allocates. The family itself is core/src/controllers/paper.cpp; its
// laws are core/src/controllers/paper_law.cpp.
//
// State layout per axis a (offset a·stride): the point-mass plant's truth (p, v), the observer
// (p̂, v̂), the command filters (φ, ϕ), Θ̂ and the weights Ŵ[0..ℓ). Truth and controller share
// one vector because the executor advances them together between events; the controller
// functions never read the truth entries.
#include <string>

#include "platoon/core/rbf.hpp"
#include "platoon/core/reference.hpp"
#include "platoon/core/time_terms.hpp"
#include "platoon/core/vehicle.hpp"

namespace platoon::core {

namespace paper_slot {
using slot::p;
using slot::v;
inline constexpr int p_hat = 2, v_hat = 3, phi = 4, varphi = 5, theta = 6, w = 7;
}  // namespace paper_slot
constexpr int axis_size(int basis) {
  return paper_slot::w + basis;
}
static_assert(axis_size(kMaxBasis) <= kMaxAxisStride, "the largest network fits a state block");
// ℓ = 5, the paper's network and every built-in scenario's: the layout the hot paths compile for
// (12 entries per axis block, 24 in all).
inline constexpr int kPaperBasis = 5, kPaperStride = axis_size(kPaperBasis),
                     kPaperStateSize = kAxes * kPaperStride;

struct ControllerGains {
  double K1[2] = {1.5, 1.0};
  double K2[2] = {35.0, 5.0};
  double C1 = 8.0, C2 = 8.0;                    // command-filter bandwidths
  double L1 = 20.0, L2 = 100.0;                 // observer gains (double pole at −10)
  double Gamma = 5.0, sigma_W = 0.05;           // Ŵ̇ = Γ(Ψ z2 − σ_W Ŵ)
  double gamma_Theta = 1.0, sigma_Theta = 0.1;  // Θ̂̇ = γ_Θ(z2 tanh(z2/ε) − σ_Θ Θ̂)
  double epsilon = 0.1;
};

// The paper family's per-vehicle constants (VehicleModel::constants).
struct PaperConstants {
  ControllerGains gains;
  RbfNetwork rbf;
  // The plant is the built-in point-mass: the right-hand side inlines its two lines instead of
  // two virtual calls per evaluation (~6 % of a `linear` run).
  bool inline_point_mass = true;
};
inline const PaperConstants& paper_constants(const VehicleModel& m) noexcept {
  return m.constants.get<PaperConstants>();
}
inline PaperConstants& paper_constants(VehicleModel& m) noexcept {
  return m.constants.get<PaperConstants>();
}

// A vehicle of the paper's family on the point-mass plant with the network `rbf` and `gains`,
// not pinned, with no neighbours (tests and benchmarks that build a model by hand; build_platoon
// does the same from a scenario).
VehicleModel paper_vehicle(const RbfNetwork& rbf, const ControllerGains& gains = {});

// Ψ, α, Ŵᵀ Ψ and tanh(z2/ε) of one axis, which ideal_control leaves in AxisTerms::scratch for
// control_derivative (vehicle.hpp).
namespace paper_terms {
inline constexpr int alpha = 0, nn = 1, tanh_z2 = 2, psi = 3;
}
static_assert(paper_terms::psi + kMaxBasis <= kTermScratch, "Ψ fits the terms' scratch");

// Both axes' terms at x with the desired trajectories d (computed in two lanes, core/simd.hpp).
void axis_terms(const VehicleModel& m, const double* x, const Desired d[2],
                AxisTerms out[2]) noexcept;

// dx/dt of the whole vehicle state (truth, observer, filters, weights) with the held values.
void vehicle_rhs(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
                 double t, const double* x, double* dx) noexcept;
// dx/dt at the time the cache was last updated to.
void vehicle_rhs(const VehicleModel& m, const HeldInputs& in, const TimeTermsCache& tt,
                 const double* x, double* dx) noexcept;
// tt.update(m, ref, in, t), then dx/dt: the paper family's right-hand side in one call.
void vehicle_rhs(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
                 TimeTermsCache& tt, double t, const double* x, double* dx) noexcept;

// Two vehicles' right-hand sides, each at its own t with its own cache: the same results as
// two vehicle_rhs calls, bit for bit, fused into one evaluation in four AVX2 lanes where both
// vehicles have the paper's layout with ℓ = 5 (an integrator that advances two vehicles in
// lockstep calls it: rt::Integrator::advance_two).
void vehicle_rhs_two(const VehicleModel* const m[2], const ReferenceTrajectory& ref,
                     const HeldInputs* const in[2], TimeTermsCache* const tt[2], const double t[2],
                     const double* const x[2], double* const dx[2]) noexcept;

// ū(t) on both axes (docs/model.md §8); the second form also returns the shared terms, which
// control_derivative can reuse (one evaluation fewer per trigger).
void ideal_control(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
                   double t, const double* x, AxisTerms terms[2]) noexcept;
void ideal_control(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
                   double t, const double* x, double u_bar[2]) noexcept;

// u̇̂(t_k): the derivative of ū along the closed-loop flow with the held values in `in` (whose
// u must already be the new one), by one explicit Euler step of the controller state of size
// h and a difference of ū (docs/model.md §9 conventions). u_bar is ū(t) from the caller.
void control_derivative(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
                        double t, const double* x, const double u_bar[2], double h,
                        double u_dot[2]) noexcept;
// The same with the terms of ideal_control at (t, x) already computed.
void control_derivative(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
                        double t, const double* x, const AxisTerms terms[2], double h,
                        double u_dot[2]) noexcept;

}  // namespace platoon::core
