// A certified minimum inter-event time for `event` on a linear loop (docs/certification.md, "A
// certified minimum inter-event time"), with `verify --certify`.
//
// The loop: static laws ū_i = L_i x on each vehicle's own sensors and the reference (no
// packets: between the sender's events a packet is a prediction), exact samples, no fault.
// At a sample instant t_j the law sees the true state, so ū_i(t_j) = L_i x(t_j). Vehicle i
// applies u_i = ū_i(t_k) from its last event t_k until the first sample instant where
// |ū_i(t_j) − u_i| ≥ s_σ|u_i| + s_D. Written u_i = L_i x + e_i, the hold error obeys
//   |e_i(t)| ≤ |ū_i(t_k) − ū_i(t_j)| + |L_i x(t_j) − L_i x(t)| < s_σ U_i + s_D + D_i T,
// t_j the last sample instant, U_i ≥ |L_i x| and D_i ≥ |d(L_i x)/dt| over the reachable set.
// So: assume |e_i| ≤ E_i, enclose the loop ẋ = A x + B (r̈, e) with e in that box, read U_i and
// D_i off the enclosure, and where s_σ U_i + s_D + D_i T < E_i for every i the assumption holds
// for all time (at the first instant it failed, the enclosure up to it would give a smaller
// value: a contradiction). Else enlarge E and try again. Then an event of vehicle i needs
// |ū_i(t_{k+1}) − ū_i(t_k)| ≥ s_D with |ū_i(t_{k+1}) − ū_i(t_k)| ≤ D_i (t_{k+1} − t_k), and
// intervals are whole sample periods: t_{k+1} − t_k ≥ T·ceil(s_D/(D_i T)).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "arb_matrix.hpp"
#include "event_zeno.hpp"
#include "loop_assembly.hpp"
#include "platoon/core/error.hpp"
#include "platoon/core/trigger_policy.hpp"

namespace platoon::proofs {

namespace {

using arb::Ball;
using arb::kPrec;
using namespace loop;  // NOLINT: the assembly's pieces, internal to this library

// How many times the hold errors' box may be enlarged before the bound is said not to close.
constexpr int kMaxIterations = 12;

// "" or why the loop is not the one the header's argument covers.
std::string refusal(const core::Scenario& s, const core::PlatoonModel& pm, const Layout& L,
                    double a_lo, double a_hi) {
  for (std::size_t i = 0; i < L.laws.size(); ++i) {
    const core::LinearLaw& law = L.laws[i];
    const int id = static_cast<int>(i) + 1;
    if (law.rate)
      return fmt::format(
          "AV{}'s law is in the rate form (u = xi, xi' = L integrates the positions sampled "
          "between events): certified under `event` for static laws",
          id);
    if (!law.links.empty())
      return fmt::format(
          "AV{}'s law reads AV{}'s packets, predictions between the sender's events: certified "
          "under `event` for laws on a vehicle's own sensors and the reference",
          id, law.links.front().source);
    if (law.lateral)
      return fmt::format(
          "AV{}'s law runs on the lateral axis too, whose events an x-axis bound does not cover",
          id);
    if (law.reference[2] != 0.0 && !(a_lo == 0.0 && a_hi == 0.0))
      return fmt::format(
          "AV{}'s law reads the reference's acceleration, which jumps where its segments meet", id);
    if (pm.vehicles[i].plant.rate_limit)
      return "plant.rate_limit: a rate-limited command is not the law's: set false";
  }
  if (s.measurement.zeta_bar != 0.0)
    return "measurement.zeta_bar: noisy samples are not the loop's state: set 0";
  if (!s.faults.empty()) return "faults: certified under `event` without faults";
  return "";
}

// A row over the states (the first S entries of a Row) as a 1 × S ball matrix.
arb::Matrix row_matrix(const Row& row, std::size_t S) {
  arb::Matrix m(1, static_cast<slong>(S));
  for (std::size_t k = 0; k < S; ++k) arb_set(m.at(0, static_cast<slong>(k)), row[k].get());
  return m;
}

OutputBound output_row(const arb::Matrix& cx, const arb::Matrix& T, double end) {
  const arb::Matrix cz = arb::product(cx, T);  // y = c x = (c T) z
  OutputBound ob;
  ob.c.resize(cz.cols());
  ob.c_radius.resize(cz.cols());
  for (slong k = 0; k < cz.cols(); ++k) arb::mid_rad(cz.at(0, k), ob.c[k], ob.c_radius[k]);
  ob.end = end;
  return ob;
}

}  // namespace

std::optional<CertifiedZenoBound> certified_event_bound(const core::Scenario& s, double step) {
  if (!(step > 0)) return std::nullopt;  // computed with `verify --certify` only
  const arb::ThreadCacheCleanup cleanup;
  CertifiedZenoBound out;
  const auto refuse = [&](std::string why) {
    out.not_certifiable = std::move(why);
    return out;
  };
  const core::PlatoonModel pm = core::build_platoon(s);
  Layout L;
  double a_lo = 0.0, a_hi = 0.0;
  if (std::string why = layout_of(s, pm, L); !why.empty()) return refuse(why);
  if (std::string why = acceleration_box(s.reference_x, a_lo, a_hi); !why.empty())
    return refuse(why);
  if (std::string why = refusal(s, pm, L, a_lo, a_hi); !why.empty()) return refuse(why);

  const std::size_t n = pm.vehicles.size(), S = L.states;
  LinearReachProblem problem;
  problem.name = s.name;
  problem.duration = s.duration;
  problem.schedule = {ModeSwitch{0.0, 0}};
  problem.steps = grid_steps(s.duration, step, problem.schedule);
  if (problem.steps == 0)
    return refuse(fmt::format("duration {:g} s has no grid of step {:g} s", s.duration, step));
  const slong Sl = static_cast<slong>(S);
  arb::Matrix A(Sl, Sl), B(Sl, static_cast<slong>(1 + n));
  std::vector<Row> u_rows;
  std::string why;
  assemble(pm, L, {}, A, B, u_rows, why, true);
  if (!why.empty()) return refuse(why);
  const arb::Matrix T = to_relative(L, 1), T_inv = to_relative(L, -1);
  LinearMode mode;
  mode.name = "every vehicle held";
  split(arb::product(T_inv, arb::product(A, T)), mode.A, mode.A_radius);
  split(arb::product(T_inv, B), mode.B, mode.B_radius);
  problem.modes.push_back(std::move(mode));
  const arb::Matrix z0 = arb::product(T_inv, initial_state(s, pm, L));
  problem.x0_lo = problem.x0_hi = Eigen::VectorXd::Zero(Sl);
  for (slong k = 0; k < Sl; ++k) {
    problem.x0_lo[k] = arb::lower(z0.at(k, 0));
    problem.x0_hi[k] = arb::upper(z0.at(k, 0));
  }
  // Per vehicle two outputs: L_i x (U_i) and L_i A x, the state part of d(L_i x)/dt; the input
  // part L_i B (r̈, e) is bounded from the boxes (f_i).
  std::vector<arb::Matrix> feed;
  for (std::size_t i = 0; i < n; ++i) {
    const arb::Matrix Li = row_matrix(u_rows[i], S);
    problem.outputs.push_back(output_row(Li, T, s.duration));
    problem.outputs.back().name = fmt::format("u{}", i + 1);
    problem.outputs.push_back(output_row(arb::product(Li, A), T, s.duration));
    problem.outputs.back().name = fmt::format("du{}", i + 1);
    feed.push_back(arb::product(Li, B));
  }
  const Ball s_sigma = decimal(s.trigger.s_sigma), s_D = decimal(s.trigger.s_D),
             Ts = decimal(s.measurement.T);
  const double a_max = std::max(std::fabs(a_lo), std::fabs(a_hi));
  std::vector<double> E(n, 1.5 * arb::upper(s_D.get())), D(n, 0.0), U(n, 0.0);
  int iterations = 0;
  std::size_t open_at = 0;  // the first vehicle whose box did not close, for the message
  for (bool closed = false; !closed; ++iterations) {
    if (iterations == kMaxIterations)
      return refuse(fmt::format(
          "the hold errors' bound does not close in {} enclosures (AV{}'s box reached |e| <= "
          "{:.4g}): s_sigma, s_D or T too large for this loop's gain from the hold error to u",
          kMaxIterations, open_at + 1, E[open_at]));
    problem.w_lo.resize(static_cast<Eigen::Index>(1 + n));
    problem.w_hi.resize(static_cast<Eigen::Index>(1 + n));
    problem.w_lo[0] = a_lo;
    problem.w_hi[0] = a_hi;
    for (std::size_t i = 0; i < n; ++i) {
      problem.w_lo[static_cast<Eigen::Index>(1 + i)] = -E[i];
      problem.w_hi[static_cast<Eigen::Index>(1 + i)] = E[i];
    }
    LinearReachResult r;
    try {
      r = certify_linear_reach(problem);
    } catch (const core::InputError& e) {
      return refuse(std::string("the loop is past the certifier's limits: ") + e.what());
    }
    closed = true;
    std::vector<double> next(n);
    for (std::size_t i = 0; i < n; ++i) {
      const OutputReach& yu = r.outputs[2 * i];
      const OutputReach& yd = r.outputs[2 * i + 1];
      for (const OutputReach* y : {&yu, &yd})
        if (!std::isfinite(y->certified_lo) || !std::isfinite(y->certified_hi))
          return refuse(fmt::format("the enclosure of AV{}'s {} is not finite over {:g} s", i + 1,
                                    y->name, s.duration));
      U[i] = std::max(-yu.certified_lo, yu.certified_hi);
      Ball d(std::max(-yd.certified_lo, yd.certified_hi)), m;
      arb_abs(m.get(), feed[i].at(0, 0));  // |L_i B_r̈| a_max
      arb_addmul(d.get(), m.get(), Ball(a_max).get(), kPrec);
      for (std::size_t j = 0; j < n; ++j) {  // |L_i B_e_j| E_j
        arb_abs(m.get(), feed[i].at(0, static_cast<slong>(1 + j)));
        arb_addmul(d.get(), m.get(), Ball(E[j]).get(), kPrec);
      }
      D[i] = arb::upper(d.get());
      Ball e;  // s_σ U_i + s_D + D_i T
      arb_mul(e.get(), s_sigma.get(), Ball(U[i]).get(), kPrec);
      arb_add(e.get(), e.get(), s_D.get(), kPrec);
      arb_addmul(e.get(), Ball(D[i]).get(), Ts.get(), kPrec);
      next[i] = arb::upper(e.get());
      if (closed && !(next[i] < E[i])) open_at = i;
      closed = closed && next[i] < E[i];
    }
    if (!closed)
      for (std::size_t i = 0; i < n; ++i) E[i] = std::max(E[i], 1.25 * next[i]);
  }
  // Vehicle i: intervals of m whole periods with m T ≥ s_D / D_i, so m ≥ ceil(s_D / (D_i T)):
  // the lower end of the ratio keeps it sound. No event after the first when m T > duration.
  const double cap = std::ceil(s.duration / s.measurement.T) + 1.0;
  out.bound = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    double m = cap;
    if (D[i] > 0.0) {
      Ball q;
      arb_mul(q.get(), Ball(D[i]).get(), Ts.get(), kPrec);
      arb_div(q.get(), s_D.get(), q.get(), kPrec);
      m = std::clamp(std::ceil(arb::lower(q.get())), 1.0, cap);
    }
    Ball mT;  // m T, at its lower end: never above the executor's whole sample periods
    arb_mul_si(mT.get(), Ts.get(), static_cast<slong>(m), kPrec);
    const double bound = arb::lower(mT.get());
    out.vehicle_bound.push_back(bound);
    out.vehicle_basis.push_back(fmt::format(
        "{} T = {:.6g} s, certified: |du_bar/dt| <= {:.6g} over the reachable set with the hold "
        "error in the box |e| <= {:.4g} (closed in {} enclosure{}), for every leader acceleration "
        "in "
        "[{:g}, {:g}] m/s^2, grid {:g} s; ceil(s_D/(D T)) = {:g} (docs/certification.md)",
        m, bound, D[i], E[i], iterations, iterations == 1 ? "" : "s", a_lo, a_hi,
        s.duration / problem.steps, m));
    out.bound = std::min(out.bound, bound);
  }
  out.basis = out.vehicle_basis.empty() ? "" : out.vehicle_basis.front();
  return out;
}

}  // namespace platoon::proofs
