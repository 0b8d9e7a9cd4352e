// The certified minimum inter-event time of `event` on a linear loop (proofs_numeric/src/certified/
// event_zeno.cpp, docs/certification.md): computed with `verify --certify` only, kept by the run
// and by random linear loops, refused with the reason wherever the argument does not cover the
// loop, and C1 says so loudly when a run's interval is below a certified bound.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "platoon/io/scenario_io.hpp"
#include "platoon/proofs_numeric/certified_zeno.hpp"
#include "platoon/proofs_numeric/verification.hpp"

using namespace platoon;

namespace {

const std::string kExample = std::string(PLATOON_SOURCE_DIR) + "/examples/certify/event-lti.yaml";

std::vector<proofs::Verdict> c1_of(const proofs::Report& rep) {
  std::vector<proofs::Verdict> out;
  for (const proofs::Verdict& v : rep.verdicts)
    if (v.claim == "C1") out.push_back(v);
  return out;
}

// Why certified_zeno_bound refuses scenario `s` ("" when it gives a bound).
std::string refusal(const std::vector<std::string>& sets) {
  const core::Scenario s = io::load_scenario(kExample, sets);
  const std::optional<proofs::CertifiedZenoBound> b = proofs::certified_zeno_bound(s, 0.05);
  if (!b) return "(nothing)";
  return b->not_certifiable;
}

}  // namespace

// Every vehicle's C1 verdict is certified, by a bound above the trivial T that the run keeps.
TEST(EventZeno, CertifiesTheExampleAndTheRunKeepsIt) {
  const core::Scenario s = io::load_scenario(kExample);
  const std::vector<proofs::Verdict> c1 = c1_of(proofs::verify_scenario(s, {}, {}, {}, 0.02));
  ASSERT_EQ(c1.size(), s.vehicles.size());
  for (const proofs::Verdict& v : c1) {
    SCOPED_TRACE(v.detail);
    EXPECT_TRUE(v.certified);
    EXPECT_TRUE(v.pass);
    EXPECT_EQ(v.certified_value, v.bound);
    EXPECT_GE(v.bound, 5 * s.measurement.T);  // AV1 10 T, AV2 15 T, AV3 13 T on the example
    EXPECT_GE(v.measured, v.bound);
    EXPECT_NE(v.detail.find("certified: |du_bar/dt| <="), std::string::npos);
  }
}

// Without --certify nothing is computed: C1's bound stays T, and nothing is said about it.
TEST(EventZeno, WithoutCertifyTheBoundIsT) {
  const core::Scenario s = io::load_scenario(kExample);
  for (const proofs::Verdict& v : c1_of(proofs::verify_scenario(s))) {
    EXPECT_FALSE(v.certified);
    EXPECT_EQ(v.bound, s.measurement.T);
    EXPECT_TRUE(std::isnan(v.certified_value));
    EXPECT_EQ(v.detail.find("certifiable"), std::string::npos) << v.detail;
  }
}

// Each loop the argument does not cover is refused naming why, never with a number.
TEST(EventZeno, RefusesEachLoopTheArgumentDoesNotCover) {
  EXPECT_EQ(refusal({}), "");
  EXPECT_NE(refusal({"controller.lti.rate=1"}).find("rate form"), std::string::npos);
  EXPECT_NE(refusal({"controller.lti.K[1][3]=0.1"}).find("reads AV1's packets"), std::string::npos);
  EXPECT_NE(refusal({"controller.lti.lateral=1"}).find("lateral axis"), std::string::npos);
  EXPECT_NE(refusal({"controller.lti.K[0][2]=0.5"}).find("reference's acceleration"),
            std::string::npos);
  EXPECT_NE(refusal({"plant.rate_limit=true"}).find("plant.rate_limit"), std::string::npos);
  EXPECT_NE(refusal({"measurement.zeta_bar=0.02"}).find("measurement.zeta_bar"), std::string::npos);
  EXPECT_NE(refusal({"vehicles[0].cda=0.68"}).find("plant.cda"), std::string::npos);
  EXPECT_NE(refusal({"plant.saturate=true"}).find("plant.saturate"), std::string::npos);
  EXPECT_NE(refusal({"plant.disturbance.ax1=0.1"}).find("plant.disturbance"), std::string::npos);
  EXPECT_NE(refusal({"faults.link_outages=[{from: 1, to: 2, start: 1, end: 2}]"}).find("faults"),
            std::string::npos);
  EXPECT_NE(refusal({"controller.family=paper"}).find("not linear"), std::string::npos);
  // A hold error too large for the loop: s_σ near 1 with a 50 ms sample period.
  EXPECT_NE(refusal({"trigger.s_sigma=0.95", "measurement.T=0.05", "metrics.record_interval=0.2",
                     "duration=5", "metrics.t_settle=2"})
                .find("does not close"),
            std::string::npos);
  // A policy with no provider says so under --certify, and nothing without it.
  const core::Scenario self = io::load_scenario(kExample, {"trigger.policy=self"});
  EXPECT_NE(proofs::certified_zeno_bound(self, 0.02)->not_certifiable.find("trigger.policy self"),
            std::string::npos);
  EXPECT_FALSE(proofs::certified_zeno_bound(self, 0.0).has_value());
  for (const proofs::Verdict& v : c1_of(proofs::verify_scenario(self, {}, {}, {}, 0.02)))
    EXPECT_NE(v.detail.find("not certifiable: trigger.policy self"), std::string::npos) << v.detail;
}

// The property of issue 26 on a sample of random linear loops (the 1,000-case sweep is
// examples/sweeps/event-certified.yaml): random stable gains, input gains, trigger constants and
// sample periods; every vehicle's measured minimum is at least its certified bound.
TEST(EventZeno, TheBoundHoldsOverRandomLinearLoops) {
  std::mt19937_64 rng(26);
  const auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  int certified = 0;
  for (int c = 0; c < 12; ++c) {
    const double T = std::vector<double>{0.001, 0.002, 0.005}[static_cast<std::size_t>(c % 3)];
    const std::vector<std::string> sets = {
        "duration=4",
        "metrics.t_settle=2",
        "controller.lti.K[0][4]=" + std::to_string(uniform(-3, -1)),
        "controller.lti.K[1][12]=" + std::to_string(uniform(0.3, 3)),
        "controller.lti.K[1][13]=" + std::to_string(uniform(0.5, 3)),
        "controller.lti.K[2][10]=" + std::to_string(uniform(-1.5, 0)),
        "vehicles[1].mass=" + std::to_string(uniform(1500, 2200)),
        "trigger.s_sigma=" + std::to_string(uniform(0.05, 0.2)),
        "trigger.s_D=" + std::to_string(uniform(0.03, 0.1)),
        "measurement.T=" + std::to_string(T),
        "reference.x.segments[0].v_end=" + std::to_string(uniform(15, 30))};
    const core::Scenario s = io::load_scenario(kExample, sets);
    for (const proofs::Verdict& v : c1_of(proofs::verify_scenario(s, {}, {}, {}, 0.02))) {
      SCOPED_TRACE(v.detail);
      ASSERT_TRUE(std::isfinite(v.certified_value));
      EXPECT_GE(v.measured, v.certified_value - 1e-9);
      EXPECT_TRUE(v.pass);
      certified += v.certified;
    }
  }
  EXPECT_EQ(certified, 36);
}

// C1 is code under test: a provider whose bound is above what the run does (periodic's intervals
// are T_p, exactly; it claims half the duration) fails C1 and says the certified bound is broken.
TEST(EventZeno, C1FailsARunBelowItsCertifiedBound) {
  const auto fake = [](const core::Scenario& s,
                       double) -> std::optional<proofs::CertifiedZenoBound> {
    proofs::CertifiedZenoBound b;
    b.bound = s.duration / 2;
    b.basis = "a deliberately wrong bound";
    return b;
  };
  ASSERT_TRUE(proofs::register_certified_zeno("periodic", fake));
  struct Unregister {  // removed again for the other tests, whatever happens below
    ~Unregister() { proofs::register_certified_zeno("periodic", nullptr); }
  } unregister;
  const core::Scenario s = io::load_scenario(
      kExample, {"trigger.policy=periodic", "duration=1", "metrics.t_settle=0.5"});
  const std::vector<proofs::Verdict> c1 = c1_of(proofs::verify_scenario(s));
  ASSERT_FALSE(c1.empty());
  for (const proofs::Verdict& v : c1) {
    EXPECT_FALSE(v.pass);
    EXPECT_FALSE(v.certified);
    EXPECT_NE(v.detail.find("AN INTERVAL IS BELOW ITS CERTIFIED BOUND"), std::string::npos)
        << v.detail;
  }
}

// The fake is gone: periodic has no provider again.
TEST(EventZeno, ARemovedProviderIsGone) {
  const core::Scenario s = io::load_scenario(kExample, {"trigger.policy=periodic"});
  EXPECT_FALSE(proofs::certified_zeno_bound(s).has_value());
  EXPECT_NE(proofs::certified_zeno_bound(s, 0.02)->not_certifiable.find("trigger.policy periodic"),
            std::string::npos);
}
