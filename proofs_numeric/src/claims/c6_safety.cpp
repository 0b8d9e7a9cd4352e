// C6 safety (docs/claims.md C6): the minimum distance between any two vehicles stays above
// min_distance, and the spacing never reverses (no vehicle overtakes its predecessor).
#include "builtin.hpp"

#include "platoon/core/output_bound.hpp"
#include "platoon/proofs_numeric/certified_loop.hpp"

namespace platoon::proofs {

namespace {

class C6Safety final : public Claim {
 public:
  std::string_view name() const noexcept override { return "C6"; }
  std::string_view title() const noexcept override {
    return "safety: minimum distance and no spacing reversal";
  }
  std::string_view scope() const noexcept override {
    return "asserted: min pairwise distance >= min_distance and the spacing never reverses";
  }

  ClaimResult check(const RunRecord& r) const override {
    const rt::PlatoonMetrics& m = r.metrics;
    Verdict vd = make_verdict(name(), "min pairwise distance [m]", 0, m.min_pairwise_distance,
                              Sense::at_least, r.scenario.metrics.min_distance);
    vd.require(!m.spacing_reversed);
    vd.time = m.min_pairwise_time;
    vd.detail = fmt::format("closest pair AV{}-AV{}; spacing reversed: {}", m.min_pair[0],
                            m.min_pair[1], m.spacing_reversed ? "YES" : "no");
    if (r.certify_step > 0.0) certify(r, vd);
    ClaimResult out;
    out.verdicts.push_back(std::move(vd));
    return out;
  }

 private:
  // Each gap p_{i−1} − p_i (i ≥ 2) certified at least g_i > 0 proves that no spacing reverses
  // and that every pair is at least min g_i apart (along x alone, and the distance is no less).
  static void certify(const RunRecord& r, Verdict& vd) {
    std::vector<core::OutputBound> gaps;
    for (std::size_t i = 2; i <= r.model.vehicles.size(); ++i) {
      core::OutputBound b;
      b.name = fmt::format("gap AV{}-AV{}", i - 1, i);
      b.terms = {{core::OutputSignal::gap, static_cast<int>(i), 1.0}};
      gaps.push_back(std::move(b));
    }
    if (gaps.empty()) return;
    const CertifiedLoop loop = certify_loop(r.scenario, r.model, r.topology, gaps, r.certify_step);
    if (!loop.not_certifiable.empty()) return add_not_certifiable(vd, loop.not_certifiable);
    for (const CertifiedRange& g : loop.ranges)
      if (!g.not_certifiable.empty()) return add_not_certifiable(vd, g.not_certifiable);
    std::size_t worst = 0;
    for (std::size_t k = 1; k < loop.ranges.size(); ++k)
      if (loop.ranges[k].lo < loop.ranges[worst].lo) worst = k;
    const CertifiedRange& g = loop.ranges[worst];
    if (!(g.lo > 0.0)) {  // a gap may close: no distance follows
      vd.detail += fmt::format("; certified only: {} >= {:.6g}, which may close (not proved; {})",
                               gaps[worst].name, g.lo, loop.basis());
      return;
    }
    add_certified(vd, true, g.lo, g.lo_time, loop);
    vd.detail += fmt::format(" (the closest: {}; no spacing can reverse)", gaps[worst].name);
  }
};

}  // namespace

std::unique_ptr<Claim> make_c6_claim() {
  return std::make_unique<C6Safety>();
}

}  // namespace platoon::proofs
