#pragma once
// The parts of a vehicle's right-hand side that depend on t but not on its state: the external
// force d_a(t) on its plant (three sines and the fault pulses, docs/model.md §3) and the
// consensus of its neighbours' predictions and the reference, q_i and q̇_i (docs/model.md §5,
// §8), which a consensus-based family reads (the paper's does; the CACC reads only the force).
#include "platoon/core/simd.hpp"
#include "platoon/core/vehicle.hpp"

namespace platoon::core {

// q_i, q̇_i: the consensus of the neighbours' predictions and the reference, on both axes at
// once (two lanes, core/simd.hpp), and on one.
void desired_trajectories(const VehicleModel& m, const ReferenceTrajectory& ref,
                          const HeldInputs& in, double t, Desired d[2]) noexcept;
Desired desired_trajectory(const VehicleModel& m, const ReferenceTrajectory& ref,
                           const HeldInputs& in, double t, int axis) noexcept;

// An integrator evaluates the RHS several times at one t (RK4's two midpoint stages and the
// last stage of one step with the first of the next; CVODE's corrector iterations), so it keeps
// these terms in a cache, one per vehicle; q and q̇ are bit-identical to desired_trajectory().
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
  // The bodies of update() and set_disturbance(), which a dispatched right-hand side inlines
  // (core/src/time_terms_body.hpp, core/isa.hpp).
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

}  // namespace platoon::core
