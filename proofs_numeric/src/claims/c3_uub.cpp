// C3 uniform ultimate boundedness (docs/claims.md C3): after t_settle every signal is finite and
// the formation errors stay within the scenario's uub radii (spacing, lateral).
#include "builtin.hpp"
#include "platoon/proofs_numeric/certified_loop.hpp"

namespace platoon::proofs {

namespace {

using core::slot::p;
using core::slot::v;

class C3Uub final : public Claim {
 public:
  std::string_view name() const noexcept override { return "C3"; }
  std::string_view title() const noexcept override { return "uniform ultimate boundedness"; }
  std::string_view scope() const noexcept override {
    return "asserted: every signal finite and the formation errors within spacing_uub and "
           "lateral_uub after t_settle; the other signals' ultimate bounds reported";
  }

  ClaimResult check(const RunRecord& r) const override {
    const auto& ms = r.scenario.metrics;
    const double t_settle = core::settle_time(r.scenario);
    ClaimResult out;
    const std::size_t n = r.rec.samples.size();
    for (std::size_t i = 0; i < n; ++i) {
      const core::VehicleModel& m = r.model.vehicles[i];
      const int st = m.axis_stride();
      // The family's own signals (the paper's observer errors, ‖Ŵ‖, Θ̂), reported only.
      const std::span<const core::ReportedSignal> signals = r.model.family->reported_signals();
      std::vector<double> b_signal(signals.size(), 0.0);
      double b_long = 0, b_lat = 0, b_z1 = 0, b_z2 = 0;
      double t_long = NAN, t_lat = NAN, settle_long = 0;
      bool finite = true;
      for (std::size_t k = 0; k < r.rec.samples[i].size(); ++k) {
        const rt::SampleRow& s = r.rec.samples[i][k];
        for (int j = 0; j < m.state_size(); ++j)
          finite = finite && std::isfinite(s.x[static_cast<std::size_t>(j)]);
        const double rx = r.model.reference.at(s.t, 0).p, ry = r.model.reference.at(s.t, 1).p;
        const double prev_x = i > 0 ? r.rec.samples[i - 1][k].x[p] : 0.0;
        const double e_long = core::longitudinal_error(r.model, i, s.x[p], prev_x, rx, s.x[v]);
        const double e_lat =
            core::lateral_error(r.model, i, s.x[static_cast<std::size_t>(st + p)], ry);
        if (std::fabs(e_long) > ms.spacing_uub) settle_long = s.t;
        if (s.t < t_settle) continue;
        if (std::fabs(e_long) > b_long) b_long = std::fabs(e_long), t_long = s.t;
        if (std::fabs(e_lat) > b_lat) b_lat = std::fabs(e_lat), t_lat = s.t;
        for (int a = 0; a < 2; ++a) {
          b_z1 = std::max(b_z1, std::fabs(s.z1[a]));
          b_z2 = std::max(b_z2, std::fabs(s.z2[a]));
        }
        for (std::size_t j = 0; j < signals.size(); ++j)
          b_signal[j] = std::max(b_signal[j], signals[j].value(m, s.x.data()));
      }
      std::string others =
          fmt::format("ultimate bounds after t_settle: |z1| {:.3g}, |z2| {:.3g}", b_z1, b_z2);
      for (std::size_t j = 0; j < signals.size(); ++j)
        others += fmt::format(", {} {:.3g}", signals[j].label, b_signal[j]);
      others += fmt::format("; all finite: {}", finite ? "yes" : "NO");
      const int av = static_cast<int>(i + 1);
      Verdict lg = make_verdict(name(), "ultimate |longitudinal error| [m]", av, b_long,
                                Sense::at_most, ms.spacing_uub);
      lg.require(finite);
      lg.axis = 0;
      lg.time = t_long;
      lg.detail = fmt::format("settles (stays within {} m) from t = {:.3f} s; {}", ms.spacing_uub,
                              settle_long, others);
      Verdict lt = make_verdict(name(), "ultimate |lateral error| [m]", av, b_lat, Sense::at_most,
                                ms.lateral_uub);
      lt.require(finite);
      lt.axis = 1;
      lt.time = t_lat;
      const auto& vm = r.metrics.vehicles[i];
      lt.detail = vm.lateral_settled ? fmt::format("settles (stays within {} m) from t = {:.3f} s",
                                                   ms.lateral_uub, vm.lateral_settling_time)
                                     : "never settles";
      out.verdicts.push_back(std::move(lg));
      out.verdicts.push_back(std::move(lt));
    }
    if (r.certify_step > 0.0) certify(r, t_settle, out.verdicts);
    return out;
  }

 private:
  // Each vehicle's longitudinal error (the output spacing_error, the same quantity) certified
  // over every instant of [t_settle, duration]: its largest |value| bounds the ultimate error
  // of every run of the loop. The lateral axis is not the certifier's.
  static void certify(const RunRecord& r, double t_settle, std::vector<Verdict>& verdicts) {
    std::vector<core::OutputBound> errors;
    for (std::size_t i = 1; i <= r.model.vehicles.size(); ++i) {
      core::OutputBound b;
      b.name = fmt::format("spacing error AV{}", i);
      b.terms = {{core::OutputSignal::spacing_error, static_cast<int>(i), 1.0}};
      b.start = t_settle;
      errors.push_back(std::move(b));
    }
    const CertifiedLoop loop =
        certify_loop(r.scenario, r.model, r.topology, errors, r.certify_step);
    for (Verdict& v : verdicts) {
      if (v.axis != 0) continue;
      if (!loop.not_certifiable.empty()) {
        add_not_certifiable(v, loop.not_certifiable);
        continue;
      }
      const CertifiedRange& e = loop.ranges[static_cast<std::size_t>(v.vehicle - 1)];
      if (!e.not_certifiable.empty()) {
        add_not_certifiable(v, e.not_certifiable);
        continue;
      }
      const bool high = e.hi >= -e.lo;
      add_certified(v, false, high ? e.hi : -e.lo, high ? e.hi_time : e.lo_time, loop);
    }
  }
};

}  // namespace

std::unique_ptr<Claim> make_c3_claim() {
  return std::make_unique<C3Uub>();
}

}  // namespace platoon::proofs
