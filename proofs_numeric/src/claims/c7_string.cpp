// C7 string stability (docs/claims.md C7): spacing errors must not grow down the platoon. For
// every consecutive pair (AV_{i−1}, AV_i), i ≥ 2, the amplification of the longitudinal
// formation error e_i (core::longitudinal_error: AV1's to the reference, the others' to their
// predecessor's spacing, less h v_i for a time-headway family) over [t_settle, end] in ℓ2 and
// ℓ∞, asserted ≤ 1 (no tolerance) for i ≥ 3, where both are spacing errors. The first pair
// compares AV2's spacing error with AV1's error to the reference, a different quantity (AV1
// tracks the exact reference; the chain's string stability is about what its followers do with
// AV1's motion: Ploeg et al. 2014): reported, not asserted.
#include "builtin.hpp"

namespace platoon::proofs {

namespace {

class C7String final : public Claim {
 public:
  std::string_view name() const noexcept override { return "C7"; }
  std::string_view title() const noexcept override {
    return "string stability: spacing errors do not grow down the chain";
  }
  std::string_view scope() const noexcept override {
    return "asserted: ||e_i|| / ||e_{i-1}|| <= 1 in l2 and l-infinity after t_settle, for every "
           "consecutive pair of spacing errors (i >= 3); AV2 against AV1's tracking error "
           "reported";
  }
  // The paper claims nothing about string stability; whether it holds is a finding
  // (docs/verification.md), not a property every random case must have.
  bool expected_on_random_cases(const RunRecord&) const override { return false; }

  ClaimResult check(const RunRecord& r) const override {
    const std::size_t n = r.rec.samples.size();
    // ℓ2 (as a sum of squares: the sample spacing is uniform, so it cancels in the ratio) and ℓ∞
    // of every vehicle's e_i after t_settle.
    std::vector<double> sq(n, 0.0), peak(n, 0.0), t_peak(n, NAN);
    std::size_t used = 0;
    bool finite = true;
    for (std::size_t k = 0; n > 0 && k < r.rec.samples[0].size(); ++k) {
      const double t = r.rec.samples[0][k].t;
      if (t < core::settle_time(r.scenario)) continue;
      ++used;
      const double rx = r.model.reference.at(t, 0).p;
      for (std::size_t i = 0; i < n; ++i) {
        const double p = r.rec.samples[i][k].x[core::slot::p];
        const double prev = i > 0 ? r.rec.samples[i - 1][k].x[core::slot::p] : 0.0;
        const double e =
            core::longitudinal_error(r.model, i, p, prev, rx, r.rec.samples[i][k].x[core::slot::v]);
        finite = finite && std::isfinite(e);
        sq[i] += e * e;
        if (std::fabs(e) > peak[i]) peak[i] = std::fabs(e), t_peak[i] = t;
      }
    }
    ClaimResult out;
    for (std::size_t i = 1; i < n; ++i) {
      const int av = static_cast<int>(i + 1);
      // Nothing downstream is nothing amplified (0/0 included); something from nothing is ∞.
      const double l2 = sq[i] == 0.0 ? 0.0 : std::sqrt(sq[i] / sq[i - 1]);
      const double linf = peak[i] == 0.0 ? 0.0 : peak[i] / peak[i - 1];
      Verdict a = make_verdict(name(), fmt::format("l2 gain ||e_{}|| / ||e_{}||", av, av - 1), av,
                               l2, Sense::at_most, 1.0);
      a.require(finite && used > 0);
      a.axis = 0;
      a.detail = fmt::format(
          "||e||_2 (RMS) AV{} {:.4g} m, AV{} {:.4g} m over {} sample instants "
          "from t_settle = {} s",
          av - 1, std::sqrt(sq[i - 1] / std::max<double>(1, used)), av,
          std::sqrt(sq[i] / std::max<double>(1, used)), used, core::settle_time(r.scenario));
      Verdict b = make_verdict(name(), fmt::format("peak gain max|e_{}| / max|e_{}|", av, av - 1),
                               av, linf, Sense::at_most, 1.0);
      b.require(finite && used > 0);
      b.axis = 0;
      b.time = t_peak[i];
      b.detail = fmt::format("max |e| AV{} {:.4g} m at t = {:.3f} s, AV{} {:.4g} m at t = {:.3f} s",
                             av - 1, peak[i - 1], t_peak[i - 1], av, peak[i], t_peak[i]);
      if (i == 1) {
        a.asserted = b.asserted = false;
        a.detail += "; reported: AV1's error is to the reference, not a spacing error";
      }
      out.verdicts.push_back(std::move(a));
      out.verdicts.push_back(std::move(b));
    }
    return out;
  }
};

}  // namespace

std::unique_ptr<Claim> make_c7_claim() {
  return std::make_unique<C7String>();
}

}  // namespace platoon::proofs
