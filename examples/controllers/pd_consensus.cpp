// A worked example of a controller family with constants, defined outside the framework
// (docs/extending.md): a PD law towards the consensus trajectory of the neighbours'
// predictions and the reference, q_i and q̇_i (docs/model.md §8), on both axes,
//   ū_a = k_p (q_a − p̃_a) + k_d (q̇_a − v_a),
// with p̃ the vehicle's sampled position and v its onboard speed. Its two gains are parameters
// it declares, `controller.pd.k_p` and `controller.pd.k_d`: the schema, `--set`, a sweep's
// `vary:`, validation and `platoon parameters` know them from the declaration below. It has no
// state of its own (the plant's entries only) and drives any plant.
//
// The whole family is this file plus its registration line at the bottom.
#include <array>

#include "platoon/core/controller_family.hpp"
#include "platoon/core/platoon.hpp"

namespace {

using namespace platoon::core;

// Declared once: key, default, range (open at 0), unit, meaning.
constexpr Parameter kGains[] = {
    {"k_p", ParameterKind::number, {1.0}, 0, 100, true, false, "1/s^2", "PD position gain"},
    {"k_d", ParameterKind::number, {2.0}, 0, 100, true, false, "1/s", "PD speed gain"},
};
constexpr ParameterBlock kBlocks[] = {{"controller", "pd", kGains}};

// What configure() keeps per vehicle (VehicleModel::constants).
struct PdGains {
  double k_p, k_d;
};

class PdConsensus final : public ControllerFamily {
 public:
  std::string_view name() const noexcept override { return "pd-consensus"; }
  std::string_view summary() const noexcept override {
    return "example: u = k_p (q - p~) + k_d (q' - v) towards the consensus trajectory";
  }
  std::string_view example_scenario() const noexcept override { return "linear"; }
  std::span<const ParameterBlock> parameter_blocks() const noexcept override { return kBlocks; }
  std::string plant_mismatch(const PlantModel&) const override { return ""; }
  void configure(const Scenario& s, VehicleModel& m) const override {
    m.constants.emplace(PdGains{s.parameters.number("controller.pd.k_p"),
                                s.parameters.number("controller.pd.k_d")});
  }
  // The plant's entries only.
  int axis_stride(const VehicleModel& m) const noexcept override { return plant_of(m).size(); }
  EntryName entry_name(const VehicleModel&, int) const noexcept override { return {"none"}; }

  void initial_state(const PlatoonModel& pm, const Scenario& s, int index, const HeldInputs&,
                     double* x) const override {
    const VehicleModel& m = pm.vehicles[static_cast<std::size_t>(index)];
    const VehicleSpec& v = s.vehicles[static_cast<std::size_t>(index)];
    for (int a = 0; a < kAxes; ++a)
      plant_of(m).initial_state(v.p0[a], v.v0[a], x + a * m.axis_stride());
  }
  void rhs(const VehicleModel& m, const ReferenceTrajectory&, const HeldInputs& in,
           TimeTermsCache& tt, double t, const double* x, double* dx) const noexcept override {
    tt.update_disturbance(m.plant, t);
    for (int a = 0; a < kAxes; ++a)
      plant_of(m).rhs(m.plant, a, x + a * m.axis_stride(), in.u[a], tt.disturbance(a),
                      dx + a * m.axis_stride());
  }
  void control(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
               double t, const double* x, AxisTerms terms[2]) const noexcept override {
    const PdGains& g = m.constants.get<PdGains>();
    Desired d[kAxes];
    desired_trajectories(m, ref, in, t, d);
    for (int a = 0; a < kAxes; ++a) {
      AxisTerms& at = terms[a];
      at.d = d[a];
      at.z1 = in.p_meas[a] - d[a].q;
      at.z2 = x[a * m.axis_stride() + slot::v] - d[a].qdot;
      at.u_bar = -g.k_p * at.z1 - g.k_d * at.z2;
    }
  }
  // ū moves with q, q̇ (the packets' predictions move on) and with v: a difference along one
  // Euler step of the state, the held values fixed.
  void control_derivative(const VehicleModel& m, const ReferenceTrajectory& ref,
                          const HeldInputs& in, double t, const double* x, const AxisTerms terms[2],
                          double h, double u_dot[2]) const noexcept override {
    StateVector dx{}, y{};
    TimeTermsCache tt;
    rhs(m, ref, in, tt, t, x, dx.data());
    for (int j = 0; j < m.state_size(); ++j) y[j] = x[j] + h * dx[j];
    AxisTerms next[2];
    control(m, ref, in, t + h, y.data(), next);
    for (int a = 0; a < kAxes; ++a) u_dot[a] = (next[a].u_bar - terms[a].u_bar) / h;
  }
};

}  // namespace

PLATOON_REGISTER_CONTROLLER(PdConsensus);  // the registration line
