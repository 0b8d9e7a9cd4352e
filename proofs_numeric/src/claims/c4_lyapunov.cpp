// C4 Lyapunov decrease (docs/claims.md C4): V(t) ≤ β/α + (V(0) − β/α)e^{−αt} pointwise, with
// (α, β) fitted so that β/α ≤ V(t_settle). Also a diagnostic row, reported: the same check on V
// without the weight-error terms, which tells whether a failure comes from them.
#include "builtin.hpp"
#include "platoon/core/paper_controller.hpp"
#include "platoon/proofs_numeric/numerics.hpp"

namespace platoon::proofs {

namespace {

struct Fit {
  LyapunovSeries series;
  AlphaBeta ab;
  double V0 = 0, V_settle = 0;
  double rising_outside_fraction = 0;  // of clean instants with V > β/α, the share with V̇ ≥ 0
  double worst_excess = 0, worst_excess_time = 0;  // max V(t) − bound(t)
};

void bound_check(Fit& d, double t_settle) {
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

Verdict verdict_of(const Fit& d, std::string_view id, const std::string& what) {
  // Pointwise with a relative float tolerance: V and the bound are O(V0).
  Verdict vd =
      make_verdict(id, what, 0, d.worst_excess, Sense::at_most, 0.0, 1e-9 * std::max(1.0, d.V0));
  vd.require(d.ab.found);
  vd.time = d.worst_excess_time;
  const double ratio = d.ab.beta / d.ab.alpha;
  vd.detail = fmt::format(
      "alpha = {:.4g}, beta = {:.4g}, beta/alpha = {:.4g} (V(t_settle) = {:.4g}, V(0) = {:.4g}){}; "
      "{:.2f}% of clean instants with V > beta/alpha have Vdot >= 0; {} jump intervals excluded",
      d.ab.alpha, d.ab.beta, ratio, d.V_settle, d.V0,
      d.ab.found ? "" : " - NO alpha keeps beta/alpha <= V(t_settle)",
      100.0 * d.rising_outside_fraction, d.series.jumps);
  return vd;
}

// V(t) and its bound, decimated to ≤ 5000 rows, for plots.
std::string lyapunov_csv(const Fit& d) {
  std::string o = "t,V,bound,Vdot,clean\n";
  const auto& S = d.series;
  const std::size_t step = std::max<std::size_t>(1, S.t.size() / 5000);
  const double r = d.ab.alpha > 0 ? d.ab.beta / d.ab.alpha : 0.0;
  for (std::size_t k = 0; k < S.t.size(); k += step)
    o += fmt::format("{:.6f},{:.9g},{:.9g},{:.9g},{}\n", S.t[k], S.V[k],
                     r + (d.V0 - r) * std::exp(-d.ab.alpha * S.t[k]), S.Vdot[k],
                     static_cast<int>(S.clean[k]));
  return o;
}

class C4Lyapunov final : public Claim {
 public:
  std::string_view name() const noexcept override { return "C4"; }
  std::string_view title() const noexcept override { return "Lyapunov decrease"; }
  std::string_view scope() const noexcept override {
    return "asserted: V(t) <= b/a + (V(0) - b/a)e^-at pointwise; V without the weight terms "
           "reported as a diagnostic";
  }
  bool explain_always() const noexcept override { return true; }
  // V is built from the paper's z1, z2, observer errors, W̃ and Θ̃ (docs/claims.md C4): a claim
  // about the paper's family, which reads its state and constants.
  bool applies_to(const core::ControllerFamily& f) const override { return f.name() == "paper"; }
  // Finding (2) of docs/verification.md: V ≈ ½‖W*‖²/Γ does not decay without persistent
  // excitation, so C4 fails on almost every case; it is reported there, not asserted.
  bool expected_on_random_cases(const RunRecord&) const override { return false; }

  ClaimResult check(const RunRecord& r) const override {
    ClaimResult out;
    const std::size_t n = r.rec.samples.size();
    std::vector<AxisWeights> ideal(n);
    for (std::size_t i = 0; i < n; ++i) {
      const core::VehicleModel& m = r.model.vehicles[i];
      for (int a = 0; a < 2; ++a) {
        double lo = kInf, hi = -kInf;
        for (const auto& s : r.rec.samples[i]) {
          const double vel = s.x[static_cast<std::size_t>(a * m.axis_stride() + core::slot::v)];
          lo = std::min(lo, vel);
          hi = std::max(hi, vel);
        }
        ideal[i][static_cast<std::size_t>(a)] =
            fit_ideal_weights(core::paper_constants(m).rbf, m.plant, a, lo, hi);
      }
    }
    Fit d;
    d.series = lyapunov_series(r.model, r.rec, ideal);
    if (d.series.V.empty()) return out;
    bound_check(d, core::settle_time(r.scenario));
    out.verdicts.push_back(verdict_of(d, name(), "max V(t) - [b/a + (V0 - b/a)e^-at]"));
    Fit e;
    e.series = lyapunov_series(r.model, r.rec, ideal, false);
    bound_check(e, core::settle_time(r.scenario));
    Verdict ve = verdict_of(e, name(), "same, V without W~ and Theta~ terms");
    ve.asserted = false;
    ve.detail = "diagnostic, not asserted: " + ve.detail;
    out.verdicts.push_back(std::move(ve));
    out.details.push_back(
        DetailRecord{}
            .add("alpha", d.ab.alpha)
            .add("beta", d.ab.beta)
            .add("beta_over_alpha", d.ab.alpha > 0 ? d.ab.beta / d.ab.alpha : 0.0)
            .add("alpha_found", d.ab.found)
            .add("V0", d.V0)
            .add("V_settle", d.V_settle)
            .add("rising_outside_fraction", d.rising_outside_fraction)
            .add("worst_excess", d.worst_excess)
            .add("worst_excess_time", d.worst_excess_time)
            .add("jump_intervals_excluded", static_cast<std::int64_t>(d.series.jumps)));
    out.files.emplace_back("lyapunov.csv", lyapunov_csv(d));
    return out;
  }
};

}  // namespace

std::unique_ptr<Claim> make_c4_claim() {
  return std::make_unique<C4Lyapunov>();
}

}  // namespace platoon::proofs
