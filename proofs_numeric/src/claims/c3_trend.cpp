// C3's trend (docs/claims.md C3): the ultimate bound b (largest |longitudinal error| of any
// vehicle after t_settle) must not grow as s_σ and s_D shrink. Runs the scenario at s_σ ∈ {2, 1,
// ½}× and s_D ∈ {2, 1, ½}× the scenario's value (one constant at a time, metrics only): 6 more
// runs, so it is checked only when asked for (`platoon verify --trend`).
#include "builtin.hpp"
#include "platoon/rt_executor/executor.hpp"

namespace platoon::proofs {

namespace {

class C3Trend final : public Claim {
 public:
  std::string_view name() const noexcept override { return "C3-trend"; }
  std::string_view title() const noexcept override {
    return "C3's trend: the ultimate bound does not grow as s_sigma and s_D shrink";
  }
  std::string_view scope() const noexcept override {
    return "asserted: b non-increasing along s_sigma and s_D at 2x, 1x, 1/2x (6 more runs)";
  }
  bool by_default() const noexcept override { return false; }
  bool explain_always() const noexcept override { return true; }

  ClaimResult check(const RunRecord& r) const override {
    ClaimResult out;
    const core::Scenario& base = r.scenario;
    for (int which = 0; which < 2; ++which) {
      std::vector<double> b, constant, ratio;
      for (double f : {2.0, 1.0, 0.5}) {
        core::Scenario s = base;
        if (which == 0)
          s.trigger.s_sigma = std::min(0.99, base.trigger.s_sigma * f);
        else
          s.trigger.s_D = base.trigger.s_D * f;
        rt::Executor ex(s);
        rt::MetricsSink m;
        const rt::RunResult res = ex.run(m);
        double bound = 0, trig = 0;
        for (std::size_t i = 0; i < m.metrics().vehicles.size(); ++i) {
          bound = std::max(bound, m.metrics().vehicles[i].max_long_error);
          trig += static_cast<double>(res.triggers[i]);
        }
        b.push_back(bound);
        constant.push_back(which == 0 ? s.trigger.s_sigma : s.trigger.s_D);
        ratio.push_back(100.0 * trig /
                        static_cast<double>(res.total_samples *
                                            static_cast<std::int64_t>(res.triggers.size())));
      }
      // Measured: the largest growth of b from one step to the next (≤ 0 passes).
      double growth = -kInf;
      for (std::size_t k = 1; k < b.size(); ++k) growth = std::max(growth, b[k] - b[k - 1]);
      const char* c = which == 0 ? "s_sigma" : "s_D";
      Verdict vd = make_verdict(name(), fmt::format("trend: b as {} shrinks [m]", c), 0, growth,
                                Sense::at_most, 0.0);
      vd.detail = "b = ";
      for (std::size_t k = 0; k < b.size(); ++k)
        vd.detail += fmt::format("{:.4g} m at {} = {:.4g} ({:.2f}% triggers); ", b[k], c,
                                 constant[k], ratio[k]);
      out.verdicts.push_back(std::move(vd));
      out.details.push_back(DetailRecord{}
                                .add("constant", std::string(c))
                                .add("values", constant)
                                .add("bound", b)
                                .add("triggers_ratio_percent", ratio));
    }
    return out;
  }
};

}  // namespace

std::unique_ptr<Claim> make_c3_trend_claim() {
  return std::make_unique<C3Trend>();
}

}  // namespace platoon::proofs
