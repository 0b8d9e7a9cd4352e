#include "platoon/proofs_numeric/claims.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "platoon/rt_executor/metrics.hpp"

namespace platoon::proofs {

using core::TriggerPolicy;
using core::slot::p;
using core::slot::p_hat;
using core::slot::theta;
using core::slot::v;
using core::slot::v_hat;
using core::slot::w;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

std::vector<Verdict> check_c1(const RunRecord& r, std::vector<C1Detail>* detail) {
  const core::TriggerParams& tp = r.scenario.trigger;
  const double T = r.scenario.measurement.T;
  std::vector<Verdict> out;
  for (std::size_t i = 0; i < r.rec.triggers.size(); ++i) {
    const auto& trig = r.rec.triggers[i];
    C1Detail d;
    d.measured = kInf;
    double at = NAN, rule_min = kInf, rule_at = NAN, guard_min = kInf;
    std::size_t guards = 0;
    for (const auto& t : trig) {
      if (!std::isnan(t.since_last) && t.since_last < d.measured)
        d.measured = t.since_last, at = t.t;
      if (!std::isnan(t.since_last)) {
        if (t.ended_by == core::TriggerTerm::guard) {
          ++guards;
          guard_min = std::min(guard_min, t.since_last);
        } else if (t.since_last < rule_min) {
          rule_min = t.since_last, rule_at = t.t;
        }
      }
      for (int a = 0; a < 2; ++a)
        if (!std::isnan(t.u_dot[a])) d.udot_max = std::max(d.udot_max, std::fabs(t.u_dot[a]));
    }
    // τ_rule = min(s_D / max(Ū̇, s_Λ), T_max): the rule's own floor (CLAIMS.md C1).
    d.tau_rule = std::min(tp.s_D / std::max(d.udot_max, tp.s_Lambda), tp.T_max);
    // τ_proof = min_k (s_σ|u(t_k)| + s_D) / Υ with Υ the observed sup |dū/dt|.
    const Upsilon ups = estimate_upsilon(r.rec.samples[i], r.rec.arrivals[i]);
    d.upsilon[0] = ups.value[0];
    d.upsilon[1] = ups.value[1];
    d.jumps = ups.jumps;
    d.tau_proof = kInf;
    for (const auto& t : trig)
      for (int a = 0; a < 2; ++a)
        if (ups.value[a] > 0)
          d.tau_proof = std::min(d.tau_proof, core::hold_threshold(tp, t.u[a]) / ups.value[a]);

    Verdict vd;
    vd.claim = "C1";
    vd.what = "min inter-event time [s]";
    vd.vehicle = static_cast<int>(i + 1);
    std::string basis;
    switch (tp.policy) {
      case TriggerPolicy::self:
        vd.bound = tp.timing == core::TriggerTiming::sampled
                       ? T * static_cast<double>(core::sampled_steps(d.tau_rule, T))
                       : d.tau_rule;
        basis = "tau_rule";
        break;
      case TriggerPolicy::self_guard: {
        // Intervals the rule set must respect τ_rule. A guard trigger fires at the first sample
        // instant after the hold error crossed its threshold, which a packet arrival (a jump
        // of q_i, hence of ū) can do at once: no positive bound holds for those, only > 0 and
        // at most one guard per sample period (no accumulation). Reported, not hidden.
        vd.bound = d.tau_rule;
        vd.measured = rule_min;
        vd.time = rule_at;
        std::size_t below = 0;
        for (const auto& t : trig)
          if (t.ended_by == core::TriggerTerm::guard && t.since_last < d.tau_proof) ++below;
        basis = fmt::format(
            "tau_rule for the {} rule-set intervals; {} guard-ended intervals, min {:.4g} s, {} of "
            "them "
            "shorter than tau_proof (packet jumps of u_bar)",
            trig.size() - 1 - guards, guards, guard_min, below);
        break;
      }
      case TriggerPolicy::periodic:
        vd.bound = tp.T_p;
        basis = "T_p";
        break;
      case TriggerPolicy::event:
        vd.bound = T;
        basis = "T (checks at sample instants)";
        break;
    }
    if (tp.policy != TriggerPolicy::self_guard) vd.measured = d.measured, vd.time = at;
    // 1 ns: continuous-timing trigger instants are rounded to integer nanoseconds.
    vd.pass = d.measured > 0 && vd.measured >= vd.bound - 1e-9;
    vd.margin = vd.measured - vd.bound;
    vd.detail = fmt::format(
        "bound = {}; tau_rule = {:.4g} s (max |udot| = {:.4g}), tau_proof = {:.4g} s (Upsilon = "
        "{:.4g}, {:.4g}; {} jump intervals excluded)",
        basis, d.tau_rule, d.udot_max, d.tau_proof, d.upsilon[0], d.upsilon[1], d.jumps);
    out.push_back(vd);
    if (detail) detail->push_back(d);
  }
  return out;
}

std::vector<Verdict> check_c2(const RunRecord& r) {
  const core::TriggerParams& tp = r.scenario.trigger;
  const bool asserted = tp.policy == TriggerPolicy::event || tp.policy == TriggerPolicy::self_guard;
  std::vector<Verdict> out;
  for (std::size_t i = 0; i < r.rec.samples.size(); ++i) {
    Verdict vd;
    vd.claim = "C2";
    vd.what = "max hold-error ratio rho";
    vd.vehicle = static_cast<int>(i + 1);
    vd.asserted = asserted;
    vd.bound = 1.0;
    double worst = 0;
    std::size_t over = 0;
    for (const auto& s : r.rec.samples[i])
      for (int a = 0; a < 2; ++a) {
        const double rho = std::fabs(s.u[a] - s.u_bar[a]) / core::hold_threshold(tp, s.u[a]);
        if (rho > worst) worst = rho, vd.time = s.t, vd.axis = a;
        if (a == 0 &&
            std::max(rho, std::fabs(s.u[1] - s.u_bar[1]) / core::hold_threshold(tp, s.u[1])) > 1.0)
          ++over;
      }
    vd.measured = worst;
    vd.margin = 1.0 - worst;
    vd.pass = worst <= 1.0 + 1e-12;
    const double frac = r.rec.samples[i].empty() ? 0.0
                                                 : static_cast<double>(over) /
                                                       static_cast<double>(r.rec.samples[i].size());
    vd.detail =
        fmt::format("{:.3f}% of sample instants have rho > 1{}", 100.0 * frac,
                    asserted ? "" : " (reported, not asserted: rule (4) does not imply the bound)");
    out.push_back(vd);
  }
  return out;
}

std::vector<Verdict> check_c3(const RunRecord& r) {
  const auto& ms = r.scenario.metrics;
  std::vector<Verdict> out;
  const std::size_t n = r.rec.samples.size();
  for (std::size_t i = 0; i < n; ++i) {
    const core::VehicleModel& m = r.model.vehicles[i];
    const int st = m.axis_stride();
    double b_long = 0, b_lat = 0, b_z1 = 0, b_z2 = 0, b_ep = 0, b_ev = 0, b_w = 0, b_th = 0;
    double t_long = NAN, t_lat = NAN, settle_long = 0;
    bool finite = true;
    for (std::size_t k = 0; k < r.rec.samples[i].size(); ++k) {
      const rt::SampleRow& s = r.rec.samples[i][k];
      for (int j = 0; j < m.state_size(); ++j)
        finite = finite && std::isfinite(s.x[static_cast<std::size_t>(j)]);
      const double rx = r.model.reference.at(s.t, 0).p, ry = r.model.reference.at(s.t, 1).p;
      const double prev_x = i > 0 ? r.rec.samples[i - 1][k].x[p] : 0.0;
      const double e_long = core::longitudinal_error(r.model, i, s.x[p], prev_x, rx);
      const double e_lat =
          core::lateral_error(r.model, i, s.x[static_cast<std::size_t>(st + p)], ry);
      if (std::fabs(e_long) > ms.spacing_uub) settle_long = s.t;
      if (s.t < ms.t_settle) continue;
      if (std::fabs(e_long) > b_long) b_long = std::fabs(e_long), t_long = s.t;
      if (std::fabs(e_lat) > b_lat) b_lat = std::fabs(e_lat), t_lat = s.t;
      double wn = 0;
      for (int a = 0; a < 2; ++a) {
        const double* x = s.x.data() + a * st;
        b_z1 = std::max(b_z1, std::fabs(s.z1[a]));
        b_z2 = std::max(b_z2, std::fabs(s.z2[a]));
        b_ep = std::max(b_ep, std::fabs(x[p] - x[p_hat]));
        b_ev = std::max(b_ev, std::fabs(x[v] - x[v_hat]));
        b_th = std::max(b_th, std::fabs(x[theta]));
        for (int k2 = 0; k2 < m.rbf.count; ++k2) wn += x[w + k2] * x[w + k2];
      }
      b_w = std::max(b_w, std::sqrt(wn));
    }
    const std::string others = fmt::format(
        "ultimate bounds after t_settle: |z1| {:.3g}, |z2| {:.3g}, |p-p^| {:.3g}, "
        "|v-v^| {:.3g}, |W^| {:.3g}, Theta^ {:.3g}; all finite: {}",
        b_z1, b_z2, b_ep, b_ev, b_w, b_th, finite ? "yes" : "NO");
    Verdict lg;
    lg.claim = "C3";
    lg.what = "ultimate |longitudinal error| [m]";
    lg.vehicle = static_cast<int>(i + 1);
    lg.measured = b_long;
    lg.bound = ms.spacing_uub;
    lg.margin = ms.spacing_uub - b_long;
    lg.pass = finite && b_long <= ms.spacing_uub;
    lg.axis = 0;
    lg.time = t_long;
    lg.detail = fmt::format("settles (stays within {} m) from t = {:.3f} s; {}", ms.spacing_uub,
                            settle_long, others);
    out.push_back(lg);
    Verdict lt = lg;
    lt.what = "ultimate |lateral error| [m]";
    lt.measured = b_lat;
    lt.bound = ms.lateral_uub;
    lt.margin = ms.lateral_uub - b_lat;
    lt.pass = finite && b_lat <= ms.lateral_uub;
    lt.axis = 1;
    lt.time = t_lat;
    const auto& vm = r.metrics.vehicles[i];
    lt.detail = vm.lateral_settled ? fmt::format("settles (stays within {} m) from t = {:.3f} s",
                                                 ms.lateral_uub, vm.lateral_settling_time)
                                   : "never settles";
    out.push_back(lt);
  }
  return out;
}

namespace {

// Fits (α, β) and checks V(t) ≤ β/α + (V(0) − β/α)e^{−αt} pointwise (CLAIMS.md C4).
void bound_check(C4Detail& d, double t_settle) {
  const auto& S = d.series;
  d.V0 = S.V.front();
  std::size_t ks = 0;
  while (ks + 1 < S.t.size() && S.t[ks] < t_settle) ++ks;
  d.V_settle = S.V[ks];
  d.ab = fit_alpha_beta(S, d.V_settle);
  const double a = d.ab.alpha, ratio = d.ab.beta / d.ab.alpha;
  std::size_t outside = 0, rising = 0;
  d.worst_excess = -kInf;
  for (std::size_t k = 0; k < S.V.size(); ++k) {
    const double excess = S.V[k] - (ratio + (d.V0 - ratio) * std::exp(-a * S.t[k]));
    if (excess > d.worst_excess) d.worst_excess = excess, d.worst_excess_time = S.t[k];
    if (S.clean[k] && S.V[k] > ratio) {
      ++outside;
      if (S.Vdot[k] >= 0) ++rising;
    }
  }
  d.rising_outside_fraction =
      outside ? static_cast<double>(rising) / static_cast<double>(outside) : 0.0;
}

Verdict c4_verdict(const C4Detail& d, const std::string& what) {
  Verdict vd;
  vd.claim = "C4";
  vd.what = what;
  vd.measured = d.worst_excess;
  vd.bound = 0.0;
  vd.margin = -d.worst_excess;
  vd.time = d.worst_excess_time;
  // Pointwise with a relative float tolerance: V and the bound are O(V0).
  vd.pass = d.ab.found && d.worst_excess <= 1e-9 * std::max(1.0, d.V0);
  const double ratio = d.ab.beta / d.ab.alpha;
  vd.detail = fmt::format(
      "alpha = {:.4g}, beta = {:.4g}, beta/alpha = {:.4g} (V(t_settle) = {:.4g}, V(0) = {:.4g}){}; "
      "{:.2f}% of clean instants with V > beta/alpha have Vdot >= 0; {} jump intervals excluded",
      d.ab.alpha, d.ab.beta, ratio, d.V_settle, d.V0,
      d.ab.found ? "" : " - NO alpha keeps beta/alpha <= V(t_settle)",
      100.0 * d.rising_outside_fraction, d.series.jumps);
  return vd;
}

}  // namespace

std::vector<Verdict> check_c4(const RunRecord& r, C4Detail* detail) {
  C4Detail d;
  const std::size_t n = r.rec.samples.size();
  std::vector<AxisWeights> ideal(n);
  for (std::size_t i = 0; i < n; ++i) {
    const core::VehicleModel& m = r.model.vehicles[i];
    for (int a = 0; a < 2; ++a) {
      double lo = kInf, hi = -kInf;
      for (const auto& s : r.rec.samples[i]) {
        const double vel = s.x[static_cast<std::size_t>(a * m.axis_stride() + v)];
        lo = std::min(lo, vel);
        hi = std::max(hi, vel);
      }
      ideal[i][static_cast<std::size_t>(a)] = fit_ideal_weights(m.rbf, m.plant, a, lo, hi);
    }
  }
  d.series = lyapunov_series(r.model, r.rec, ideal);
  if (d.series.V.empty()) return {};
  bound_check(d, r.scenario.metrics.t_settle);
  Verdict vd = c4_verdict(d, "max V(t) - [b/a + (V0 - b/a)e^-at]");
  // Diagnostic: the same check on the tracking and observer part of V alone, which tells
  // whether a failure comes from the weight-error terms. Reported, not asserted (CLAIMS.md
  // defines C4 with the whole V).
  C4Detail e;
  e.series = lyapunov_series(r.model, r.rec, ideal, false);
  bound_check(e, r.scenario.metrics.t_settle);
  Verdict ve = c4_verdict(e, "same, V without W~ and Theta~ terms");
  ve.asserted = false;
  ve.detail = "diagnostic, not asserted: " + ve.detail;
  if (detail) *detail = std::move(d);
  return {vd, ve};
}

std::vector<Verdict> check_c5(const core::Topology& t) {
  const bool tree = t.admissible();
  const double lam = min_real_eigenvalue(t.H());
  Verdict vd;
  vd.claim = "C5";
  vd.what = "min Re eig(H)";
  vd.measured = lam;
  vd.bound = 0.0;
  vd.margin = lam;
  // The equivalence: spanning tree rooted at node 0 ⇔ every eigenvalue of H in the open RHP.
  const bool positive = lam > 1e-12;
  vd.pass = tree && positive;
  vd.detail = fmt::format(
      "spanning tree rooted at node 0 (Boost.Graph BFS): {}; eigenvalues in the open right half "
      "plane: {}; {} edges{}",
      tree ? "yes" : "no", positive ? "yes" : "no", t.edges().size(),
      tree == positive ? "" : " - BUG: the two tests disagree");
  return {vd};
}

std::vector<Verdict> check_c6(const RunRecord& r) {
  Verdict vd;
  vd.claim = "C6";
  vd.what = "min pairwise distance [m]";
  vd.measured = r.metrics.min_pairwise_distance;
  vd.bound = r.scenario.metrics.min_distance;
  vd.margin = vd.measured - vd.bound;
  vd.time = r.metrics.min_pairwise_time;
  vd.pass = vd.measured >= vd.bound && !r.metrics.spacing_reversed;
  vd.detail = fmt::format("closest pair AV{}-AV{}; spacing reversed: {}", r.metrics.min_pair[0],
                          r.metrics.min_pair[1], r.metrics.spacing_reversed ? "YES" : "no");
  return {vd};
}

std::vector<Verdict> check_c3_trend(const core::Scenario& base, std::vector<TrendPoint>* points) {
  std::vector<Verdict> out;
  for (int which = 0; which < 2; ++which) {
    std::vector<TrendPoint> seq;
    for (double f : {2.0, 1.0, 0.5}) {
      core::Scenario s = base;
      if (which == 0)
        s.trigger.s_sigma = std::min(0.99, base.trigger.s_sigma * f);
      else
        s.trigger.s_D = base.trigger.s_D * f;
      rt::Executor ex(s);
      rt::MetricsSink m;
      const rt::RunResult r = ex.run(m);
      double b = 0, trig = 0;
      for (std::size_t i = 0; i < m.metrics().vehicles.size(); ++i) {
        b = std::max(b, m.metrics().vehicles[i].max_long_error);
        trig += static_cast<double>(r.triggers[i]);
      }
      seq.push_back({s.trigger.s_sigma, s.trigger.s_D, b,
                     100.0 * trig /
                         static_cast<double>(r.total_samples *
                                             static_cast<std::int64_t>(r.triggers.size()))});
    }
    Verdict vd;
    vd.claim = "C3";
    vd.what = which == 0 ? "trend: b as s_sigma shrinks [m]" : "trend: b as s_D shrinks [m]";
    // Measured: the largest growth of b from one step to the next (≤ 0 passes).
    double growth = -kInf;
    for (std::size_t k = 1; k < seq.size(); ++k)
      growth = std::max(growth, seq[k].bound - seq[k - 1].bound);
    vd.measured = growth;
    vd.bound = 0.0;
    vd.margin = -growth;
    vd.pass = growth <= 0.0;
    vd.detail = "b = ";
    for (const auto& p : seq)
      vd.detail += fmt::format("{:.4g} m at {} = {:.4g} ({:.2f}% triggers); ", p.bound,
                               which == 0 ? "s_sigma" : "s_D", which == 0 ? p.s_sigma : p.s_D,
                               p.triggers_ratio);
    out.push_back(vd);
    if (points) points->insert(points->end(), seq.begin(), seq.end());
  }
  return out;
}

Report verify_scenario(const core::Scenario& s, const rt::ExecutorOptions& opts) {
  rt::Executor ex(s, opts);
  rt::Recorder rec;
  rt::MetricsSink metrics;
  rt::SinkList sinks;
  sinks.add(rec);
  sinks.add(metrics);
  Report rep;
  rep.result = ex.run(sinks);
  const RunRecord rr{s, ex.model(), rec.recording(), metrics.metrics()};
  auto add = [&](std::vector<Verdict> v) {
    rep.verdicts.insert(rep.verdicts.end(), v.begin(), v.end());
  };
  add(check_c1(rr, &rep.c1));
  add(check_c2(rr));
  add(check_c3(rr));
  add(check_c4(rr, &rep.c4));
  add(check_c5(core::Topology::build(s.topology, static_cast<int>(s.vehicles.size()))));
  add(check_c6(rr));
  return rep;
}

}  // namespace platoon::proofs
