// C6 safety (docs/claims.md C6): the minimum distance between any two vehicles stays above
// min_distance, and the spacing never reverses (no vehicle overtakes its predecessor).
#include "builtin.hpp"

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
    ClaimResult out;
    out.verdicts.push_back(std::move(vd));
    return out;
  }
};

}  // namespace

std::unique_ptr<Claim> make_c6_claim() {
  return std::make_unique<C6Safety>();
}

}  // namespace platoon::proofs
