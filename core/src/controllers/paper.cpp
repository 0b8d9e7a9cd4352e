// `paper`: the paper's observer (docs/model.md §6), command-filtered backstepping controller
// and adaptive laws (§8), through the pure functions of core/controller.hpp.
#include "builtin.hpp"

#include <string>

#include "platoon/core/platoon.hpp"

namespace platoon::core {

namespace {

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
  int axis_stride(const VehicleModel& m) const noexcept override { return axis_size(m.rbf.count); }
  int estimate_slot(int which) const noexcept override {
    return which == 0 ? slot::p_hat : slot::v_hat;
  }
  bool adaptive_backstepping() const noexcept override { return true; }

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
      xa[slot::p_hat] = vs.p_hat0[a];
      xa[slot::v_hat] = vs.v_hat0[a];
      const Desired d = desired_trajectory(m, pm.reference, held, 0.0, a);
      xa[slot::phi] = d.qdot;
      xa[slot::varphi] = -m.gains.K1[a] * (vs.p_hat0[a] - d.q);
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

}  // namespace platoon::core
