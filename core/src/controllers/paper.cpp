// `paper`: the paper's observer (docs/model.md §6), command-filtered backstepping controller
// and adaptive laws (§8), through the pure functions of core/controller.hpp.
#include "builtin.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "platoon/core/names.hpp"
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
using K = ParameterKind;
// docs/model.md §6–§8; the keys every scenario file has used (controller.K1, observer.L1, ...).
constexpr Parameter kGains[] = {
    {"K1", K::pair, {1.5, 1.0}, 0, 1e4, true, false, "", "backstepping gain K1 [x, y]"},
    {"K2", K::pair, {35.0, 5.0}, 0, 1e4, true, false, "", "backstepping gain K2 [x, y]"},
    {"C1", K::number, {8.0}, 0, 1e5, true, false, "1/s", "command-filter bandwidth of phi"},
    {"C2", K::number, {8.0}, 0, 1e5, true, false, "1/s", "command-filter bandwidth of varphi"},
    {"Gamma", K::number, {5.0}, 0, 1e5, false, false, "", "W^' = Gamma (Psi z2 - sigma_W W^)"},
    {"sigma_W", K::number, {0.05}, 0, 1e5, false, false, "", "the weights' leakage sigma_W"},
    {"gamma_Theta",
     K::number,
     {1.0},
     0,
     1e5,
     false,
     false,
     "",
     "Theta^' = gamma_Theta (z2 tanh(z2/epsilon) - sigma_Theta Theta^)"},
    {"sigma_Theta", K::number, {0.1}, 0, 1e5, false, false, "", "Theta^'s leakage sigma_Theta"},
    {"epsilon", K::number, {0.1}, 0, 1e3, true, false, "m/s", "epsilon of tanh(z2/epsilon)"},
};
constexpr Parameter kNetwork[] = {
    {"count", K::integer, {5.0}, 1, kMaxBasis, false, false, "", "l Gaussians per axis"},
    {"lo",
     K::number,
     {-12.0},
     -1e4,
     1e4,
     false,
     false,
     "m/s",
     "centres evenly spaced on [lo, hi] (lo < hi)"},
    {"hi", K::number, {12.0}, -1e4, 1e4, false, false, "m/s", "the last centre"},
    {"width", K::number, {2.5}, 0, 1e4, true, false, "m/s", "eta, the Gaussians' width"},
};
constexpr Parameter kObserver[] = {
    {"L1", K::number, {20.0}, 0, 1e6, true, false, "1/s", "observer gain L1"},
    {"L2", K::number, {100.0}, 0, 1e8, true, false, "1/s^2", "observer gain L2"},
};
constexpr ParameterBlock kBlocks[] = {
    {"controller", "", kGains}, {"controller", "rbf", kNetwork}, {"observer", "", kObserver}};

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
  std::span<const ParameterBlock> parameter_blocks() const noexcept override { return kBlocks; }
  std::vector<std::string> validation_errors(const Scenario& s, const Topology*) const override {
    const double lo = s.parameters.number("controller.rbf.lo"),
                 hi = s.parameters.number("controller.rbf.hi");
    if (std::isfinite(lo) && std::isfinite(hi) && !(lo < hi))
      return {"controller.rbf.hi: must be greater than controller.rbf.lo (" + number_text(lo) +
              "), got " + number_text(hi)};
    return {};
  }
  std::string plant_mismatch(const PlantModel& plant) const override {
    if (plant.size() == 2) return "";
    return "plant.kind: controller.family paper models v' = u + Delta (docs/model.md section 5) "
           "and needs a plant of 2 states per axis such as point-mass; '" +
           std::string(plant.name()) + "' has " + std::to_string(plant.size());
  }
  // The gains of controller and observer, and the network, the same for every vehicle.
  void configure(const Scenario& s, VehicleModel& m) const override {
    const ParameterValues& v = s.parameters;
    const auto K1 = v.pair("controller.K1"), K2 = v.pair("controller.K2");
    PaperConstants pc;
    pc.gains = ControllerGains{{K1[0], K1[1]},
                               {K2[0], K2[1]},
                               v.number("controller.C1"),
                               v.number("controller.C2"),
                               v.number("observer.L1"),
                               v.number("observer.L2"),
                               v.number("controller.Gamma"),
                               v.number("controller.sigma_W"),
                               v.number("controller.gamma_Theta"),
                               v.number("controller.sigma_Theta"),
                               v.number("controller.epsilon")};
    pc.rbf = RbfNetwork::evenly_spaced(static_cast<int>(v.number("controller.rbf.count")),
                                       v.number("controller.rbf.lo"), v.number("controller.rbf.hi"),
                                       v.number("controller.rbf.width"));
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
