// bounds (docs/claims.md "bounds"): each output bound of the scenario (metrics.bounds,
// core/output_bound.hpp), y(t) = Σ gain · signal(vehicle, t) at every sample instant in
// [start, end), within [lo, hi]. One verdict per finite side, with the worst value and when.
// No bounds in the scenario: no verdicts.
#include "builtin.hpp"

#include <cmath>
#include <optional>

#include "platoon/core/output_bound.hpp"
#include "platoon/proofs_numeric/certified_loop.hpp"

namespace platoon::proofs {

namespace {

using core::OutputSignal;

// Signal `sig` of vehicle index i at sample k.
double signal_at(const RunRecord& r, OutputSignal sig, std::size_t i, std::size_t k) {
  const rt::SampleRow& s = r.rec.samples[i][k];
  const int st = r.model.vehicles[i].axis_stride();
  const auto x = [&](int axis, int slot) {
    return s.x[static_cast<std::size_t>(axis * st + slot)];
  };
  const double p = x(0, core::slot::p), v = x(0, core::slot::v);
  // The one ahead: vehicle i − 1 at the same instant, or the reference for AV1.
  const auto ahead = [&](int slot) {
    if (i == 0) {
      const core::ReferenceSample ref = r.model.reference.at(s.t, 0);
      return slot == core::slot::p ? ref.p : ref.v;
    }
    const rt::SampleRow& prev = r.rec.samples[i - 1][k];
    return prev.x[static_cast<std::size_t>(slot)];
  };
  switch (sig) {
    case OutputSignal::spacing_error:
      return core::longitudinal_error(r.model, i, p, i > 0 ? ahead(core::slot::p) : 0.0,
                                      r.model.reference.at(s.t, 0).p, v);
    case OutputSignal::lateral_error:
      return core::lateral_error(r.model, i, x(1, core::slot::p), r.model.reference.at(s.t, 1).p);
    case OutputSignal::gap:
      return ahead(core::slot::p) - p;
    case OutputSignal::relative_speed:
      return ahead(core::slot::v) - v;
    case OutputSignal::p_x:
      return p;
    case OutputSignal::p_y:
      return x(1, core::slot::p);
    case OutputSignal::v_x:
      return v;
    case OutputSignal::v_y:
      return x(1, core::slot::v);
    case OutputSignal::u_x:
      return s.u[0];
    case OutputSignal::u_y:
      return s.u[1];
  }
  return NAN;
}

std::string output_text(const core::OutputBound& b) {
  std::string t;
  for (const core::OutputTerm& term : b.terms) {
    if (!t.empty()) t += " + ";
    if (term.gain != 1.0) t += fmt::format("{:g}*", term.gain);
    t += fmt::format("{}(AV{})", core::to_string(term.signal), term.vehicle);
  }
  return t;
}

class Bounds final : public Claim {
 public:
  std::string_view name() const noexcept override { return "bounds"; }
  std::string_view title() const noexcept override {
    return "output bounds: each of metrics.bounds within [lo, hi] on its window";
  }
  std::string_view scope() const noexcept override {
    return "asserted: every output bound the scenario lists (none: no verdict), at every sample "
           "instant of its window";
  }

  bool applies_to_scenario(const core::Scenario& s) const override {
    return !s.metrics.bounds.empty();
  }

  ClaimResult check(const RunRecord& r) const override {
    ClaimResult out;
    const std::vector<core::OutputBound>& bounds = r.scenario.metrics.bounds;
    std::optional<CertifiedLoop> loop;
    if (r.certify_step > 0.0)
      loop = certify_loop(r.scenario, r.model, r.topology, bounds, r.certify_step);
    for (std::size_t ib = 0; ib < bounds.size(); ++ib) {
      const core::OutputBound& b = bounds[ib];
      double lo_v = INFINITY, hi_v = -INFINITY, lo_t = NAN, hi_t = NAN;
      std::size_t n = 0;
      const std::size_t samples = r.rec.samples.empty() ? 0 : r.rec.samples[0].size();
      for (std::size_t k = 0; k < samples; ++k) {
        const double t = r.rec.samples[0][k].t;
        if (t < b.start || t >= b.end) continue;
        double y = 0.0;
        for (const core::OutputTerm& term : b.terms)
          y += term.gain * signal_at(r, term.signal, static_cast<std::size_t>(term.vehicle - 1), k);
        ++n;
        if (!(y >= lo_v)) lo_v = y, lo_t = t;  // a NaN is kept: it never passes
        if (!(y <= hi_v)) hi_v = y, hi_t = t;
      }
      const std::string y = output_text(b);
      const auto add = [&](Verdict vd, double t, bool lower) {
        vd.time = t;
        vd.require(n > 0);
        vd.detail =
            n > 0 ? fmt::format("{} = {}: {} sample instants in [{:g}, {:g}) s", b.name, y, n,
                                b.start, b.end)
                  : fmt::format("{}: no sample instant in [{:g}, {:g}) s", b.name, b.start, b.end);
        if (loop && !loop->not_certifiable.empty()) add_not_certifiable(vd, loop->not_certifiable);
        if (loop && loop->not_certifiable.empty()) {
          const CertifiedRange& range = loop->ranges[ib];
          if (!range.not_certifiable.empty())
            add_not_certifiable(vd, range.not_certifiable);
          else
            add_certified(vd, lower, lower ? range.lo : range.hi,
                          lower ? range.lo_time : range.hi_time, *loop);
        }
        out.verdicts.push_back(std::move(vd));
      };
      if (std::isfinite(b.lo))
        add(make_verdict(name(), fmt::format("{}: min {}", b.name, y), 0, lo_v, Sense::at_least,
                         b.lo),
            lo_t, true);
      if (std::isfinite(b.hi))
        add(make_verdict(name(), fmt::format("{}: max {}", b.name, y), 0, hi_v, Sense::at_most,
                         b.hi),
            hi_t, false);
    }
    return out;
  }
};

}  // namespace

std::unique_ptr<Claim> make_bounds_claim() {
  return std::make_unique<Bounds>();
}

}  // namespace platoon::proofs
