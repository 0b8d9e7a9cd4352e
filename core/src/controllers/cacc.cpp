// `cacc` and `acc`: the linear (cooperative) adaptive cruise control of the string-stability
// literature (Ploeg, Shukla, van de Wouw, Nijmeijer, IEEE T-ITS 2014; docs/model.md §13), on a
// plant with an acceleration state (linear-lag):
//   e_i = (p_{i−1} − p_i) − d_r,i − h v_i,   ė_i = (v_{i−1} − v_i) − h a_i,
//   h u̇_i = −u_i + k_p e_i + k_d ė_i + u_{i−1}       (acc: without u_{i−1})
// with d_r,i = δ_{i−1,x} − δ_{i,x}, the gap and closing speed from a range sensor sampled every
// T (HeldInputs::gap, gap_rate), u_{i−1} the predecessor's applied input from its newest packet
// (so the trigger policy decides when it is sent, and the channel delays it by θ), and for
// h = 0 the algebraic law u_i = k_p e_i + k_d ė_i + u_{i−1}. The filter state ξ_i of the law
// is ū_i; the actuator holds u_i = ξ_i(t_k) between the vehicle's events.
// AV1 follows the reference r_x + δ_1,x: ū_1 = k_p e_1 + k_d ė_1 + r̈_x, e_1 = r_x + δ_1,x − p̃_1,x,
// ė_1 = ṙ_x − v_1. The lateral axis keeps the lane: ū_y = k_p,y e_y + k_d,y ė_y + r̈_y with
// e_y = r_y + δ_y − p̃_y, ė_y = ṙ_y − v_y.
#include "builtin.hpp"
#include "filtered_law.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "platoon/core/platoon.hpp"

namespace platoon::core {

namespace {

// The family's per-vehicle constants (VehicleModel::constants).
struct CaccGains {
  double k_p = 0.2, k_d = 0.7, h = 0.5;
  double lane_kp = 1.0, lane_kd = 2.0;
  bool feedforward = true;  // false: ACC (no u_{i−1} term)
  double d_r = 0.0;         // standstill distance δ_{i−1,x} − δ_{i,x} [m]
  int predecessor = -1;     // index into VehicleModel::in of AV<id−1>'s link; −1: none
};
const CaccGains& gains_of(const VehicleModel& m) noexcept {
  return m.constants.get<CaccGains>();
}

using K = ParameterKind;
// docs/model.md §13; `cacc` and `acc` share the block.
constexpr Parameter kGains[] = {
    {"k_p", K::number, {0.2}, 0, 1e3, true, false, "1/s^2", "spacing-error gain k_p"},
    {"k_d",
     K::number,
     {0.7},
     0,
     1e3,
     false,
     false,
     "1/s",
     "spacing-error-rate gain k_d (> plant.tau k_p)"},
    {"h", K::number, {0.5}, 0, 100, false, false, "s", "time headway h (0: constant spacing)"},
    {"lane_kp", K::number, {1.0}, 0, 1e3, true, false, "1/s^2", "lateral lane-keeping P gain"},
    {"lane_kd",
     K::number,
     {2.0},
     0,
     1e3,
     true,
     false,
     "1/s",
     "lateral lane-keeping D gain (> plant.tau lane_kp)"},
};
constexpr ParameterBlock kBlocks[] = {{"controller", "cacc", kGains}};

// The block's values in a scenario.
struct Gains {
  double k_p, k_d, h, lane_kp, lane_kd;
};
Gains gains_in(const Scenario& s) {
  const ParameterValues& v = s.parameters;
  return {v.number("controller.cacc.k_p"), v.number("controller.cacc.k_d"),
          v.number("controller.cacc.h"), v.number("controller.cacc.lane_kp"),
          v.number("controller.cacc.lane_kd")};
}

class Cacc final : public ControllerFamily {
 public:
  explicit Cacc(bool feedforward) : feedforward_(feedforward) {}
  std::string_view name() const noexcept override { return feedforward_ ? "cacc" : "acc"; }
  std::string_view summary() const noexcept override {
    return feedforward_ ? "linear CACC (Ploeg 2014): h u' = -u + k_p e + k_d e' + u_{i-1} "
                          "from packets, constant time headway h"
                        : "linear ACC: the CACC law without the predecessor's input";
  }
  std::string_view example_scenario() const noexcept override { return "cacc-string"; }
  std::span<const ParameterBlock> parameter_blocks() const noexcept override { return kBlocks; }
  std::string plant_mismatch(const PlantModel& plant) const override {
    if (plant.acceleration_slot() >= 0) return "";
    return "plant.kind: controller.family " + std::string(name()) +
           " reads its own acceleration and needs a plant with an acceleration state such as "
           "linear-lag; '" +
           std::string(plant.name()) + "' has none";
  }
  std::vector<std::string> validation_errors(const Scenario& s,
                                             const Topology* topology) const override {
    std::vector<std::string> errors;
    const Gains c = gains_in(s);
    // τs³ + s² + k_d s + k_p (AV1's loop, and the lane keeping's) is Hurwitz iff k_d > τ k_p
    // (checked where the declared ranges hold: validation reports those).
    const double tau = s.parameters.number("plant.tau");
    const auto in_range = [](double v, double hi) { return std::isfinite(v) && v > 0 && v <= hi; };
    if (in_range(c.k_p, 1e3) && in_range(c.lane_kp, 1e3) && std::isfinite(c.k_d) &&
        std::isfinite(c.lane_kd) && in_range(tau, 10)) {
      if (!(c.k_d > tau * c.k_p))
        errors.push_back(
            "controller.cacc.k_d: must exceed plant.tau * k_p = " + number_text(tau * c.k_p) +
            " (AV1's loop tau s^3 + s^2 + k_d s + k_p is unstable otherwise), got " +
            number_text(c.k_d));
      if (!(c.lane_kd > tau * c.lane_kp))
        errors.push_back("controller.cacc.lane_kd: must exceed plant.tau * lane_kp = " +
                         number_text(tau * c.lane_kp) +
                         " (the lateral loop is unstable otherwise), got " +
                         number_text(c.lane_kd));
    }
    if (feedforward_ && topology) {
      const auto& edges = topology->edges();
      for (int i = 2; i <= static_cast<int>(s.vehicles.size()); ++i)
        if (std::find(edges.begin(), edges.end(), Edge{i - 1, i}) == edges.end()) {
          errors.push_back(
              "topology: controller.family cacc feeds forward the predecessor's "
              "input, so every AVi (i >= 2) must receive AV(i-1)'s packets; AV" +
              std::to_string(i) + " does not receive AV" + std::to_string(i - 1) +
              "'s (use kind: predecessor or leader-predecessor)");
          break;
        }
    }
    return errors;
  }
  void configure(const Scenario& s, VehicleModel& m) const override {
    const Gains c = gains_in(s);
    const double d_r =
        m.id > 1 ? s.vehicles[static_cast<std::size_t>(m.id - 2)].delta[0] - m.delta[0] : 0.0;
    CaccGains g{c.k_p, c.k_d, c.h, c.lane_kp, c.lane_kd, feedforward_, d_r, -1};
    for (std::size_t k = 0; k < m.in.size(); ++k)
      if (m.in[k].j == m.id - 1) g.predecessor = static_cast<int>(k);
    m.constants.emplace(g);
  }

  int axis_stride(const VehicleModel& m) const noexcept override {
    return plant_of(m).size() + 1;  // the plant's entries, then ξ
  }
  EntryName entry_name(const VehicleModel&, int) const noexcept override {
    return {"xi"};  // the law's filter state ξ = ū (the one entry after the plant's)
  }
  bool senses_gap() const noexcept override { return true; }
  double headway(const VehicleModel& m) const noexcept override { return gains_of(m).h; }

  void initial_state(const PlatoonModel& pm, const Scenario& s, int index, const HeldInputs&,
                     double* x) const override {
    initial_plant_and_filter(pm, s, index, x);  // ξ(0) = 0: a start at constant speed is at rest
  }

  void rhs(const VehicleModel& m, const ReferenceTrajectory&, const HeldInputs& in,
           TimeTermsCache& tt, double t, const double* x, double* dx) const noexcept override {
    tt.update_disturbance(m.plant, t);
    const PlantModel& plant = plant_of(m);
    const int stride = m.axis_stride();
    for (int a = 0; a < kAxes; ++a) {
      plant.rhs(m.plant, a, x + a * stride, in.u[a], tt.disturbance(a), dx + a * stride);
      dx[a * stride + stride - 1] = 0.0;
    }
    if (m.id > 1 && gains_of(m).h > 0.0) {  // the filter h ξ̇ = −ξ + k_p e + k_d ė + u_{i−1}
      const Law l = follower_law(m, in, x);
      dx[stride - 1] = (l.target - x[stride - 1]) / gains_of(m).h;
    }
  }

  void control(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
               double t, const double* x, AxisTerms terms[2]) const noexcept override {
    const int stride = m.axis_stride();
    for (int a = 0; a < kAxes; ++a) {
      AxisTerms& at = terms[a];
      at = AxisTerms{};
      const double* xa = x + a * stride;
      if (a == 0 && m.id > 1) {
        const Law l = follower_law(m, in, x);
        at.z1 = l.e;
        at.z2 = l.e_dot;
        at.d = {xa[slot::p] + l.e, xa[slot::v] + l.e_dot};
        at.u_bar = gains_of(m).h > 0.0 ? xa[stride - 1] : l.target;
        continue;
      }
      // AV1's longitudinal tracking and every vehicle's lane keeping: PD on the reference.
      const ReferenceSample r = ref.at(t, a);
      const CaccGains& g = gains_of(m);
      const double kp = a == 0 ? g.k_p : g.lane_kp;
      const double kd = a == 0 ? g.k_d : g.lane_kd;
      at.d = {r.p + m.delta[a], r.v};
      at.z1 = at.d.q - in.p_meas[a];
      at.z2 = r.v - xa[slot::v];
      at.u_bar = kp * at.z1 + kd * at.z2 + r.a;
    }
  }

  // By a difference of ū along one explicit Euler step of the whole vehicle state (the law
  // reads the own speed and acceleration), the held values fixed (docs/model.md §9).
  void control_derivative(const VehicleModel& m, const ReferenceTrajectory& ref,
                          const HeldInputs& in, double t, const double* x, const AxisTerms terms[2],
                          double h, double u_dot[2]) const noexcept override {
    euler_control_derivative(*this, m, ref, in, t, x, terms, h, u_dot);
  }

 private:
  struct Law {
    double e, e_dot, target;  // target: k_p e + k_d ė + u_{i−1}
  };
  Law follower_law(const VehicleModel& m, const HeldInputs& in, const double* x) const noexcept {
    const CaccGains& g = gains_of(m);
    Law l;
    l.e = in.gap - g.d_r - g.h * x[slot::v];
    l.e_dot = in.gap_rate - g.h * x[plant_of(m).acceleration_slot()];
    const double u_prev =
        g.feedforward ? in.neighbours[static_cast<std::size_t>(g.predecessor)].u[0] : 0.0;
    l.target = g.k_p * l.e + g.k_d * l.e_dot + u_prev;
    return l;
  }
  bool feedforward_;
};

}  // namespace

std::unique_ptr<ControllerFamily> make_cacc_controller() {
  return std::make_unique<Cacc>(true);
}
std::unique_ptr<ControllerFamily> make_acc_controller() {
  return std::make_unique<Cacc>(false);
}

}  // namespace platoon::core
