// `paper`: the paper's observer (docs/model.md §6), command-filtered backstepping controller
// and adaptive laws (§8), through the pure functions of core/controller.hpp.
#include "builtin.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "platoon/core/paper_controller.hpp"
#include "platoon/core/platoon.hpp"

namespace platoon::core {

namespace {

namespace ps = paper_slot;

// What C3 reports of the paper's state (docs/claims.md): the observer errors on either axis,
// ‖Ŵ‖ over both axes' weights, and |Θ̂|.
double observer_position_error(const VehicleModel& m, const double* x) noexcept {
  const int st = m.axis_stride();
  return std::max(std::fabs(x[ps::p] - x[ps::p_hat]), std::fabs(x[st + ps::p] - x[st + ps::p_hat]));
}
double observer_velocity_error(const VehicleModel& m, const double* x) noexcept {
  const int st = m.axis_stride();
  return std::max(std::fabs(x[ps::v] - x[ps::v_hat]), std::fabs(x[st + ps::v] - x[st + ps::v_hat]));
}
double weight_norm(const VehicleModel& m, const double* x) noexcept {
  const int st = m.axis_stride();
  double wn = 0;
  for (int a = 0; a < kAxes; ++a)
    for (int k = 0; k < paper_constants(m).rbf.count; ++k)
      wn += x[a * st + ps::w + k] * x[a * st + ps::w + k];
  return std::sqrt(wn);
}
double theta_magnitude(const VehicleModel& m, const double* x) noexcept {
  const int st = m.axis_stride();
  return std::max(std::fabs(x[ps::theta]), std::fabs(x[st + ps::theta]));
}
constexpr ReportedSignal kReported[] = {{"|p-p^|", observer_position_error},
                                        {"|v-v^|", observer_velocity_error},
                                        {"|W^|", weight_norm},
                                        {"Theta^", theta_magnitude}};

class Paper final : public ControllerFamily {
 public:
  std::string_view name() const noexcept override { return "paper"; }
  std::string_view summary() const noexcept override {
    return "the paper's observer-based adaptive backstepping controller with an RBF network";
  }
  std::string_view example_scenario() const noexcept override { return "linear"; }
  std::string plant_mismatch(const PlantModel& plant) const override {
    if (plant.size() == 2) return "";
    return "plant.kind: controller.family paper models v' = u + Delta (docs/model.md section 5) "
           "and needs a plant of 2 states per axis such as point-mass; '" +
           std::string(plant.name()) + "' has " + std::to_string(plant.size());
  }
  // The gains of controller and observer, and the network, the same for every vehicle.
  void configure(const Scenario& s, VehicleModel& m) const override {
    const ControllerSpec& c = s.controller;
    PaperConstants pc;
    pc.gains = ControllerGains{{c.K1[0], c.K1[1]}, {c.K2[0], c.K2[1]}, c.C1,     c.C2,
                               s.observer.L1,      s.observer.L2,      c.Gamma,  c.sigma_W,
                               c.gamma_Theta,      c.sigma_Theta,      c.epsilon};
    pc.rbf = RbfNetwork::evenly_spaced(c.rbf.count, c.rbf.lo, c.rbf.hi, c.rbf.width);
    pc.inline_point_mass = &plant_of(m) == &point_mass_plant();
    m.constants.emplace(pc);
  }
  int axis_stride(const VehicleModel& m) const noexcept override {
    return axis_size(paper_constants(m).rbf.count);
  }
  EntryName entry_name(const VehicleModel&, int k) const noexcept override {
    static constexpr std::string_view names[] = {"p",   "v",      "p_hat",    "v_hat",
                                                 "phi", "varphi", "Theta_hat"};
    if (k < ps::w) return {names[k]};
    return {"W_hat", k - ps::w};
  }
  int estimate_slot(int which) const noexcept override {
    return which == 0 ? ps::p_hat : ps::v_hat;
  }
  std::span<const ReportedSignal> reported_signals() const noexcept override { return kReported; }

  // Truth and estimates from the scenario, φ(0) = q̇_i(0), ϕ(0) = α(0), Ŵ(0) = 0, Θ̂(0) = 0
  // (docs/model.md §8).
  void initial_state(const PlatoonModel& pm, const Scenario& s, int index, const HeldInputs& held,
                     double* x) const override {
    const VehicleModel& m = pm.vehicles[static_cast<std::size_t>(index)];
    const VehicleSpec& vs = s.vehicles[static_cast<std::size_t>(index)];
    const int stride = m.axis_stride();
    for (int a = 0; a < kAxes; ++a) {
      double* xa = x + a * stride;
      plant_of(m).initial_state(vs.p0[a], vs.v0[a], xa);
      xa[ps::p_hat] = vs.p_hat0[a];
      xa[ps::v_hat] = vs.v_hat0[a];
      const Desired d = desired_trajectory(m, pm.reference, held, 0.0, a);
      xa[ps::phi] = d.qdot;
      xa[ps::varphi] = -paper_constants(m).gains.K1[a] * (vs.p_hat0[a] - d.q);
    }
  }
  void rhs(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
           TimeTermsCache& tt, double t, const double* x, double* dx) const noexcept override {
    vehicle_rhs(m, ref, in, tt, t, x, dx);
  }
  void rhs_two(const VehicleModel* const m[2], const ReferenceTrajectory& ref,
               const HeldInputs* const in[2], TimeTermsCache* const tt[2], const double t[2],
               const double* const x[2], double* const dx[2]) const noexcept override {
    vehicle_rhs_two(m, ref, in, tt, t, x, dx);
  }
  void control(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
               double t, const double* x, AxisTerms terms[2]) const noexcept override {
    ideal_control(m, ref, in, t, x, terms);
  }
  void control_derivative(const VehicleModel& m, const ReferenceTrajectory& ref,
                          const HeldInputs& in, double t, const double* x, const AxisTerms terms[2],
                          double h, double u_dot[2]) const noexcept override {
    core::control_derivative(m, ref, in, t, x, terms, h, u_dot);
  }
};

}  // namespace

std::unique_ptr<ControllerFamily> make_paper_controller() {
  return std::make_unique<Paper>();
}

VehicleModel paper_vehicle(const RbfNetwork& rbf, const ControllerGains& gains) {
  VehicleModel m;
  m.controller = &controller_family("paper");
  m.plant_model = &point_mass_plant();
  m.constants.emplace(PaperConstants{gains, rbf, true});
  m.stride = axis_size(rbf.count);
  return m;
}

}  // namespace platoon::core
