#pragma once
// The vehicle types every controller family, plant, integrator, sink and claim shares
// (docs/architecture.md, "State and models"): the const VehicleModel, the values a vehicle holds
// between events, the packet, the state vector. Nothing here belongs to one family: a family's
// own per-vehicle constants live in VehicleModel::constants, typed by the family, and its state
// entries follow the plant's in each axis block, named by the family
// (ControllerFamily::entry_name, state_name below).
#include <array>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <new>
#include <string>
#include <type_traits>
#include <vector>

#include "platoon/core/plant.hpp"
#include "platoon/core/reference.hpp"

namespace platoon::core {

inline constexpr int kAxes = 2;

// The first two entries of every axis block are the plant's position and velocity
// (plant_model.hpp): sinks, metrics and claims read them for every plant and family.
namespace slot {
inline constexpr int p = 0, v = 1;
}

// The capacity of an axis block (a plant's entries plus its family's) and of a vehicle's state:
// a fixed size keeps every state allocation-free. build_platoon refuses a family whose layout
// does not fit.
inline constexpr int kMaxAxisStride = 15;
inline constexpr int kMaxStateSize = kAxes * kMaxAxisStride;
using StateVector = std::array<double, kMaxStateSize>;

// a_ij = 1: this vehicle receives vehicle j's packets.
struct NeighbourLink {
  int j = 0;                 // sender's node id (1..N)
  double delta[2] = {0, 0};  // δ_j
};

class ControllerFamily;
class PlantModel;

// A controller family's per-vehicle constants (the paper's gains and RBF network, the CACC's
// gains): one block of fixed size inside VehicleModel, so a family reads them at a fixed offset
// as it would a member, and copying a model copies them. The family writes them in configure()
// (ControllerFamily) with emplace<T>() and reads them with get<T>(); T must be trivially
// copyable and fit kCapacity (both checked at compile time).
class FamilyConstants {
 public:
  static constexpr std::size_t kCapacity = 256, kAlignment = 16;

  template <class T>
  T& emplace(const T& value = T{}) noexcept {
    static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>,
                  "a family's constants are copied with the model: plain data only");
    static_assert(sizeof(T) <= kCapacity && alignof(T) <= kAlignment,
                  "a family's constants must fit FamilyConstants::kCapacity");
    tag_ = &tag<T>;
    return *::new (static_cast<void*>(bytes_)) T(value);
  }
  // @pre holds<T>() (asserted in debug builds).
  template <class T>
  const T& get() const noexcept {
    assert(holds<T>());
    return *std::launder(reinterpret_cast<const T*>(bytes_));
  }
  template <class T>
  T& get() noexcept {
    assert(holds<T>());
    return *std::launder(reinterpret_cast<T*>(bytes_));
  }
  template <class T>
  bool holds() const noexcept {
    return tag_ == &tag<T>;
  }

 private:
  template <class T>
  static inline const char tag = 0;  // one address per type: what holds() compares
  const void* tag_ = nullptr;
  alignas(kAlignment) unsigned char bytes_[kCapacity] = {};
};

struct VehicleModel {
  int id = 1;  // node id (AV<id>)
  // The registered implementations this vehicle runs (controller_family.hpp, plant_model.hpp)
  // and its layout, entries per axis block (the plant's, then the family's): build_platoon sets
  // them; a model without them cannot run.
  const ControllerFamily* controller = nullptr;
  const PlantModel* plant_model = nullptr;
  int stride = 0;
  PlantParams plant;
  FamilyConstants constants;      // the family's (configure() writes them)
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
  int axis_stride() const noexcept { return stride; }
  int state_size() const noexcept { return kAxes * stride; }
};

// A vehicle's plant. Inline: a family's right-hand side asks for it at every evaluation.
inline const PlantModel& plant_of(const VehicleModel& m) noexcept {
  assert(m.plant_model != nullptr);
  return *m.plant_model;
}

// The name of state entry j of vehicle m ("v_hat_x", "W_hat_y[2]", "a_x", "xi_y"), from its
// plant (the first entries of each axis block) and its family (the rest), for diagnostics.
std::string state_name(const VehicleModel& m, int j);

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
  double t_meas = 0;  // s: the sample instant p_meas is from (a withheld sample keeps the older)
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

// A desired trajectory on one axis: position and speed.
struct Desired {
  double q = 0.0, qdot = 0.0;
};

// What a family's control law reports on one axis at (t, x) (ControllerFamily::control): the
// ideal continuous control ū, the error terms the sinks log (z1: the tracking or spacing error,
// z2: its rate; trajectories.csv, C3) and the desired trajectory d. `scratch` is the family's
// own: intermediate results at the same (t, x) that its control_derivative may reuse (the
// paper's keeps α, Ŵᵀ Ψ, tanh(z2/ε) and Ψ there). Deliberately not zeroed: value-initialising
// it cost a `rep stos` (~3 % of a run) on every evaluation.
inline constexpr int kTermScratch = 11;  // with d, z1, z2, u_bar: 128 bytes, two cache lines
struct AxisTerms {
  Desired d;
  double z1 = 0, z2 = 0;
  double u_bar = 0;
  std::array<double, kTermScratch> scratch;
};

}  // namespace platoon::core
