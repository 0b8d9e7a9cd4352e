// Certified ranges of a scenario's loop (proofs_numeric/certified_loop.hpp, `verify --certify`):
// the loop assembled from an lti scenario equals the benchmark's own matrices (ARCH-COMP PLAD01,
// typed independently in tests/io/arch_platoon_model.hpp), encloses a closed form, bounds the
// run, and is refused, with the reason, wherever the loop is not the linear one it models.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "../io/arch_platoon_model.hpp"
#include "plad01_problem.hpp"
#include "platoon/core/topology.hpp"
#include "platoon/io/scenario_io.hpp"
#include "platoon/proofs_numeric/certified_loop.hpp"
#include "platoon/proofs_numeric/linear_reach.hpp"
#include "platoon/proofs_numeric/verification.hpp"

using namespace platoon;

namespace {

const std::string kPlad01 =
    std::string(PLATOON_SOURCE_DIR) + "/examples/benchmarks/arch-plad01.yaml";
// The benchmark itself: the law at every instant, a link down drops out at once.
const std::vector<std::string> kContinuous = {"trigger.policy=continuous",
                                              "controller.lti.timeout=0"};

proofs::CertifiedLoop certify(const core::Scenario& s, const std::vector<core::OutputBound>& outs,
                              double step) {
  const core::PlatoonModel pm = core::build_platoon(s);
  const core::Topology t = core::Topology::build(s.topology, static_cast<int>(s.vehicles.size()));
  return proofs::certify_loop(s, pm, t, outs, step);
}

core::OutputBound output(core::OutputSignal signal, int vehicle, double gain = 1.0) {
  core::OutputBound b;
  b.name = std::string(core::to_string(signal));  // appended piecewise: GCC 12's -Wrestrict
  b.name += "(AV";
  b.name += std::to_string(vehicle);
  b.name += ')';
  b.terms = {{signal, vehicle, gain}};
  return b;
}

// The reason certify_loop gives for scenario `s` (empty: it computed).
std::string refusal(const core::Scenario& s,
                    core::OutputBound b = output(core::OutputSignal::spacing_error, 2)) {
  const proofs::CertifiedLoop loop = certify(s, {b}, 0.05);
  return loop.not_certifiable.empty() ? loop.ranges.at(0).not_certifiable : loop.not_certifiable;
}

}  // namespace

// The scenario's spacing errors e_1..e_3 (AV2..AV4) certified from the loop the scenario
// assembles (13 states: r, ṙ, the vehicles' absolute states) agree with the same method on the
// benchmark's 9 error states, and both lie below the grid minimum the benchmark reaches.
TEST(CertifiedLoop, Plad01ScenarioAgreesWithTheBenchmarksMatrices) {
  const core::Scenario s = io::load_scenario(kPlad01, kContinuous);
  std::vector<core::OutputBound> outs;
  for (int v = 2; v <= 4; ++v) outs.push_back(output(core::OutputSignal::spacing_error, v));
  const proofs::CertifiedLoop loop = certify(s, outs, 0.01);
  ASSERT_EQ(loop.not_certifiable, "");
  EXPECT_EQ(loop.a_lo, -9.0);  // ramps of −9 and +1 m/s², holds
  EXPECT_EQ(loop.a_hi, 1.0);
  EXPECT_EQ(loop.modes, 2);
  EXPECT_EQ(loop.switches, 3);
  EXPECT_EQ(loop.step, 0.01);

  const proofs::LinearReachResult bench = proofs::certify_linear_reach(
      platoon_test::plad01_problem(2000, -std::numeric_limits<double>::infinity()));
  for (int j = 0; j < 3; ++j) {
    const auto exact = arch_platoon::plad01_reachable_min(j + 1, 0.01, 1, 20, -9, 1);
    const double mine = loop.ranges[static_cast<std::size_t>(j)].lo;
    std::printf("e%d: scenario's loop >= %.4f, benchmark's matrices >= %.4f, grid minimum %.4f\n",
                j + 1, mine, bench.outputs[j].certified_lo, exact.value);
    EXPECT_LE(mine, exact.value);
    EXPECT_NEAR(mine, bench.outputs[j].certified_lo, 0.01);
  }
}

// verify --certify on PLAD01: every BND bound and C6 certified, each certified value on the safe
// side of the run's; a bound between the two is held on the run but not certified, one the run
// breaks is falsified — the certified value never stands in for a failing run.
TEST(CertifiedLoop, VerdictsCarryTheCertifiedValue) {
  core::Scenario s = io::load_scenario(kPlad01, kContinuous);
  for (const auto& [name, lo] : {std::pair<const char*, double>{"tight", -26}, {"broken", -5}}) {
    core::OutputBound b = output(core::OutputSignal::spacing_error, 2);
    b.name = name;
    b.lo = lo;
    s.metrics.bounds.push_back(b);
  }
  const proofs::Report rep = proofs::verify_scenario(s, {}, {}, {}, 0.02);
  int certified = 0;
  for (const proofs::Verdict& v : rep.verdicts) {
    if (v.claim != "bounds" && v.claim != "C6") continue;
    SCOPED_TRACE(v.what);
    ASSERT_TRUE(std::isfinite(v.certified_value)) << v.detail;
    EXPECT_LE(v.certified_value, v.measured);  // sound: the run is one of the loop's
    EXPECT_EQ(v.detail.find("PAST ITS CERTIFIED VALUE"), std::string::npos);
    if (v.what.rfind("tight", 0) == 0) {
      EXPECT_TRUE(v.pass);
      EXPECT_STREQ(proofs::verdict_kind(v), "held on runs");
      EXPECT_NE(v.detail.find("not proved"), std::string::npos) << v.detail;
    } else if (v.what.rfind("broken", 0) == 0) {
      EXPECT_FALSE(v.pass);
      EXPECT_STREQ(proofs::verdict_kind(v), "falsified");
    } else {
      EXPECT_STREQ(proofs::verdict_kind(v), "certified") << v.detail;
      ++certified;
    }
  }
  EXPECT_EQ(certified, 10);  // nine BND bounds and C6
}

// One vehicle, critically damped on its error to the reference: ë = −e − 2ė, e(0) = 1 m, the
// leader at constant speed (its box [0, 0]): e(t) = (1 + t) e^{−t}, ė(t) = −t e^{−t}.
TEST(CertifiedLoop, EnclosesAClosedForm) {
  const core::Scenario s = io::parse_scenario(R"(
base: lti-cacc
duration: 10
trigger: {policy: continuous}
channel: {delay: 0}
reference: {x: {p0: 0, v0: 20, segments: [{kind: hold, duration: 10}]}}
vehicles:
  - {mass: 1800, mass_actuator: 1800, c_r: 0, cda: 0, p0: [1, 0], v0: [20, 0], p_hat0: [1, 0], v_hat0: [20, 0], delta: [0, 0]}
controller:
  lti:
    K: [[1, 2, 1, -1, -2, 0, 0, 0, 0]]
    rates: [[0]]
)",
                                              "closed-form");
  const proofs::CertifiedLoop loop = certify(
      s,
      {output(core::OutputSignal::spacing_error, 1), output(core::OutputSignal::relative_speed, 1)},
      0.01);
  ASSERT_EQ(loop.not_certifiable, "");
  EXPECT_EQ(loop.a_lo, 0.0);
  EXPECT_EQ(loop.a_hi, 0.0);
  const double e_min = 11.0 * std::exp(-10.0), rel_max = std::exp(-1.0);  // ṙ − v = −ė
  const proofs::CertifiedRange& e = loop.ranges[0];
  const proofs::CertifiedRange& rel = loop.ranges[1];
  EXPECT_LE(e.lo, e_min);
  EXPECT_GE(e.lo, e_min - 1e-3);
  EXPECT_GE(e.hi, 1.0);
  EXPECT_LE(e.hi, 1.0 + 1e-3);
  EXPECT_GE(rel.hi, rel_max);
  EXPECT_LE(rel.hi, rel_max + 1e-3);
  EXPECT_LE(rel.lo, 0.0);
  EXPECT_GE(rel.lo, -1e-3);
}

// The reference's acceleration box: a sine's peak A ω on either side, a quintic's 15/8 Δv/D.
TEST(CertifiedLoop, TheInputBoxCoversTheReference) {
  core::Scenario s = io::load_scenario(kPlad01, kContinuous);
  s.reference_x.segments = {{core::SpeedSegment::Kind::sine, 4, 0, 0.5, 2.0},
                            {core::SpeedSegment::Kind::quintic, 4, 26, 0, 0}};
  const proofs::CertifiedLoop loop = certify(s, {output(core::OutputSignal::gap, 2)}, 0.05);
  ASSERT_EQ(loop.not_certifiable, "");
  // v after the sine: 30 + 0.5 sin 8 = 30.4947; the quintic to 26 peaks at 15/8·(−4.4947)/4.
  EXPECT_LE(loop.a_lo, 1.875 * (26 - (30 + 0.5 * std::sin(8.0))) / 4);
  EXPECT_GT(loop.a_lo, 1.875 * (26 - (30 + 0.5 * std::sin(8.0))) / 4 - 1e-12);
  EXPECT_GE(loop.a_hi, 1.0);  // the sine's A ω
  EXPECT_LT(loop.a_hi, 1.0 + 1e-12);
}

// Each way out, with its reason, never a number.
TEST(CertifiedLoop, NotCertifiableSaysWhy) {
  const auto with = [](std::vector<std::string> extra) {
    std::vector<std::string> all = kContinuous;
    all.insert(all.end(), extra.begin(), extra.end());
    return io::load_scenario(kPlad01, all);
  };
  EXPECT_NE(refusal(io::load_scenario("linear")).find("nonlinear family"), std::string::npos);
  EXPECT_NE(refusal(io::load_scenario(kPlad01)).find("trigger.policy periodic"), std::string::npos);
  EXPECT_NE(refusal(with({"vehicles[1].cda=0.6"})).find("plant.cda"), std::string::npos);
  EXPECT_NE(refusal(with({"plant.disturbance.ax1=10"})).find("plant.disturbance"),
            std::string::npos);
  EXPECT_NE(refusal(with({"faults.force_pulses=[{vehicle: 2, force: [100, 0], start: 1, end: 2}]"}))
                .find("faults.force_pulses"),
            std::string::npos);
  EXPECT_NE(refusal(with({"controller.lti.timeout=0.05"})).find("controller.lti.timeout"),
            std::string::npos);
  EXPECT_NE(refusal(with({}), output(core::OutputSignal::lateral_error, 2)).find("lateral"),
            std::string::npos);
  EXPECT_NE(refusal(with({}), output(core::OutputSignal::u_x, 1)).find("static law"),
            std::string::npos);
  // A switch between sample instants, where the run switches later: 5.0001 s at T = 1 ms.
  EXPECT_NE(refusal(with({"faults.link_outages[0].start=5.0001"})).find("between sample"),
            std::string::npos);
  // A switch off every grid of at most the step (and at most 4 times as many steps): 5.001 s.
  EXPECT_NE(refusal(with({"faults.link_outages[0].start=5.001"})).find("no grid"),
            std::string::npos);
  // A loop that diverges, AV1's speed like e^{1000 t}: the enclosure is not finite.
  EXPECT_NE(refusal(with({"controller.lti.K[0][4]=1000"})).find("not finite"), std::string::npos);
}

// An output the certifier cannot take leaves the others theirs.
TEST(CertifiedLoop, OneOutputsRefusalLeavesTheOthers) {
  const core::Scenario s = io::load_scenario(kPlad01, kContinuous);
  const proofs::CertifiedLoop loop = certify(
      s, {output(core::OutputSignal::lateral_error, 2), output(core::OutputSignal::gap, 2)}, 0.05);
  ASSERT_EQ(loop.not_certifiable, "");
  EXPECT_NE(loop.ranges[0].not_certifiable.find("lateral"), std::string::npos);
  EXPECT_EQ(loop.ranges[1].not_certifiable, "");
  EXPECT_GT(loop.ranges[1].lo, 0.0);  // the gap to AV1: 50 m less e_1's worst
}

// A run past its certified value is a bug and is said so; nothing it says is then certified. A
// value that proves the bound certifies a passed verdict; one beyond the bound does not.
TEST(CertifiedLoop, ARunPastItsCertifiedValueIsCalledABug) {
  const proofs::CertifiedLoop loop;  // its basis only
  proofs::Verdict past =
      proofs::make_verdict("bounds", "y", 0, -5.0, proofs::Sense::at_least, -10.0);
  proofs::add_certified(past, true, -4.0, 1.0, loop);  // the run reached −5 < −4
  EXPECT_TRUE(past.pass);
  EXPECT_FALSE(past.certified);
  EXPECT_NE(past.detail.find("PAST ITS CERTIFIED VALUE"), std::string::npos) << past.detail;
  proofs::Verdict ok = proofs::make_verdict("bounds", "y", 0, -5.0, proofs::Sense::at_least, -10.0);
  proofs::add_certified(ok, true, -6.0, 1.0, loop);
  EXPECT_TRUE(ok.certified);
  EXPECT_EQ(ok.certified_value, -6.0);
  proofs::Verdict loose =
      proofs::make_verdict("bounds", "y", 0, -5.0, proofs::Sense::at_least, -10.0);
  proofs::add_certified(loose, true, -11.0, 1.0, loop);
  EXPECT_FALSE(loose.certified);
  EXPECT_NE(loose.detail.find("not proved"), std::string::npos);
  proofs::Verdict upper = proofs::make_verdict("bounds", "y", 0, 3.0, proofs::Sense::at_most, 4.0);
  proofs::add_certified(upper, false, 3.5, 1.0, loop);
  EXPECT_TRUE(upper.certified);
}

// C3's longitudinal verdicts carry the certified largest |spacing error| over [t_settle,
// duration]: never below the run's, certified exactly where it is within the radius. On the
// example under `continuous`, AV2 and AV3 are proved within 0.5 m; AV1 is not (a leader
// accelerating at 1 m/s² throughout keeps its error near 1 m), and its detail says so.
TEST(CertifiedLoop, C3CarriesTheCertifiedUltimateError) {
  const core::Scenario s =
      io::load_scenario(std::string(PLATOON_SOURCE_DIR) + "/examples/certify/event-lti.yaml",
                        {"trigger.policy=continuous"});
  int longitudinal = 0;
  for (const proofs::Verdict& v : proofs::verify_scenario(s, {}, {}, {}, 0.02).verdicts) {
    if (v.claim != "C3") continue;
    SCOPED_TRACE(v.detail);
    if (v.axis != 0) {
      EXPECT_TRUE(std::isnan(v.certified_value));
      continue;
    }
    ++longitudinal;
    ASSERT_TRUE(std::isfinite(v.certified_value));
    EXPECT_GE(v.certified_value, v.measured);  // sound: the run is one of the loop's
    EXPECT_EQ(v.certified, v.pass && v.certified_value <= v.bound);
    EXPECT_EQ(v.certified, v.vehicle != 1);
    if (v.vehicle == 1) {
      EXPECT_NE(v.detail.find("beyond the bound: not proved"), std::string::npos);
    }
  }
  EXPECT_EQ(longitudinal, 3);
}
