#pragma once
// Per-vehicle observer (docs/model.md §6), backstepping controller with command filters and
// adaptive laws (docs/model.md §8), as pure functions of a const VehicleModel, the vehicle's held
// values (HeldInputs) and its continuous state x. Nothing here allocates.
//
// State layout per axis a (offset a·axis_size): the truth (p, v), the observer (p̂, v̂), the
// command filters (φ, ϕ), Θ̂ and the weights Ŵ[0..ℓ). Truth and controller share one vector
// because the executor advances them together between events; the controller functions never
// read the truth entries.
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "platoon/core/plant.hpp"
#include "platoon/core/rbf.hpp"
#include "platoon/core/reference.hpp"

namespace platoon::core {

inline constexpr int kAxes = 2;

namespace slot {
inline constexpr int p = 0, v = 1, p_hat = 2, v_hat = 3, phi = 4, varphi = 5, theta = 6, w = 7;
}
constexpr int axis_size(int basis) {
  return slot::w + basis;
}
inline constexpr int kMaxStateSize = kAxes * axis_size(kMaxBasis);
// ℓ = 5, the paper's network and every built-in scenario's: the layout the hot paths compile for
// (12 entries per axis block, 24 in all).
inline constexpr int kPaperBasis = 5, kPaperStride = axis_size(kPaperBasis),
                     kPaperStateSize = kAxes * kPaperStride;
// The name of state entry j in a layout of `stride` entries per axis ("v_hat_x", "W_y[2]"), for
// diagnostics.
std::string state_name(int j, int stride);
using StateVector = std::array<double, kMaxStateSize>;

struct ControllerGains {
  double K1[2] = {1.5, 1.0};
  double K2[2] = {35.0, 5.0};
  double C1 = 8.0, C2 = 8.0;                    // command-filter bandwidths
  double L1 = 20.0, L2 = 100.0;                 // observer gains (double pole at −10)
  double Gamma = 5.0, sigma_W = 0.05;           // Ŵ̇ = Γ(Ψ z2 − σ_W Ŵ)
  double gamma_Theta = 1.0, sigma_Theta = 0.1;  // Θ̂̇ = γ_Θ(z2 tanh(z2/ε) − σ_Θ Θ̂)
  double epsilon = 0.1;
};

// a_ij = 1: this vehicle receives vehicle j's packets.
struct NeighbourLink {
  int j = 0;                 // sender's node id (1..N)
  double delta[2] = {0, 0};  // δ_j
};

class ControllerFamily;
class PlantModel;

// The linear CACC family's gains (docs/model.md §13).
struct CaccGains {
  double k_p = 0.2, k_d = 0.7, h = 0.5;
  double lane_kp = 1.0, lane_kd = 2.0;
  bool feedforward = true;  // false: ACC (no u_{i−1} term)
  double d_r = 0.0;         // standstill distance δ_{i−1,x} − δ_{i,x} [m]
};

struct VehicleModel {
  int id = 1;  // node id (AV<id>)
  // The registered implementations this vehicle runs (controller_family.hpp, plant_model.hpp);
  // build_platoon sets them. nullptr: the paper's (a model built by hand in tests).
  const ControllerFamily* controller = nullptr;
  const PlantModel* plant_model = nullptr;
  int stride = 0;  // entries per axis block; 0: the paper's layout, axis_size(rbf.count)
  // plant_model is the built-in point-mass (or nullptr): the paper's right-hand side inlines its
  // two lines instead of two virtual calls per evaluation (~6 % of a `linear` run).
  bool point_mass = true;
  PlantParams plant;
  ControllerGains gains;
  CaccGains cacc;
  int predecessor = -1;  // index into `in` of AV<id−1>'s link (CACC); −1: none
  RbfNetwork rbf;
  double delta[2] = {0, 0};       // δ_i
  double b = 0.0;                 // pinning b_i ∈ {0, 1}
  std::vector<NeighbourLink> in;  // in-neighbours (a_ij = 1)
  double c = 1.0;                 // c_i = Σ_j a_ij + b_i > 0
  // 1/c_i when c_i is a power of two (then x·(1/c) is x/c bit for bit, without a division on
  // the right-hand side's path; set_consensus_weight sets both), else 0: divide by c.
  double inv_c = 0.0;
  void set_consensus_weight(double c_i) noexcept {
    c = c_i;
    int e = 0;
    inv_c = std::frexp(c_i, &e) == 0.5 ? 1.0 / c_i : 0.0;
  }
  int axis_stride() const noexcept { return stride != 0 ? stride : axis_size(rbf.count); }
  int state_size() const noexcept { return kAxes * axis_stride(); }
};

// The registered point-mass plant (plant_model.hpp), and a vehicle's plant: its own, or the
// point-mass for a model built by hand (plant_model nullptr). Inline: the CACC's right-hand side
// asks for it at every evaluation.
const PlantModel& point_mass_plant() noexcept;
inline const PlantModel& plant_of(const VehicleModel& m) noexcept {
  return m.plant_model ? *m.plant_model : point_mass_plant();
}

// A broadcast (t_s, p̂_j, v̂_j, u_j) (docs/model.md §5).
struct Packet {
  double t_s = 0.0;
  double p_hat[2] = {0, 0};
  double v_hat[2] = {0, 0};
  double u[2] = {0, 0};
  std::uint64_t seq = 0;
};

// The values a vehicle holds between its events: the ZOH measurement, the applied input and
// the newest packet of each in-neighbour (parallel to VehicleModel::in).
struct HeldInputs {
  double p_meas[2] = {0, 0};
  // A range sensor's ZOH sample of the gap p_{i−1,x} − p_{i,x} (with the x measurement's noise
  // and faults) and of the closing speed v_{i−1,x} − v_{i,x}, for families that sense it
  // (ControllerFamily::senses_gap; docs/model.md §13).
  double gap = 0, gap_rate = 0;
  double u[2] = {0, 0};
  std::vector<Packet> neighbours;
};

// Receiver-side prediction of neighbour j with its input held (docs/model.md §5).
inline void predict_neighbour(const Packet& pk, int axis, double t, double& p, double& v) noexcept {
  const double s = t - pk.t_s;
  p = pk.p_hat[axis] + pk.v_hat[axis] * s + 0.5 * pk.u[axis] * s * s;
  v = pk.v_hat[axis] + pk.u[axis] * s;
}

struct Desired {
  double q = 0.0, qdot = 0.0;
};

// q_i, q̇_i (docs/model.md §8): the consensus of the neighbours' predictions and the reference,
// on both axes at once (two lanes, core/simd.hpp), and on one.
void desired_trajectories(const VehicleModel& m, const ReferenceTrajectory& ref,
                          const HeldInputs& in, double t, Desired d[2]) noexcept;
Desired desired_trajectory(const VehicleModel& m, const ReferenceTrajectory& ref,
                           const HeldInputs& in, double t, int axis) noexcept;

// Everything the control law and the adaptive laws share on one axis.
struct AxisTerms {
  Desired d;
  double z1 = 0, z2 = 0, alpha = 0;  // z1 = p̂ − q, α = −K1 z1, z2 = v̂ − φ − ϕ
  double nn = 0;                     // Ŵᵀ Ψ(v̂)
  double tanh_z2 = 0;                // tanh(z2/ε)
  double u_bar = 0;                  // ideal continuous control ū
  // Ψ(v̂); only [0, ℓ) is written. Deliberately not zeroed: value-initialising it cost a
  // `rep stos` (~3 % of a run) on every evaluation.
  std::array<double, kMaxBasis> psi;
};

// Both axes' terms at x with the desired trajectories d (computed in two lanes, core/simd.hpp).
void axis_terms(const VehicleModel& m, const double* x, const Desired d[2],
                AxisTerms out[2]) noexcept;

// dx/dt of the whole vehicle state (truth, observer, filters, weights) with the held values.
void vehicle_rhs(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
                 double t, const double* x, double* dx) noexcept;

// The parts of the right-hand side that depend on t but not on x: the disturbance d_a(t)
// (three sines, docs/model.md §3) and q_i, q̇_i (the reference and the neighbours' predictions).
// An integrator evaluates the RHS several times at one t (RK4's two midpoint stages and the
// last stage of one step with the first of the next; CVODE's corrector iterations), so it keeps
// these in a cache; q and q̇ are bit-identical to desired_trajectory().
//
// The sines were the largest libm cost of a run, so they are not re-evaluated at every new t:
// the cache keeps sin and cos of the three angles θ_k = ω_k t_a + φ at an anchor time t_a and,
// for t_a ≤ t with ω_k (t − t_a) ≤ 0.01, rotates them, sin(θ_k + x) = sin θ_k cos x + cos θ_k sin
// x, with x = ω_k (t − t_a) and Taylor polynomials for sin x, cos x whose truncation error is below
// 10⁻²⁰. The result differs from direct evaluation by rounding only (the direct argument
// ω_k t + φ already carries an error of ~|θ|ε); tests/core bounds it. Beyond the window (about 5 ms
// at the default frequencies) or backwards in time, sincos at t sets a new anchor.
//
// The disturbance is a function of t alone and stays valid across events; q, q̇ also depend on
// the held packets, so the owner calls held_changed() whenever in.neighbours may have changed
// (rt::Integrator::packets_changed, at a delivery; the measurement and the input are not
// cached).
class TimeTermsCache {
 public:
  void held_changed() noexcept { desired_valid_ = false; }
  // Brings the cache to time t.
  void update(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
              double t) noexcept;
  // Brings only the disturbance to time t (a family without q, q̇: docs/model.md §13).
  void update_disturbance(const PlantParams& p, double t) noexcept {
    if (disturbance_valid_ && t == t_disturbance_) return;
    set_disturbance(p, t);
  }
  double disturbance(int axis) const noexcept { return disturbance_[axis]; }
  Desired desired(int axis) const noexcept { return {desired_q_[axis], desired_qdot_[axis]}; }
  // (q_x, q_y) and (q̇_x, q̇_y): the lanes the right-hand side reads (a vector load each; the
  // two Desired structs read into four lanes stalled on store forwarding).
  simd::Lanes desired_q() const noexcept { return desired_q_; }
  simd::Lanes desired_qdot() const noexcept { return desired_qdot_; }

 private:
  // The bodies of update() and set_disturbance(), which the dispatched right-hand side inlines
  // (core/src/controller.cpp, core/isa.hpp).
  friend struct TimeTermsUpdate;
  void set_disturbance(const PlantParams& p, double t) noexcept;
  double t_disturbance_ = 0.0, t_desired_ = 0.0;
  bool disturbance_valid_ = false, desired_valid_ = false;
  double disturbance_[2] = {0, 0};
  simd::Lanes desired_q_ = {0, 0}, desired_qdot_ = {0, 0};
  // sin and cos of the three disturbance angles at t_anchor_ (see update_disturbance), and the
  // plant's sines and rotation window (0.01/max|ω_k|) as of that anchor: a cache serves one
  // vehicle, whose plant does not change.
  double t_anchor_ = 0.0, window_ = 0.0;
  bool anchored_ = false;
  double anchor_sin_[3] = {0, 0, 0}, anchor_cos_[3] = {0, 0, 0};
  DisturbanceSines sines_{};
};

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
