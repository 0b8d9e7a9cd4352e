#pragma once
// A scenario: plain structs with every constant of docs/model.md, the built-in `linear` and
// `linear-queue` defaults of docs/model.md §10, and validation that names the bad field.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "platoon/core/fault_spec.hpp"
#include "platoon/core/output_bound.hpp"
#include "platoon/core/parameters.hpp"
#include "platoon/core/plant.hpp"
#include "platoon/core/reference.hpp"
#include "platoon/core/topology.hpp"
#include "platoon/core/trigger.hpp"

namespace platoon::core {

using Vec2 = std::array<double, 2>;

// Limits that come from the event queue's packed keys (rt_executor/event_queue.hpp: vehicle
// 20 bits, insertion counter 42 bits), checked by validation so that no run can overflow them.
inline constexpr std::size_t kMaxVehicles = 100000;  // < 2^20 − 1 (node ids 0..N)
// A random topology's size (validate refuses more before drawing it): its vehicles, and the
// expected number of its extra edges N(N−1)·p.
inline constexpr std::size_t kMaxRandomTopologyVehicles = 10000;
inline constexpr double kMaxRandomTopologyEdges = 1e6;
inline constexpr std::uint64_t kMaxScheduledEvents = 1ULL << 42;

struct VehicleSpec {
  double mass = 1800.0;
  double mass_actuator = 1800.0;  // m̂_i
  double c_r = 0.01;
  double cda = 0.68;
  Vec2 p0{}, v0{}, p_hat0{}, v_hat0{}, delta{};
  bool operator==(const VehicleSpec&) const = default;
};

struct PlantSpec {
  // A name in the plant registry (plant_model.hpp): `point-mass` (the paper's, docs/model.md §3)
  // or `linear-lag` (ṗ = v, v̇ = a, τȧ = −a + u: docs/model.md §13; its τ is a parameter it
  // declares, `plant.tau`, in Scenario::parameters).
  std::string kind = "point-mass";
  double g = 9.81, rho = 1.225, k_y = 900.0;
  DisturbanceSpec disturbance;
  bool saturate = false;
  Vec2 u_max{10.0, 10.0};
  // Actuator rate limit (docs/model.md §3): each new held command moves at most du_max·Δt from
  // the previous one, Δt the time since that one was applied.
  bool rate_limit = false;
  Vec2 du_max{50.0, 50.0};  // m/s³
  bool operator==(const PlantSpec&) const = default;
};

struct MeasurementSpec {
  double T = 0.001;        // sample period [s]
  double zeta_bar = 0.02;  // noise half-width [m]
  bool operator==(const MeasurementSpec&) const = default;
};

// Whose sampled position corrects vehicle i's observer (docs/model.md §6, errata 1): its own
// (the default), or the preceding vehicle's p̃_{i−1} as eq. (9)–(10) print it (AV1's
// predecessor is the reference, node 0).
enum class Innovation : std::uint8_t { own, predecessor };
template <>
struct EnumNames<Innovation> {
  static constexpr std::pair<Innovation, std::string_view> values[] = {
      {Innovation::own, "own"}, {Innovation::predecessor, "predecessor"}};
};
// (The observer's gains L1, L2 are the paper family's parameters: Scenario::parameters.)
struct ObserverSpec {
  Innovation innovation = Innovation::own;
  bool operator==(const ObserverSpec&) const = default;
};

// A family's own constants (the paper's gains and network, the CACC's gains) are parameters it
// declares (ControllerFamily::parameter_blocks), kept in Scenario::parameters.
struct ControllerSpec {
  // A name in the controller registry (controller_family.hpp): `paper` (docs/model.md §6–§8),
  // `cacc` or `acc` (docs/model.md §13).
  std::string family = "paper";
  double udot_step = 1e-4;  // h of the Euler copy for u̇̂ [s], for families that difference
  bool operator==(const ControllerSpec&) const = default;
};

enum class LossModel : std::uint8_t { none, bernoulli, gilbert_elliott };
template <>
struct EnumNames<LossModel> {
  static constexpr std::pair<LossModel, std::string_view> values[] = {
      {LossModel::none, "none"},
      {LossModel::bernoulli, "bernoulli"},
      {LossModel::gilbert_elliott, "gilbert-elliott"}};
};
struct ChannelSpec {
  double delay = 0.0;   // constant delay [s]
  double jitter = 0.0;  // + uniform [0, jitter] [s]
  LossModel loss = LossModel::none;
  double loss_probability = 0.0;                     // Bernoulli
  double p_good_to_bad = 0.01, p_bad_to_good = 0.3;  // Gilbert–Elliott transitions per packet
  double loss_good = 0.0, loss_bad = 1.0;            // loss probability in each state
  bool operator==(const ChannelSpec&) const = default;
};

enum class CvodeMethod : std::uint8_t { adams, bdf };
template <>
struct EnumNames<CvodeMethod> {
  static constexpr std::pair<CvodeMethod, std::string_view> values[] = {
      {CvodeMethod::adams, "adams"}, {CvodeMethod::bdf, "bdf"}};
};
struct IntegratorSpec {
  // A name in rt_executor's integrator registry (rt_executor/integrator.hpp); core cannot see
  // that registry, so io checks the name when it reads a scenario and the executor when it
  // builds one.
  std::string kind = "rk4";
  double h_max = 0.001;                     // rk4 step cap [s] (≤ T)
  CvodeMethod method = CvodeMethod::adams;  // non-stiff here: no Jacobian needed
  double rtol = 1e-8, atol = 1e-10;
  bool operator==(const IntegratorSpec&) const = default;
};

struct MetricsSpec {
  // s: tracking statistics and ultimate bounds use t ≥ t_settle. Unset, it follows the
  // duration: settle_fraction × duration (settle_time()), so that a shorter or longer run
  // needs no other change; set, it is that time.
  std::optional<double> t_settle;
  double settle_fraction = 0.3;   // of the duration, when t_settle is unset
  double record_interval = 0.01;  // s, trajectories.csv rows
  double spacing_uub = 0.5;       // m (CLAIMS C3)
  double lateral_uub = 0.1;       // m
  double min_distance = 5.0;      // m (CLAIMS C6)
  // m: a vehicle farther than this from its formation point r + δ_i, or with any state not
  // finite, has diverged: the run stops there with a diagnostic (docs/model.md §11).
  double divergence_bound = 1000.0;
  // Outputs that must stay within bounds (core/output_bound.hpp; the claim `bounds`).
  std::vector<OutputBound> bounds;
  bool operator==(const MetricsSpec&) const = default;
};

struct Scenario {
  std::string name = "linear";
  double duration = 50.0;  // s
  std::uint64_t seed = 1;
  ReferenceAxisSpec reference_x, reference_y;
  std::vector<VehicleSpec> vehicles;
  TopologySpec topology;
  PlantSpec plant;
  MeasurementSpec measurement;
  ObserverSpec observer;
  ControllerSpec controller;
  TriggerParams trigger;
  ChannelSpec channel;
  IntegratorSpec integrator;
  MetricsSpec metrics;
  // The entries of each registered fault model (core/fault_model.hpp), by its name.
  FaultSpec faults;
  // The values of the parameters the registered families and plants declare, by path
  // (`controller.K1`, `controller.cacc.h`, `plant.tau`; core/parameters.hpp).
  ParameterValues parameters;
  bool operator==(const Scenario&) const = default;
};

// The settle time a run uses: metrics.t_settle when set, else settle_fraction × duration.
inline double settle_time(const Scenario& s) noexcept {
  return s.metrics.t_settle ? *s.metrics.t_settle : s.metrics.settle_fraction * s.duration;
}

// docs/model.md §10.
Scenario linear_scenario();
Scenario linear_queue_scenario();
// `cacc-string` (docs/model.md §13): n vehicles (2..1000) of the linear CACC in a
// predecessor-following chain, the leader perturbed by a speed sinusoid.
Scenario cacc_string_scenario(int n = 8);
std::vector<std::string> builtin_scenario_names();
// A name builtin_scenario() accepts: one of builtin_scenario_names() or cacc-string-N.
bool is_builtin_scenario(const std::string& name);
// Throws InputError naming the known names when `name` is not one.
Scenario builtin_scenario(const std::string& name);
// The scenario's controller family's warnings (ControllerFamily::warnings) for a valid scenario:
// what the commands print on stderr before they run it.
std::vector<std::string> scenario_warnings(const Scenario& s);

// Every out-of-range value, each with its field path and allowed range; empty when valid.
// The topology is built on the way (a random one of 10,000 vehicles costs O(N²) draws);
// `topology`, when given, receives it if it is admissible, so callers need not build it again.
std::vector<std::string> validation_errors(const Scenario& s,
                                           std::optional<Topology>* topology = nullptr);
// Throws InputError listing every problem (including a non-admissible topology).
void validate(const Scenario& s, std::optional<Topology>* topology = nullptr);

}  // namespace platoon::core
