// A scenario's linear closed loop as the switched system of linear_reach.hpp, assembled in ball
// arithmetic (certified_loop.hpp says what it is; docs/certification.md why it is sound).
#include "platoon/proofs_numeric/certified_loop.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>

#include "arb_matrix.hpp"
#include "loop_assembly.hpp"
#include "platoon/core/error.hpp"
#include "platoon/core/fault_model.hpp"
#include "platoon/proofs_numeric/linear_reach.hpp"

namespace platoon::proofs {

using arb::Ball;
using arb::kPrec;
using namespace loop;  // NOLINT: the assembly's pieces, internal to this library

std::string CertifiedLoop::basis() const {
  return fmt::format("every leader acceleration in [{:g}, {:g}] m/s², {} link mode{}, grid {:g} s",
                     a_lo, a_hi, modes, modes == 1 ? "" : "s", step);
}

CertifiedLoop certify_loop(const core::Scenario& s, const core::PlatoonModel& pm,
                           const core::Topology& topology,
                           const std::vector<core::OutputBound>& outputs, double step) {
  const arb::ThreadCacheCleanup cleanup;
  CertifiedLoop out;
  Layout L;
  if ((out.not_certifiable = layout_of(s, pm, L)).empty() &&
      (pm.policy == nullptr || !pm.policy->continuous()))
    out.not_certifiable = fmt::format(
        "trigger.policy {}: the law is held between events (certified ranges cover the "
        "`continuous` loop; docs/certification.md)",
        s.trigger.policy);
  if (out.not_certifiable.empty())
    out.not_certifiable = acceleration_box(s.reference_x, out.a_lo, out.a_hi);
  std::vector<std::set<std::pair<int, int>>> down;
  LinearReachProblem problem;
  if (out.not_certifiable.empty())
    out.not_certifiable = schedule_of(s, topology, L, down, problem.schedule);
  if (!out.not_certifiable.empty()) return out;
  problem.name = s.name;
  problem.duration = s.duration;
  problem.steps = grid_steps(s.duration, step, problem.schedule);
  if (problem.steps == 0) {
    out.not_certifiable =
        fmt::format("the link switches lie on no grid of step at most {:g} s over duration {:g} s",
                    step, s.duration);
    return out;
  }
  out.step = s.duration / problem.steps;
  out.modes = static_cast<int>(down.size());
  out.switches = static_cast<int>(problem.schedule.size()) - 1;
  const slong S = static_cast<slong>(L.states);
  std::vector<Row> u_rows;
  const arb::Matrix T = to_relative(L, 1), T_inv = to_relative(L, -1);
  for (const auto& d : down) {
    arb::Matrix A(S, S), B(S, 1);
    std::string why;
    assemble(pm, L, d, A, B, u_rows, why);
    if (!why.empty()) {
      out.not_certifiable = why;
      return out;
    }
    LinearMode mode;
    mode.name = fmt::format("{} link(s) down", d.size());
    split(arb::product(T_inv, arb::product(A, T)), mode.A, mode.A_radius);
    split(arb::product(T_inv, B), mode.B, mode.B_radius);
    problem.modes.push_back(std::move(mode));
  }
  // x(0), then z(0) = T⁻¹ x(0).
  const arb::Matrix z0 = arb::product(T_inv, loop::initial_state(s, pm, L));
  problem.x0_lo = problem.x0_hi = Eigen::VectorXd::Zero(S);
  for (slong k = 0; k < S; ++k) {
    problem.x0_lo[k] = arb::lower(z0.at(k, 0));
    problem.x0_hi[k] = arb::upper(z0.at(k, 0));
  }
  problem.w_lo = Eigen::VectorXd::Constant(1, out.a_lo);
  problem.w_hi = Eigen::VectorXd::Constant(1, out.a_hi);
  std::vector<Ball> offsets;
  // Each output on its own: one the certifier cannot take (a lateral signal) leaves the others.
  out.ranges.assign(outputs.size(), CertifiedRange{});
  std::vector<std::size_t> asked;  // problem output k is outputs[asked[k]]
  for (std::size_t o = 0; o < outputs.size(); ++o) {
    const core::OutputBound& b = outputs[o];
    Row c;
    Ball offset;
    std::string why = output_of(b, pm, L, u_rows, c, offset);
    if (why.empty() && !(b.start < s.duration))
      why = fmt::format("{}: its window starts at or after the run's end", b.name);
    if (!why.empty()) {
      out.ranges[o].not_certifiable = why;
      continue;
    }
    OutputBound ob;
    ob.name = fmt::format("y{}", o);
    arb::Matrix cx(1, S);  // y = c x = (c T) z
    for (slong k = 0; k < S; ++k) arb_set(cx.at(0, k), c[static_cast<std::size_t>(k)].get());
    const arb::Matrix cz = arb::product(cx, T);
    ob.c.resize(S);
    ob.c_radius.resize(S);
    for (slong k = 0; k < S; ++k) arb::mid_rad(cz.at(0, k), ob.c[k], ob.c_radius[k]);
    ob.start = b.start;
    ob.end = std::min(b.end, s.duration);
    problem.outputs.push_back(std::move(ob));
    offsets.push_back(offset);
    asked.push_back(o);
  }
  if (problem.outputs.empty()) return out;
  LinearReachResult r;
  try {
    r = certify_linear_reach(problem);
  } catch (const core::InputError& e) {  // past the certifier's limits (states, modes, steps)
    out.ranges.clear();
    out.not_certifiable = std::string("the loop is past the certifier's limits: ") + e.what();
    return out;
  }
  for (std::size_t k = 0; k < r.outputs.size(); ++k) {
    const OutputReach& y = r.outputs[k];
    CertifiedRange& range = out.ranges[asked[k]];
    if (y.verdict == CertifiedVerdict::not_certifiable || !std::isfinite(y.certified_lo) ||
        !std::isfinite(y.certified_hi)) {
      range.not_certifiable =
          fmt::format("{}: the enclosure is not finite over {:g} s (the loop diverges)",
                      outputs[asked[k]].name, s.duration);
      continue;
    }
    Ball lo(y.certified_lo), hi(y.certified_hi);
    arb_add(lo.get(), lo.get(), offsets[k].get(), kPrec);
    arb_add(hi.get(), hi.get(), offsets[k].get(), kPrec);
    range.lo = arb::lower(lo.get());
    range.hi = arb::upper(hi.get());
    range.lo_time = y.certified_lo_time;
    range.hi_time = y.certified_hi_time;
  }
  return out;
}

}  // namespace platoon::proofs
