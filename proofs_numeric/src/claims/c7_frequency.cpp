// C7 in the frequency domain (docs/claims.md C7-frequency): string stability at each leader
// frequency. One extra run per frequency ω with the leader's reference speed v0 + sin(ωt); the
// measured gain of each consecutive pair is the ratio of the amplitudes at ω of their speeds
// (proofs_numeric/string_stability.hpp). Asserted: every measured gain ≤ 1, and, for the linear
// (C)ACC under `periodic` triggering, agreement with the closed-form |Γ(jω)| of the implemented
// loop within 2 % (a check of the framework as much as of the controller). Reported: the
// closed-form peak gain and the smallest string-stable headways of CACC and ACC.
#include <cmath>

#include "builtin.hpp"
#include "platoon/proofs_numeric/string_stability.hpp"

namespace platoon::proofs {

namespace {

// The measured and closed-form gains must agree to 2 % (issue: the framework's own check).
constexpr double kAgreement = 0.02;

class C7Frequency final : public Claim {
 public:
  std::string_view name() const noexcept override { return "C7-frequency"; }
  std::string_view title() const noexcept override {
    return "string stability per leader frequency, against the closed-form Gamma(jw)";
  }
  std::string_view scope() const noexcept override {
    return "asserted: measured |Gamma(jw)| <= 1 for every pair at every swept w, and for cacc/acc "
           "under periodic within 2% of the closed form; one more run per w";
  }
  bool by_default() const noexcept override { return false; }
  bool explain_always() const noexcept override { return true; }
  bool expected_on_random_cases(const RunRecord&) const override { return false; }

  ClaimResult check(const RunRecord& r) const override {
    ClaimResult out;
    const std::vector<double> omegas = r.omegas.empty() ? default_sweep_omegas() : r.omegas;
    const std::optional<CaccLoop> loop = cacc_loop(r.scenario);
    const bool compare = loop && loop->T_hold > 0.0;  // periodic: the hold has a closed form
    std::string csv = "omega,pair,measured_gain,closed_form_gain,relative_difference\n";
    for (const double w : omegas) {
      const MeasuredGain g = measure_gain(r.scenario, w);
      const double closed = loop ? std::abs(cacc_gamma(*loop, w)) : NAN;
      double worst_diff = 0.0;
      int worst_pair = 0;
      for (std::size_t k = 0; k < g.pair_gain.size(); ++k) {
        const double diff = std::fabs(g.pair_gain[k] - closed) / closed;
        csv += fmt::format("{},{},{:.9g},{:.9g},{:.9g}\n", w, k + 2, g.pair_gain[k], closed,
                           loop ? diff : NAN);
        if (loop && !(diff <= worst_diff)) worst_diff = diff, worst_pair = static_cast<int>(k + 2);
      }
      Verdict v = make_verdict(name(), fmt::format("max |Gamma(j{})| measured", w), 0, g.max_gain(),
                               Sense::at_most, 1.0);
      v.detail = fmt::format("w = {} rad/s: pair gains", w);
      for (const double x : g.pair_gain) v.detail += fmt::format(" {:.4f}", x);
      if (loop) v.detail += fmt::format("; closed form {:.4f}", closed);
      out.verdicts.push_back(std::move(v));
      if (loop) {
        Verdict a =
            make_verdict(name(), fmt::format("|measured - closed form| / closed at w = {}", w),
                         worst_pair, worst_diff, Sense::at_most, kAgreement);
        a.require(g.finite);
        a.asserted = compare;
        a.detail = compare ? fmt::format(
                                 "closed form {:.6f} (T_hold = T_p = {} s, T = {} s, "
                                 "theta = {} s)",
                                 closed, loop->T_hold, loop->T_sensor, loop->theta)
                           : "reported: the policy's hold is aperiodic, the closed form assumes "
                             "none";
        out.verdicts.push_back(std::move(a));
      }
      out.details.push_back(DetailRecord{}
                                .add("omega", w)
                                .add("pair_gain", g.pair_gain)
                                .add("closed_form_gain", closed));
    }
    if (loop) {
      const PeakGain peak = cacc_peak_gain(*loop);
      CaccLoop cacc = *loop, acc = *loop;
      cacc.feedforward = true;
      acc.feedforward = false;
      Verdict p = make_verdict(name(), "closed-form sup |Gamma(jw)|", 0, peak.gain, Sense::at_most,
                               1.0 + 1e-9);
      p.asserted = false;
      p.detail = fmt::format(
          "at w = {:.4g} rad/s (h = {} s); smallest string-stable h: cacc {:.4f} s, acc {:.4f} s",
          peak.omega, loop->h, cacc_min_headway(cacc), cacc_min_headway(acc));
      out.verdicts.push_back(std::move(p));
    }
    out.files.emplace_back("frequency_sweep.csv", std::move(csv));
    return out;
  }
};

}  // namespace

std::unique_ptr<Claim> make_c7_frequency_claim() {
  return std::make_unique<C7Frequency>();
}

}  // namespace platoon::proofs
