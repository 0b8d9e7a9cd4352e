// String stability of the linear CACC family (docs/model.md §13, docs/claims.md C7 and
// C7-frequency): the closed-form Γ(jω) of the implemented loop against the measured gain, and
// the headway thresholds of CACC and ACC, each checked both ways.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <string>

#include "platoon/core/scenario.hpp"
#include "platoon/io/scenario_io.hpp"
#include "platoon/proofs_numeric/string_stability.hpp"
#include "platoon/proofs_numeric/verification.hpp"

using namespace platoon;

namespace {

// The 8-vehicle chain at headway h; `settle` long enough for the slow modes of a large h to
// have decayed before C7 measures.
core::Scenario cacc(double h, const char* family = "cacc", double settle = 40.0) {
  core::Scenario s = core::cacc_string_scenario(8);
  s.metrics.t_settle = settle;
  s.duration = settle + 60.0;
  s.controller.family = family;
  s.parameters.set("controller.cacc.h", h);
  // The chain starts on its spacing policy d_r + h v0.
  for (std::size_t i = 0; i < s.vehicles.size(); ++i)
    s.vehicles[i].p0[0] = s.vehicles[i].p_hat0[0] = -(10.0 + h * 20.0) * static_cast<double>(i);
  return s;
}

// The asserted C7 verdicts (time domain) of one verified run.
std::vector<proofs::Verdict> c7_of(const core::Scenario& s) {
  std::vector<proofs::Verdict> out;
  for (const auto& v : proofs::verify_scenario(s).verdicts)
    if (v.claim == "C7") out.push_back(v);
  return out;
}
bool all_pass(const std::vector<proofs::Verdict>& vs) {
  for (const auto& v : vs)
    if (v.asserted && !v.pass) return false;
  return !vs.empty();
}

}  // namespace

// Without holds the closed form is Ploeg's (KG + D)/(H(1 + KG)); as ω → 0 every string
// gain of a CACC tends to 1 (the followers track the leader's speed).
TEST(StringStability, ClosedFormReducesToPloegs) {
  proofs::CaccLoop l;  // T_sensor = T_hold = 0
  for (const double w : {0.01, 0.3, 1.0, 7.0}) {
    const std::complex<double> s(0.0, w);
    const auto G = 1.0 / (s * s * (l.tau * s + 1.0));
    const auto K = l.k_p + l.k_d * s;
    const auto ploeg = (K * G + std::exp(-s * l.theta)) / ((1.0 + l.h * s) * (1.0 + K * G));
    EXPECT_NEAR(std::abs(proofs::cacc_gamma(l, w) - ploeg), 0.0, 1e-12) << w;
  }
  EXPECT_NEAR(std::abs(proofs::cacc_gamma(l, 1e-6)), 1.0, 1e-5);
}

// Under periodic triggering the measured gain of every pair agrees with the closed form within
// 2 % (measured: within 0.04 %); the ACC's closed form, the wrong loop, does not.
TEST(StringStability, ClosedFormMatchesMeasuredGainUnderPeriodic) {
  const core::Scenario s = cacc(0.5);
  const auto loop = proofs::cacc_loop(s);
  ASSERT_TRUE(loop.has_value());
  ASSERT_GT(loop->T_hold, 0.0);
  proofs::CaccLoop wrong = *loop;
  wrong.feedforward = false;
  for (const double w : {0.2, 0.5, 2.0}) {
    const proofs::MeasuredGain g = proofs::measure_gain(s, w);
    ASSERT_TRUE(g.finite);
    ASSERT_EQ(g.pair_gain.size(), 7u);
    const double closed = std::abs(proofs::cacc_gamma(*loop, w));
    const double other = std::abs(proofs::cacc_gamma(wrong, w));
    for (const double x : g.pair_gain) {
      EXPECT_LE(std::fabs(x - closed) / closed, 0.02) << "w = " << w;
      EXPECT_GT(std::fabs(x - other) / other, 0.02) << "w = " << w;
    }
  }
}

// h = 0 with θ = 0.02 s: |Γ(j0.5)| ≈ 1.009, so the leader's 0.5 rad/s sinusoid grows down the
// chain and C7 fails; h = 1 s passes.
TEST(StringStability, ZeroHeadwayWithDelayFailsC7AndLargeHeadwayPasses) {
  core::Scenario zero = cacc(0.0);
  ASSERT_GT(zero.channel.delay, 0.0);
  EXPECT_FALSE(all_pass(c7_of(zero)));
  EXPECT_TRUE(all_pass(c7_of(cacc(1.0))));
}

// The framework's thresholds: the smallest string-stable h of the ACC (no feed-forward) is
// larger than the CACC's. Between them, CACC passes C7 and ACC fails it; above both, ACC
// passes. The bisection is consistent: sup|Γ| ≤ 1 just above each threshold, > 1 below.
TEST(StringStability, AccNeedsALargerHeadwayThanCacc) {
  const auto loop = *proofs::cacc_loop(cacc(0.5));
  proofs::CaccLoop c = loop, a = loop;
  a.feedforward = false;
  const double h_cacc = proofs::cacc_min_headway(c), h_acc = proofs::cacc_min_headway(a);
  ASSERT_TRUE(std::isfinite(h_cacc) && std::isfinite(h_acc));
  EXPECT_GT(h_acc, h_cacc);
  for (proofs::CaccLoop* l : {&c, &a}) {
    const double h = l == &c ? h_cacc : h_acc;
    l->h = h * 1.01;
    EXPECT_LE(proofs::cacc_peak_gain(*l).gain, 1.0 + 1e-9);
    l->h = h * 0.99;
    EXPECT_GT(proofs::cacc_peak_gain(*l).gain, 1.0 + 1e-9);
  }
  // Between the thresholds the leader's sinusoid is set where the ACC's |Γ| peaks.
  const double between = (h_cacc + h_acc) / 2.0;
  a.h = between;
  const proofs::PeakGain peak = proofs::cacc_peak_gain(a);
  ASSERT_GT(peak.gain, 1.0);
  for (const char* family : {"cacc", "acc"}) {
    core::Scenario s = cacc(between, family, 100.0);
    s.reference_x.segments.back().omega = peak.omega;
    EXPECT_EQ(all_pass(c7_of(s)), std::string(family) == "cacc") << family << " at h = " << between;
  }
  EXPECT_TRUE(all_pass(c7_of(cacc(h_acc * 1.3, "acc", 150.0))));
}

// C7-frequency can fail: at h = 0 the measured gain exceeds 1 near the peak of |Γ|.
TEST(StringStability, FrequencyClaimFailsWhereGammaExceedsOne) {
  const core::Scenario s = cacc(0.0);
  const proofs::PeakGain peak = proofs::cacc_peak_gain(*proofs::cacc_loop(s));
  ASSERT_GT(peak.gain, 1.0);
  const proofs::Report rep = proofs::verify_scenario(s, {}, {"C7-frequency"}, {peak.omega});
  bool gain_failed = false, agreement_held = false;
  for (const auto& v : rep.verdicts) {
    if (v.claim != "C7-frequency") continue;
    if (v.what.rfind("max |Gamma", 0) == 0) gain_failed = !v.pass;
    if (v.what.rfind("|measured", 0) == 0) agreement_held = v.pass && v.asserted;
  }
  EXPECT_TRUE(gain_failed);
  EXPECT_TRUE(agreement_held);  // the measurement still matches the closed form there
}

// The agreement check can fail: the closed form models a lossless channel, and with half the
// packets lost the held u_{i−1} is older than θ; at 5 rad/s the measured gain departs from it
// by ~12 % (measured 2026-12-15).
TEST(StringStability, AgreementFailsWhereTheClosedFormDoesNotModelTheLoop) {
  core::Scenario s = cacc(0.5);
  s.channel.loss = core::LossModel::bernoulli;
  s.channel.loss_probability = 0.5;
  const proofs::Report rep = proofs::verify_scenario(s, {}, {"C7-frequency"}, {5.0});
  int checked = 0;
  for (const auto& v : rep.verdicts)
    if (v.claim == "C7-frequency" && v.what.rfind("|measured", 0) == 0) {
      ++checked;
      EXPECT_TRUE(v.asserted);
      EXPECT_FALSE(v.pass) << v.measured;
    }
  EXPECT_EQ(checked, 1);
}

// The frequency sweep derives its run's duration (t_settle + whole periods, up to the next
// millisecond): `verify cacc-string --set duration=400 --set metrics.t_settle=200 --omegas 0.2`
// was refused, "duration: must be a whole number of nanoseconds, got 262.833 s", because the
// check took 262.833·1e9's rounding error for a fraction of a nanosecond. Several (t_settle, ω)
// pairs run, and a duration that is not whole nanoseconds is still refused.
TEST(StringStability, DerivedDurationsAreWholeNanoseconds) {
  for (const auto& [t_settle, omega] : {std::pair{200.0, 0.2}, std::pair{137.0, 0.37},
                                        std::pair{40.0, 1.3}, std::pair{333.3, 0.05}}) {
    core::Scenario s = core::cacc_string_scenario(3);
    s.metrics.t_settle = t_settle;
    const proofs::MeasuredGain g = proofs::measure_gain(s, omega);
    EXPECT_TRUE(g.finite) << t_settle << " " << omega;
  }
  core::Scenario s = core::cacc_string_scenario(3);
  s.duration = 262.833;
  EXPECT_TRUE(core::validation_errors(s).empty());
  s.duration = 262.8330000001;  // 0.1 ns past
  const auto e = core::validation_errors(s);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("duration: must be a whole number of nanoseconds"), std::string::npos);
}

// SUMO/Plexe's CACC defaults (examples/benchmarks/plexe-cacc.yaml: cacc-string with the engine
// lag τ = 0.5 s instead of 0.1 s): a slower drive line needs a longer headway to be string
// stable, and Plexe's h = 0.5 s is still above that threshold, so the measured gains of the
// verified run stay at or below 1 and agree with the closed form (C7-frequency asserts both).
TEST(StringStability, PlexeDefaultsNeedALongerHeadwayAndHaveIt) {
  const core::Scenario plexe =
      io::load_scenario(std::string(PLATOON_SOURCE_DIR) + "/examples/benchmarks/plexe-cacc.yaml");
  ASSERT_EQ(plexe.parameters.number("plant.tau"), 0.5);
  const double h_plexe = proofs::cacc_min_headway(*proofs::cacc_loop(plexe));
  const double h_string = proofs::cacc_min_headway(*proofs::cacc_loop(cacc(0.5)));
  std::printf("smallest string-stable h: Plexe's defaults %.4f s, cacc-string %.4f s\n", h_plexe,
              h_string);
  EXPECT_GT(h_plexe, h_string);
  EXPECT_LT(h_plexe, 0.5);
  const proofs::Report rep = proofs::verify_scenario(plexe, {}, {"C7-frequency"});
  bool checked = false;
  for (const proofs::Verdict& v : rep.verdicts)
    if (v.claim == "C7-frequency" && v.asserted) {
      checked = true;
      EXPECT_TRUE(v.pass) << v.what << ": " << v.detail;
    }
  EXPECT_TRUE(checked);
}
