// `lti`: a linear law written as a gain matrix in the scenario, no C++ (docs/model.md §14).
// Vehicle i computes, on each axis, the linear combination L_i = K[i−1] · y_i of what it senses
// and what it receives:
//   y_i = [ r, ṙ, r̈                      the reference (gains only where AVi is pinned, b_i = 1)
//         | q_1, v_1, a_1 | … | q_N, v_N, a_N    one block per vehicle AVs:
//                for s = i its own: q_i = p̃_i − δ_i (the ZOH measurement), v_i, and a_i its
//                  acceleration state (a plant with one, linear-lag) or else its applied u_i;
//                for s ≠ i the newest packet from AVs (gains only where AVi receives AVs's
//                  packets), relative to its own: (p̂_s − δ_s) − q_i at the instant of q_i's
//                  sample and v̂_s − v_i at t, predicted with its input held, and u_s (relative,
//                  so that a link that drops out takes the whole of its terms with it);
//         | g − d_r, ġ, ξ_i ]                 the range sensor's gap to AV(i−1) less the
//                                              standstill offset d_r = δ_{i−1} − δ_i, and its
//                                              rate (x axis, i ≥ 2), and the law's own state;
// and applies ū_i = L_i (controller.lti.rate 0), or integrates it, ξ̇_i = L_i, ū_i = ξ_i (rate 1,
// or per vehicle controller.lti.rates:
// a dynamic law such as ARCH-COMP Platoon's ȧ_i = K x, or a CACC's filter). A packet older than
// controller.lti.timeout drops out (its gains count as 0): how a disconnected mode is written.
// The lateral axis runs the same law (without the gap columns), or none (controller.lti.lateral 0:
// ū_y = 0). controller.lti.h is the time headway of the spacing policy the metrics measure the
// spacing error with (p_{i−1} − p_i − d_r − h v_i, as for the CACC); K must contain it too. Every
// trigger policy, the channel and the faults apply as to any family: the actuator holds ū(t_k)
// between the vehicle's events.
#include "builtin.hpp"
#include "filtered_law.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <complex>
#include <cstdint>
#include <string>

#include "platoon/core/platoon.hpp"

namespace platoon::core {

namespace {

// At most this many in-neighbours of one vehicle may carry nonzero gains: the law's constants
// must fit a vehicle's FamilyConstants (256 bytes).
constexpr int kMaxLinkedSources = 6;
// The closed-loop check (Lti::warnings) solves a dense eigenproblem of about 4N states: up to
// this many vehicles (256 states, well under a second).
constexpr int kMaxCheckedVehicles = 64;

// The columns of a row of K for an N-vehicle platoon.
constexpr int columns_for(int n) noexcept {
  return 3 * (n + 1) + 3;
}

// One vehicle's row of K, compacted to the sources it may read (VehicleModel::constants).
struct LtiGains {
  double reference[3] = {0, 0, 0};
  double own[3] = {0, 0, 0};
  double gap[2] = {0, 0};
  double xi = 0;
  double neighbour[kMaxLinkedSources][3] = {};
  double d_r = 0;      // δ_{i−1,x} − δ_{i,x}
  double timeout = 0;  // s
  double h = 0;        // the time headway the metrics subtract (controller.lti.h)
  std::int16_t slot[kMaxLinkedSources] = {};  // index into VehicleModel::in
  std::int8_t linked = 0;                     // entries of neighbour[] and slot[] in use
  std::int8_t acceleration = -1;              // the plant's acceleration slot, or −1
  bool rate = false, lateral = true;
};
static_assert(sizeof(LtiGains) <= FamilyConstants::kCapacity);
const LtiGains& gains_of(const VehicleModel& m) noexcept {
  return m.constants.get<LtiGains>();
}

using K = ParameterKind;
constexpr Parameter kParameters[] = {
    {"K",
     K::matrix,
     {0.0},
     -1e6,
     1e6,
     false,
     false,
     "",
     "gains: a row per vehicle over r, r', r''; q, v, a of AV1 .. AVN; gap, gap rate, xi "
     "(docs/model.md §14)"},
    {"rate", K::integer, {0.0}, 0, 1, false, false, "", "1: the law gives u' (u = xi); 0: u"},
    {"rates",
     K::matrix,
     {0.0},
     0,
     1,
     false,
     false,
     "",
     "per vehicle, in place of rate: one row [r_1, .., r_N] of 0 and 1"},
    {"timeout",
     K::number,
     {1e9},
     0,
     1e9,
     false,
     false,
     "s",
     "a packet older than this drops out of the law (its gains count as 0; 0 under "
     "continuous: the links that are up)"},
    {"lateral", K::integer, {1.0}, 0, 1, false, false, "", "1: the same law laterally; 0: none"},
    {"h",
     K::number,
     {0.0},
     0,
     100,
     false,
     false,
     "s",
     "the time headway of the spacing policy the metrics use (write it into K as well)"},
};
constexpr ParameterBlock kBlocks[] = {{"controller", "lti", kParameters}};

// What column c of a row reads, for messages: "the reference's r'", "AV2's v", "the gap rate".
std::string column_meaning(int c, int n) {
  static constexpr const char* kRef[] = {"r", "r'", "r''"};
  static constexpr const char* kVehicle[] = {"q", "v", "a"};
  static constexpr const char* kTail[] = {"gap", "gap rate", "xi"};
  if (c < 3) return std::string("the reference's ") + kRef[c];
  if (c < 3 * (n + 1))
    return "AV" + std::to_string(c / 3) + "'s " + kVehicle[c % 3] +
           (c % 3 < 2 ? " (relative)" : "");
  return std::string("its own ") + kTail[c - 3 * (n + 1)];
}

std::string entry_path(int r, int c) {
  std::string p = "controller.lti.K[";  // appended piecewise: GCC 12's -Wrestrict
  p += std::to_string(r);
  p += "][";
  p += std::to_string(c);
  p += ']';
  return p;
}

class Lti final : public ControllerFamily {
 public:
  std::string_view name() const noexcept override { return "lti"; }
  std::string_view summary() const noexcept override {
    return "a linear law from the scenario: u = K y (or u' = K y) over the reference, own and "
           "received states, the gap sensor (controller.lti.K)";
  }
  std::string_view example_scenario() const noexcept override { return "lti-cacc"; }
  std::span<const ParameterBlock> parameter_blocks() const noexcept override { return kBlocks; }
  std::string plant_mismatch(const PlantModel&) const override { return ""; }

  std::vector<std::string> validation_errors(const Scenario& s,
                                             const Topology* topology) const override {
    std::vector<std::string> errors;
    const Matrix& k = s.parameters.matrix("controller.lti.K");
    const int n = static_cast<int>(s.vehicles.size());
    const int cols = columns_for(n);
    const std::string layout =
        " (a row per vehicle; columns r, r', r'', then q, v, a of each of "
        "AV1 .. AV" +
        std::to_string(n) + ", then gap, gap rate, xi: docs/model.md §14)";
    if (k.empty()) {
      errors.push_back("controller.lti.K: controller.family lti needs its gain matrix, " +
                       std::to_string(n) + " x " + std::to_string(cols) + layout);
      return errors;
    }
    if (k.rows != n || k.cols != cols) {
      errors.push_back("controller.lti.K: must be " + std::to_string(n) + " x " +
                       std::to_string(cols) + " for " + std::to_string(n) + " vehicles" + layout +
                       ", got " + std::to_string(k.rows) + " x " + std::to_string(k.cols));
      return errors;
    }
    if (s.observer.innovation != Innovation::own)
      errors.push_back(
          "observer.innovation: controller.family lti reads its own sampled position as q_i, so "
          "it must be own, got " +
          std::string(to_string(s.observer.innovation)));
    const double timeout = s.parameters.number("controller.lti.timeout");
    bool any_link_gain = false;
    for (int r = 0; r < n; ++r)
      for (int c = 3; c < 3 * (n + 1); ++c)
        any_link_gain = any_link_gain || (k(r, c) != 0.0 && c / 3 != r + 1);
    // Under `continuous` a connected link's packet is from the instant itself (0 old), so a
    // timeout of 0 keeps exactly the links that are up.
    const TriggerPolicy* policy = trigger_policies().find(s.trigger.policy);
    const bool continuous = policy != nullptr && policy->continuous();
    if (any_link_gain && std::isfinite(s.channel.delay) && timeout <= s.channel.delay &&
        !(continuous && timeout == 0.0))
      errors.push_back(
          "controller.lti.timeout: must exceed channel.delay = " + number_text(s.channel.delay) +
          " s (every packet would arrive older than the timeout, and no link would "
          "ever count), got " +
          number_text(timeout));
    const Matrix& rates = s.parameters.matrix("controller.lti.rates");
    if (!rates.empty() && (rates.rows != 1 || rates.cols != n)) {
      errors.push_back("controller.lti.rates: must be one row of " + std::to_string(n) +
                       " entries (0 or 1 per vehicle), got " + std::to_string(rates.rows) + " x " +
                       std::to_string(rates.cols));
      return errors;
    }
    for (int c = 0; c < rates.cols; ++c)
      if (rates(0, c) != 0.0 && rates(0, c) != 1.0)
        errors.push_back("controller.lti.rates[0][" + std::to_string(c) +
                         "]: must be 0 or 1, got " + number_text(rates(0, c)));
    for (int r = 0; r < n && errors.size() < 20; ++r) {
      const int id = r + 1;
      const bool rate = rate_of(s, r);
      int linked = 0;
      for (int source = 1; source <= n; ++source) {
        if (source == id) continue;
        bool any = false;
        for (int e = 0; e < 3; ++e) any = any || k(r, 3 * source + e) != 0.0;
        if (!any) continue;
        ++linked;
        if (topology && !receives(*topology, id, source)) {
          int c = 3 * source;
          while (k(r, c) == 0.0) ++c;
          errors.push_back(entry_path(r, c) + ": AV" + std::to_string(id) + "'s gain on " +
                           column_meaning(c, n) + ", but AV" + std::to_string(id) +
                           " does not receive AV" + std::to_string(source) +
                           "'s packets (topology): must be 0, got " + number_text(k(r, c)));
        }
      }
      if (linked > kMaxLinkedSources)
        errors.push_back("controller.lti.K[" + std::to_string(r) + "]: AV" + std::to_string(id) +
                         " has gains on " + std::to_string(linked) + " other vehicles; at most " +
                         std::to_string(kMaxLinkedSources) + " are supported");
      for (int c = 0; c < 3; ++c)
        if (k(r, c) != 0.0 && topology && !topology->pinned(id)) {
          errors.push_back(entry_path(r, c) + ": AV" + std::to_string(id) + "'s gain on " +
                           column_meaning(c, n) + ", but AV" + std::to_string(id) +
                           " is not pinned to the reference (topology): must be 0, got " +
                           number_text(k(r, c)));
          break;
        }
      for (int c = 3 * (n + 1); c < 3 * (n + 1) + 2; ++c)
        if (k(r, c) != 0.0 && id == 1) {
          errors.push_back(entry_path(r, c) + ": AV1 has no predecessor whose gap it senses: " +
                           "must be 0, got " + number_text(k(r, c)));
          break;
        }
      if (k(r, cols - 1) != 0.0 && !rate)
        errors.push_back(entry_path(r, cols - 1) +
                         ": a gain on the law's own state xi needs the rate form "
                         "(controller.lti.rate or rates 1; the static law has no state): must be "
                         "0, got " +
                         number_text(k(r, cols - 1)));
    }
    return errors;
  }

  // Under `continuous` ū_i is evaluated before the packets carry the senders' new u: a static
  // row may read no input (own or received), or ū would be an algebraic loop. A rate row's
  // ū_i = ξ_i is a state, so what its law L_i reads is free.
  std::string continuous_mismatch(const Scenario& s) const override {
    const Matrix& k = s.parameters.matrix("controller.lti.K");
    const int n = static_cast<int>(s.vehicles.size());
    if (k.rows != n || k.cols != columns_for(n)) return "";  // validation_errors says why
    const PlantModel* plant = plant_models().find(s.plant.kind);
    const bool own_is_input = plant == nullptr || plant->acceleration_slot() < 0;
    for (int r = 0; r < n; ++r) {
      if (rate_of(s, r)) continue;
      for (int source = 1; source <= n; ++source) {
        const int c = 3 * source + 2;
        if (k(r, c) == 0.0 || (source == r + 1 && !own_is_input)) continue;
        return entry_path(r, c) + ": under trigger.policy continuous AV" + std::to_string(r + 1) +
               "'s static law may not read " + column_meaning(c, n) +
               ", an applied input (the law would be an algebraic loop): must be 0, or the row "
               "in the rate form (controller.lti.rates), got " +
               number_text(k(r, c));
      }
    }
    return "";
  }

  // The x axis's closed loop with every link up, no hold and no delay, the plant linearised at
  // each vehicle's start (its Jacobian by central differences, exact for a linear plant): a
  // warning when an eigenvalue has a real part ≥ −1e-9 (a drifting or diverging formation).
  std::vector<std::string> warnings(const Scenario& s) const override {
    std::vector<std::string> out;
    // Under `continuous` a connected link is never old, so a timeout only delays the drop of a
    // link a fault takes down (ARCH-COMP's switching late by it).
    const TriggerPolicy* policy = trigger_policies().find(s.trigger.policy);
    const double timeout = s.parameters.number("controller.lti.timeout");
    if (policy != nullptr && policy->continuous() && timeout > 0.0 && !s.faults.empty())
      out.push_back("controller.lti.timeout: " + number_text(timeout) +
                    " s under trigger.policy continuous: a link a fault takes down still counts "
                    "for that long (its last packet, predicted); 0 drops it at once");
    for (std::string& w : closed_loop_warnings(s)) out.push_back(std::move(w));
    return out;
  }

  // The x axis's closed loop (the comment above warnings()).
  std::vector<std::string> closed_loop_warnings(const Scenario& s) const {
    const int n = static_cast<int>(s.vehicles.size());
    if (n > kMaxCheckedVehicles) return {};
    const PlatoonModel pm = build_platoon(s);
    const PlantModel& plant = plant_of(pm.vehicles.front());
    const int np = plant.size();
    // The states: each vehicle's plant entries, then ξ where the vehicle is in the rate form.
    std::vector<int> first(static_cast<std::size_t>(n) + 1, 0);
    for (int i = 0; i < n; ++i)
      first[static_cast<std::size_t>(i) + 1] =
          first[static_cast<std::size_t>(i)] + np +
          (gains_of(pm.vehicles[static_cast<std::size_t>(i)]).rate ? 1 : 0);
    const int states = first.back();
    const auto at = [&](int i, int k) { return first[static_cast<std::size_t>(i)] + k; };
    // L = Cx X + Cu u on the x axis (the reference's terms are inputs: left out).
    Eigen::MatrixXd Cx = Eigen::MatrixXd::Zero(n, states), Cu = Eigen::MatrixXd::Zero(n, n);
    Eigen::MatrixXd Jx = Eigen::MatrixXd::Zero(states, states),
                    Ju = Eigen::MatrixXd::Zero(states, n);
    for (int i = 0; i < n; ++i) {
      const VehicleModel& m = pm.vehicles[static_cast<std::size_t>(i)];
      const LtiGains& g = gains_of(m);
      const auto rel = [&](int j, int k, double c) {  // c (x_j[k] − x_i[k])
        Cx(i, at(j, k)) += c;
        Cx(i, at(i, k)) -= c;
      };
      Cx(i, at(i, slot::p)) += g.own[0];
      Cx(i, at(i, slot::v)) += g.own[1];
      if (g.acceleration >= 0)
        Cx(i, at(i, g.acceleration)) += g.own[2];
      else
        Cu(i, i) += g.own[2];
      if (i > 0) {
        rel(i - 1, slot::p, g.gap[0]);
        rel(i - 1, slot::v, g.gap[1]);
      }
      if (g.rate) Cx(i, at(i, np)) += g.xi;
      for (int k = 0; k < g.linked; ++k) {
        const int j = m.in[static_cast<std::size_t>(g.slot[k])].j - 1;
        rel(j, slot::p, g.neighbour[k][0]);
        rel(j, slot::v, g.neighbour[k][1]);
        Cu(i, j) += g.neighbour[k][2];
      }
      // The plant's Jacobian at the start, u = 0.
      const HeldInputs held = ::platoon::core::initial_held(pm, s, i);
      const StateVector x0 = ::platoon::core::initial_state(pm, s, i, held);
      for (int c = 0; c <= np; ++c) {  // c = np: the input
        double plus[kMaxAxisStride], minus[kMaxAxisStride], xp[kMaxAxisStride], xm[kMaxAxisStride];
        for (int k = 0; k < np; ++k) xp[k] = xm[k] = x0[static_cast<std::size_t>(k)];
        const double h = 1e-6 * (c < np ? std::max(1.0, std::fabs(xp[c])) : 1.0);
        double up = 0.0, um = 0.0;
        if (c < np) {
          xp[c] += h;
          xm[c] -= h;
        } else {
          up = h, um = -h;
        }
        plant.rhs(m.plant, 0, xp, up, 0.0, plus);
        plant.rhs(m.plant, 0, xm, um, 0.0, minus);
        for (int k = 0; k < np; ++k) {
          const double d = (plus[k] - minus[k]) / (2 * h);
          if (c < np)
            Jx(at(i, k), at(i, c)) = d;
          else
            Ju(at(i, k), i) = d;
        }
      }
    }
    // u = Px X + Pu u: ξ_i in the rate form, L_i in the static form.
    Eigen::MatrixXd Px = Cx, Pu = Cu;
    for (int i = 0; i < n; ++i)
      if (gains_of(pm.vehicles[static_cast<std::size_t>(i)]).rate) {
        Px.row(i).setZero();
        Px(i, at(i, np)) = 1.0;
        Pu.row(i).setZero();
      }
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
    const Eigen::FullPivLU<Eigen::MatrixXd> loop(I - Pu);
    if (!loop.isInvertible())
      return {
          "controller.lti.K: the static rows' inputs depend on each other without a solution "
          "(I - K_u is singular over the a and u columns): the law is an algebraic loop"};
    const Eigen::MatrixXd U = loop.solve(Px);  // u = U X
    Eigen::MatrixXd A = Jx + Ju * U;
    for (int i = 0; i < n; ++i)
      if (gains_of(pm.vehicles[static_cast<std::size_t>(i)]).rate)
        A.row(at(i, np)) = Cx.row(i) + Cu.row(i) * U;  // ξ̇ = L
    // A state that nothing moves and nothing reads (an lti plant's padding, x3 and x4 of a
    // 2-state A) is no part of the loop: its eigenvalue 0 is left out.
    std::vector<int> kept;
    for (int k = 0; k < states; ++k)
      if (!(A.row(k).isZero(0.0) && A.col(k).isZero(0.0))) kept.push_back(k);
    const Eigen::MatrixXd Ak = A(kept, kept);
    const Eigen::EigenSolver<Eigen::MatrixXd> eig(Ak);
    if (eig.info() != Eigen::Success) return {};
    int worst = 0;
    const int loop_states = static_cast<int>(kept.size());
    for (int k = 1; k < loop_states; ++k)
      if (eig.eigenvalues()[k].real() > eig.eigenvalues()[worst].real()) worst = k;
    const std::complex<double> lambda = eig.eigenvalues()[worst];
    if (lambda.real() < -1e-9) return {};
    const Eigen::VectorXcd v = eig.eigenvectors().col(worst);
    int big_kept = 0;
    for (int k = 1; k < loop_states; ++k)
      if (std::abs(v[k]) > std::abs(v[big_kept])) big_kept = k;
    const int big = kept[static_cast<std::size_t>(big_kept)];
    int vehicle = 0;
    while (first[static_cast<std::size_t>(vehicle) + 1] <= big) ++vehicle;
    const int entry = big - first[static_cast<std::size_t>(vehicle)];
    const std::string what = entry < np ? std::string(plant.entry_name(entry)) : std::string("xi");
    return {
        "controller.lti.K: the closed loop with every link up, no hold and no delay (x axis, "
        "the plant linearised at the start) is not Hurwitz: eigenvalue " +
        number_text(lambda.real()) + (lambda.imag() >= 0 ? " + " : " - ") +
        number_text(std::fabs(lambda.imag())) + "i, mostly AV" + std::to_string(vehicle + 1) +
        "'s " + what + ": the formation drifts or diverges along it (docs/model.md §14)"};
  }

  void configure(const Scenario& s, VehicleModel& m) const override {
    const Matrix& k = s.parameters.matrix("controller.lti.K");
    const int n = static_cast<int>(s.vehicles.size());
    const int r = m.id - 1;
    LtiGains g;
    for (int e = 0; e < 3; ++e) {
      g.reference[e] = k(r, e);
      g.own[e] = k(r, 3 * m.id + e);
    }
    g.gap[0] = k(r, 3 * (n + 1));
    g.gap[1] = k(r, 3 * (n + 1) + 1);
    g.xi = k(r, 3 * (n + 1) + 2);
    for (std::size_t l = 0; l < m.in.size(); ++l) {
      const int source = m.in[l].j;
      double row[3];
      bool any = false;
      for (int e = 0; e < 3; ++e) any = (row[e] = k(r, 3 * source + e)) != 0.0 || any;
      if (!any) continue;  // validation has bounded the count of the others
      for (int e = 0; e < 3; ++e) g.neighbour[g.linked][e] = row[e];
      g.slot[g.linked++] = static_cast<std::int16_t>(l);
    }
    g.d_r = m.id > 1 ? s.vehicles[static_cast<std::size_t>(m.id - 2)].delta[0] - m.delta[0] : 0.0;
    g.timeout = s.parameters.number("controller.lti.timeout");
    g.h = s.parameters.number("controller.lti.h");
    g.acceleration = static_cast<std::int8_t>(plant_of(m).acceleration_slot());
    g.rate = rate_of(s, r);
    g.lateral = s.parameters.number("controller.lti.lateral") == 1.0;
    m.constants.emplace(g);
  }

  int axis_stride(const VehicleModel& m) const noexcept override {
    return plant_of(m).size() + 1;  // the plant's entries, then ξ
  }
  // The x axis's law() with every link up: under `continuous` (timeout 0) a packet is the
  // sender's true state at the instant, so the prediction is the identity.
  std::optional<LinearLaw> linear_law(const VehicleModel& m) const override {
    const LtiGains& g = gains_of(m);
    LinearLaw law;
    for (int e = 0; e < 3; ++e) law.reference[e] = g.reference[e], law.own[e] = g.own[e];
    law.gap[0] = g.gap[0];
    law.gap[1] = g.gap[1];
    law.d_r = g.d_r;
    law.xi = g.xi;
    law.rate = g.rate;
    law.link_hold = g.timeout;
    law.link_hold_key = "controller.lti.timeout";
    law.lateral = g.lateral;
    for (int k = 0; k < g.linked; ++k) {
      LinearLink link;
      link.source = m.in[static_cast<std::size_t>(g.slot[k])].j;
      for (int e = 0; e < 3; ++e) link.gains[e] = g.neighbour[k][e];
      law.links.push_back(link);
    }
    return law;
  }
  EntryName entry_name(const VehicleModel&, int) const noexcept override { return {"xi"}; }
  bool senses_gap() const noexcept override { return true; }
  // The spacing error of metrics, C3 and C7 subtracts h v_i (ControllerFamily::headway); the law
  // itself is K's alone.
  double headway(const VehicleModel& m) const noexcept override { return gains_of(m).h; }

  void initial_state(const PlatoonModel& pm, const Scenario& s, int index, const HeldInputs&,
                     double* x) const override {
    initial_plant_and_filter(pm, s, index, x);  // ξ(0) = 0
  }

  void rhs(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
           TimeTermsCache& tt, double t, const double* x, double* dx) const noexcept override {
    tt.update_disturbance(m.plant, t);
    const PlantModel& plant = plant_of(m);
    const LtiGains& g = gains_of(m);
    const int stride = m.axis_stride();
    for (int a = 0; a < kAxes; ++a) {
      plant.rhs(m.plant, a, x + a * stride, in.u[a], tt.disturbance(a), dx + a * stride);
      dx[a * stride + stride - 1] = g.rate && active(g, a) ? law(m, ref, in, t, x, a) : 0.0;
    }
  }

  void control(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
               double t, const double* x, AxisTerms terms[2]) const noexcept override {
    const LtiGains& g = gains_of(m);
    const int stride = m.axis_stride();
    for (int a = 0; a < kAxes; ++a) {
      AxisTerms& at = terms[a];
      at = AxisTerms{};
      const ReferenceSample r = ref.at(t, a);
      // Logged errors: to the formation point r + δ_i (trajectories.csv z1, z2).
      at.d = {r.p + m.delta[a], r.v};
      at.z1 = at.d.q - in.p_meas[a];
      at.z2 = r.v - x[a * stride + slot::v];
      if (!active(g, a)) continue;
      at.u_bar = g.rate ? x[a * stride + stride - 1] : law(m, ref, in, t, x, a);
    }
  }

  // Rate form: u̇̂ = ξ̇ = L exactly. Static form: by a difference of ū along one explicit Euler
  // step of the vehicle's state, the held values fixed (as the CACC's, docs/model.md §9).
  void control_derivative(const VehicleModel& m, const ReferenceTrajectory& ref,
                          const HeldInputs& in, double t, const double* x, const AxisTerms terms[2],
                          double h, double u_dot[2]) const noexcept override {
    const LtiGains& g = gains_of(m);
    if (g.rate) {
      for (int a = 0; a < kAxes; ++a) u_dot[a] = active(g, a) ? law(m, ref, in, t, x, a) : 0.0;
      return;
    }
    euler_control_derivative(*this, m, ref, in, t, x, terms, h, u_dot);
  }

 private:
  // Vehicle index r's form: controller.lti.rates[0][r] when given, else controller.lti.rate.
  static bool rate_of(const Scenario& s, int r) {
    const Matrix& rates = s.parameters.matrix("controller.lti.rates");
    if (!rates.empty() && r < rates.cols) return rates(0, r) == 1.0;
    return s.parameters.number("controller.lti.rate") == 1.0;
  }
  static bool receives(const Topology& topology, int id, int source) {
    for (int j : topology.in_neighbours(id))
      if (j == source) return true;
    return false;
  }
  static bool active(const LtiGains& g, int axis) noexcept { return axis == 0 || g.lateral; }

  // L = K[i−1] · y on one axis (the header's y).
  static double law(const VehicleModel& m, const ReferenceTrajectory& ref, const HeldInputs& in,
                    double t, const double* x, int a) noexcept {
    const LtiGains& g = gains_of(m);
    const int stride = m.axis_stride();
    const double* xa = x + a * stride;
    const ReferenceSample r = ref.at(t, a);
    double l = g.reference[0] * r.p + g.reference[1] * r.v + g.reference[2] * r.a;
    const double own_a = g.acceleration >= 0 ? xa[g.acceleration] : in.u[a];
    const double q = in.p_meas[a] - m.delta[a];
    l += g.own[0] * q + g.own[1] * xa[slot::v] + g.own[2] * own_a;
    if (a == 0) l += g.gap[0] * (in.gap - g.d_r) + g.gap[1] * in.gap_rate;
    l += g.xi * xa[stride - 1];
    for (int k = 0; k < g.linked; ++k) {
      const std::size_t s = static_cast<std::size_t>(g.slot[k]);
      const Packet& pk = in.neighbours[s];
      if (t - pk.t_s > g.timeout) continue;  // the link is down: its gains drop out
      // The relative position at the own sample's instant, which q_i is from (predicted to t, a
      // moving platoon's relative position would be off by v_i (t − t_meas)); the relative speed
      // at t, as the own speed is.
      double p, v, p_at_t;  // p at t_meas; v at t (p_at_t is not used)
      predict_neighbour(pk, a, in.t_meas, p, v);
      predict_neighbour(pk, a, t, p_at_t, v);
      l += g.neighbour[k][0] * ((p - m.in[s].delta[a]) - q) +
           g.neighbour[k][1] * (v - xa[slot::v]) + g.neighbour[k][2] * pk.u[a];
    }
    return l;
  }
};

}  // namespace

std::unique_ptr<ControllerFamily> make_lti_controller() {
  return std::make_unique<Lti>();
}

}  // namespace platoon::core
