// Every claim checker is code under test: for each registered claim, a synthetic recording that
// must fail it and one that must pass it (docs/claims.md, "Checkers are tested to fail"). Each
// test says why its expected answer is obvious.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "platoon/core/paper_controller.hpp"
#include "platoon/io/scenario_io.hpp"
#include "platoon/proofs_numeric/random_case.hpp"
#include "platoon/proofs_numeric/verification.hpp"

using namespace platoon;
namespace fs = std::filesystem;

namespace {

// A recording of AV1 alone on `linear`'s model, filled in by each test.
struct Trace {
  core::Scenario s = core::linear_scenario();
  core::PlatoonModel pm = core::build_platoon(s);
  core::Topology topology = core::Topology::build(s.topology, 4);
  rt::Recording rec;
  rt::PlatoonMetrics metrics;
  Trace() {
    rec.samples.resize(1);
    rec.triggers.resize(1);
    rec.arrivals.resize(1);
    metrics.vehicles.resize(1);
    metrics.min_pairwise_distance = 9.0;
  }
  proofs::RunRecord record() const { return {s, pm, topology, rec, metrics}; }
  std::vector<proofs::Verdict> check(const char* id) const {
    return proofs::claim(id).check(record()).verdicts;
  }
  // Triggers of AV1 with the given gaps (the first at t = 0), each ended by `term`.
  void triggers(std::initializer_list<double> gaps, core::TriggerTerm term, double udot) {
    double t = 0;
    rt::TriggerRecord first;
    first.u[0] = 1.0;
    first.u_dot[0] = udot;
    first.u_dot[1] = 0.0;
    rec.triggers[0].push_back(first);
    for (double gap : gaps) {
      rt::TriggerRecord r = first;
      t += gap;
      r.t = t;
      r.since_last = gap;
      r.ended_by = term;
      rec.triggers[0].push_back(r);
    }
  }
  // Sample rows of AV1 from 0 to 20 s every 10 ms: on the reference in both axes, plus `e(t)` on
  // the longitudinal position, with exact estimates and z1 = z(t).
  template <class E, class Z>
  void samples(E e, Z z) {
    const int st = pm.vehicles[0].axis_stride();
    for (int k = 0; k <= 2000; ++k) {
      rt::SampleRow r;
      r.t = 0.01 * k;
      r.x[core::slot::p] = pm.reference.at(r.t, 0).p + pm.vehicles[0].delta[0] + e(r.t);
      r.x[static_cast<std::size_t>(st + core::slot::p)] =
          pm.reference.at(r.t, 1).p + pm.vehicles[0].delta[1];
      for (int a = 0; a < 2; ++a)  // perfect estimates: no observer-error term in V
        r.x[static_cast<std::size_t>(a * st + core::paper_slot::p_hat)] =
            r.x[static_cast<std::size_t>(a * st + core::slot::p)];
      r.z1[0] = z(r.t);
      rec.samples[0].push_back(r);
    }
  }
};

int run_binary(const std::string& args, std::string& out) {
  FILE* p = popen((std::string(PLATOON_BINARY) + " " + args + " 2>/dev/null").c_str(), "r");
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int st = pclose(p);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

}  // namespace

// Every registered claim has its must-fail and must-pass cases in this file (C7-frequency's in
// test_string_stability.cpp): registering a claim without adding them makes this test fail.
TEST(Claims, EveryRegisteredClaimIsTestedToFail) {
  const std::set<std::string> tested = {"C1", "C2", "C3", "C3-trend",     "C4",
                                        "C5", "C6", "C7", "C7-frequency", "bounds"};
  std::set<std::string> registered;
  for (const auto* c : proofs::claims().all()) registered.emplace(c->name());
  EXPECT_EQ(registered, tested);
}

// The verdict helper owns the margin's sign and pass/fail: a ≤ claim at its bound passes with
// margin 0, a NaN never passes, `above` is strict.
TEST(Claims, VerdictHelper) {
  using proofs::Sense;
  auto v = proofs::make_verdict("X", "q", 1, 2.0, Sense::at_most, 3.0);
  EXPECT_TRUE(v.pass);
  EXPECT_DOUBLE_EQ(v.margin, 1.0);
  v = proofs::make_verdict("X", "q", 1, 3.0, Sense::at_most, 3.0);
  EXPECT_TRUE(v.pass);
  v = proofs::make_verdict("X", "q", 1, 2.0, Sense::at_least, 3.0);
  EXPECT_FALSE(v.pass);
  EXPECT_DOUBLE_EQ(v.margin, -1.0);
  EXPECT_TRUE(proofs::make_verdict("X", "q", 1, 2.0, Sense::at_least, 3.0, 1.5).pass);
  EXPECT_FALSE(proofs::make_verdict("X", "q", 1, 0.0, Sense::above, 0.0).pass);
  for (auto s : {Sense::at_most, Sense::at_least, Sense::above})
    EXPECT_FALSE(proofs::make_verdict("X", "q", 1, NAN, s, 0.0, 1.0).pass);
  EXPECT_FALSE(proofs::make_verdict("X", "q", 1, 2.0, Sense::at_most, 3.0).require(false).pass);
}

// Intervals 1, 2, 3 ms: the minimum is 1 ms. With |u̇̂| = 100, τ_rule = 0.05/100 = 0.5 ms ≤ 1 ms:
// pass. With u̇̂ = 0 the rule's floor is s_D/s_Λ = 50 ms, which 1 ms violates: fail.
TEST(C1, MinIntervalAgainstTauRule) {
  Trace tr;
  tr.triggers({0.001, 0.002, 0.003}, core::TriggerTerm::rule, 100.0);
  auto v = tr.check("C1");
  ASSERT_EQ(v.size(), 1u);
  EXPECT_DOUBLE_EQ(v[0].measured, 0.001);
  EXPECT_DOUBLE_EQ(v[0].time, 0.001);
  EXPECT_NEAR(v[0].bound, 0.0005, 1e-15);
  EXPECT_TRUE(v[0].pass);
  for (auto& r : tr.rec.triggers[0]) r.u_dot[0] = 0.0;
  v = tr.check("C1");
  EXPECT_NEAR(v[0].bound, 0.05, 1e-15);
  EXPECT_FALSE(v[0].pass);
}

// periodic is held to T_p = 1 ms: a 0.5 ms interval fails it, 1 ms intervals pass.
TEST(C1, PeriodicHeldToItsPeriod) {
  Trace tr;
  tr.s.trigger.policy = "periodic";
  tr.triggers({0.001, 0.001}, core::TriggerTerm::periodic, NAN);
  EXPECT_TRUE(tr.check("C1")[0].pass);
  tr.triggers({0.0005}, core::TriggerTerm::periodic, NAN);
  EXPECT_FALSE(tr.check("C1")[0].pass);
}

// self+guard holds only rule-set intervals to τ_rule: a 10 µs guard-ended interval is reported
// beside the bound, a 10 µs rule-ended one fails (τ_rule = 0.05/100 = 0.5 ms).
TEST(C1, SelfGuardBoundsOnlyRuleSetIntervals) {
  Trace tr;
  tr.s.trigger.policy = "self+guard";
  tr.triggers({0.001, 0.00001, 0.002}, core::TriggerTerm::rule, 100.0);
  tr.rec.triggers[0][2].ended_by = core::TriggerTerm::guard;
  auto v = tr.check("C1");
  EXPECT_TRUE(v[0].pass) << v[0].detail;
  EXPECT_DOUBLE_EQ(v[0].measured, 0.001);
  EXPECT_NE(v[0].detail.find("1 intervals ended by guard"), std::string::npos) << v[0].detail;
  tr.rec.triggers[0][2].ended_by = core::TriggerTerm::rule;
  EXPECT_FALSE(tr.check("C1")[0].pass);
}

// u = 1 gives the threshold 0.1·1 + 0.05 = 0.15; ū = 1 − 0.075 makes ρ = 0.5 everywhere (pass),
// and ū = 1 − 0.225 at t = 7 ms makes ρ = 1.5 there, which fails C2 where it is asserted (event)
// and is only reported under self.
TEST(C2, HoldErrorRatio) {
  Trace tr;
  for (int k = 0; k < 10; ++k) {
    rt::SampleRow r;
    r.t = 0.001 * k;
    r.u[0] = 1.0;
    r.u_bar[0] = 1.0 - 0.075;
    tr.rec.samples[0].push_back(r);
  }
  tr.s.trigger.policy = "event";
  auto v = tr.check("C2");
  EXPECT_NEAR(v[0].measured, 0.5, 1e-12);
  EXPECT_TRUE(v[0].pass);
  tr.rec.samples[0][7].u_bar[0] = 1.0 - 0.225;
  v = tr.check("C2");
  EXPECT_NEAR(v[0].measured, 1.5, 1e-12);
  EXPECT_DOUBLE_EQ(v[0].time, 0.007);
  EXPECT_FALSE(v[0].pass);
  EXPECT_TRUE(v[0].asserted);
  tr.s.trigger.policy = "self";
  v = tr.check("C2");
  EXPECT_FALSE(v[0].asserted);
}

// AV1 10 cm off the reference after t_settle = 15 s: within spacing_uub = 0.5 m (pass). 70 cm
// off at t ∈ [16, 17): outside (fail, at t = 16). A NaN in the state fails even with no error.
TEST(C3, UltimateBound) {
  Trace tr;
  tr.samples([](double) { return 0.1; }, [](double) { return 0.0; });
  auto v = tr.check("C3");
  ASSERT_EQ(v.size(), 2u);
  EXPECT_NEAR(v[0].measured, 0.1, 1e-6);
  EXPECT_TRUE(v[0].pass);
  EXPECT_TRUE(v[1].pass);
  Trace off;
  off.samples([](double t) { return t >= 16 && t < 17 ? 0.7 : 0.1; }, [](double) { return 0.0; });
  v = off.check("C3");
  EXPECT_FALSE(v[0].pass);
  EXPECT_NEAR(v[0].time, 16.0, 1e-9);
  Trace nan;
  nan.samples([](double) { return 0.0; }, [](double) { return 0.0; });
  nan.rec.samples[0][1800].x[core::paper_slot::v_hat] = NAN;
  v = nan.check("C3");
  EXPECT_FALSE(v[0].pass);
  EXPECT_FALSE(v[1].pass);
}

// V = ½ z1² + (a constant weight-error part). z1 = 10 e^{−t} decays exponentially onto the
// constant: the envelope fits (pass). z1 = t grows, so V(20) > V(15) ≥ β/α and no envelope
// through V(0) can cover it (fail).
TEST(C4, LyapunovEnvelope) {
  Trace decay;
  decay.samples([](double) { return 0.0; }, [](double t) { return 10.0 * std::exp(-t); });
  auto v = decay.check("C4");
  ASSERT_EQ(v.size(), 2u);
  EXPECT_TRUE(v[0].pass) << v[0].detail;
  EXPECT_TRUE(v[0].asserted);
  EXPECT_FALSE(v[1].asserted);
  Trace grow;
  grow.samples([](double) { return 0.0; }, [](double t) { return t; });
  v = grow.check("C4");
  EXPECT_FALSE(v[0].pass) << v[0].detail;
  EXPECT_GT(v[0].measured, 0.0);
}

// AV3 isolated: no spanning tree and an eigenvalue 0 of H: C5 fails, and both sides agree.
// The predecessor chain is admissible with every eigenvalue 1: pass.
TEST(C5, IsolatedVehicleFails) {
  Trace tr;
  tr.topology = core::Topology(4, {{0, 1}, {1, 2}, {2, 4}});
  const auto v = tr.check("C5");
  EXPECT_FALSE(v[0].pass);
  EXPECT_EQ(v[0].detail.find("BUG"), std::string::npos) << v[0].detail;
  Trace chain;
  EXPECT_TRUE(chain.check("C5")[0].pass);
  EXPECT_NEAR(chain.check("C5")[0].measured, 1.0, 1e-12);
}

// min_distance 5 m: 9 m passes, 4 m fails, and a reversed spacing fails at any distance.
TEST(C6, Safety) {
  Trace tr;
  EXPECT_TRUE(tr.check("C6")[0].pass);
  tr.metrics.min_pairwise_distance = 4.0;
  EXPECT_FALSE(tr.check("C6")[0].pass);
  tr.metrics.min_pairwise_distance = 9.0;
  tr.metrics.spacing_reversed = true;
  EXPECT_FALSE(tr.check("C6")[0].pass);
}

// The whole pipeline on `linear` under self+guard: C1, C3, C5, C6 and the asserted C2 hold;
// C4 and C7 fail there (docs/verification.md findings), and C7 must keep failing until that
// finding is revisited.
TEST(Verify, LinearSelfGuard) {
  core::Scenario s = core::linear_scenario();
  s.trigger.policy = "self+guard";
  const proofs::Report rep = proofs::verify_scenario(s);
  bool c7_fails = false;
  for (const auto& v : rep.verdicts) {
    if (v.claim == "C7") c7_fails = c7_fails || (v.asserted && !v.pass);
    if (v.claim != "C4" && v.claim != "C7") {
      EXPECT_TRUE(v.pass) << v.claim << " AV" << v.vehicle << ": " << v.detail;
    }
  }
  EXPECT_TRUE(c7_fails);
  // C4: V and its tracking part; C7: l2 and peak gain for each of the 3 pairs.
  EXPECT_EQ(rep.verdicts.size(), 4u + 4u + 8u + 2u + 1u + 1u + 6u);
}

// The exit code agrees with the printed table: 3 exactly when some asserted claim prints FAIL.
TEST(Verify, ExitCodeMatchesTable) {
  std::string out;
  const int code = run_binary(
      "verify linear --json " + (fs::path(testing::TempDir()) / "v1" / "verify.json").string(),
      out);
  const bool failed = out.find(" FAIL ") != std::string::npos;
  EXPECT_EQ(code, failed ? 3 : 0) << out;
  const auto j =
      nlohmann::json::parse(std::ifstream(fs::path(testing::TempDir()) / "v1" / "verify.json"));
  EXPECT_EQ(j["all_asserted_pass"].get<bool>(), !failed);
  EXPECT_EQ(j["details"]["C1"].size(), 4u);
  EXPECT_TRUE(fs::exists(fs::path(testing::TempDir()) / "v1" / "lyapunov.csv"));
}

// A failing case written as YAML reproduces its failure through `platoon verify FILE`. C4 fails
// on every random case (docs/verification.md finding 2), so seed 1 is such a case; the test
// fails, rather than skipping, if it is not.
TEST(Verify, CounterexampleYamlReproduces) {
  const core::Scenario s = proofs::random_case(proofs::draw_case(1, 2, 6, 5.0));
  const proofs::Report rep = proofs::verify_scenario(s);
  const auto bad = std::find_if(rep.verdicts.begin(), rep.verdicts.end(),
                                [](const auto& v) { return v.asserted && !v.pass; });
  ASSERT_NE(bad, rep.verdicts.end()) << "seed 1 no longer fails any asserted claim";
  const fs::path dir = fs::path(testing::TempDir()) / "repro";
  fs::create_directories(dir);
  std::ofstream(dir / "case.yaml") << io::to_yaml_string(s);
  std::string out;
  EXPECT_EQ(run_binary("verify " + (dir / "case.yaml").string() + " --json " +
                           (dir / "verify.json").string(),
                       out),
            3);
  const auto j = nlohmann::json::parse(std::ifstream(dir / "verify.json"));
  bool same = false;
  for (const auto& v : j["verdicts"])
    same =
        same || (v["claim"] == bad->claim && !v["pass"].get<bool>() &&
                 v["vehicle"] == (bad->vehicle ? nlohmann::json("AV" + std::to_string(bad->vehicle))
                                               : nlohmann::json("all")));
  EXPECT_TRUE(same) << bad->claim << " did not fail again";
  EXPECT_EQ(j["fingerprint"].get<std::string>().size(), 16u);
}

// verify --random (an alias of a sweep, docs/sweeps.md): the output files are byte-identical
// whatever the thread count.
TEST(Verify, RandomSweepIndependentOfJobs) {
  const fs::path a = fs::path(testing::TempDir()) / "vr_j1",
                 b = fs::path(testing::TempDir()) / "vr_j2";
  fs::remove_all(a);
  fs::remove_all(b);
  std::string out;
  const std::string common = "verify --random 4 --vehicles 2..5 --duration 2 --seed 11 ";
  const int c1 = run_binary(common + "--jobs 1 --out " + a.string(), out);
  const int c2 = run_binary(common + "--jobs 2 --out " + b.string(), out);
  EXPECT_EQ(c1, c2);
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  for (const char* f : {"results.jsonl", "summary.json", "sweep.yaml"}) {
    const std::string ja = slurp(a / f);
    EXPECT_GT(ja.size(), 100u) << f;
    EXPECT_EQ(ja, slurp(b / f)) << f;
  }
}

namespace {
core::Scenario trend_case(const std::string& policy, double delay) {
  core::Scenario s = core::linear_scenario();
  s.duration = 10.0;
  s.metrics.t_settle = 5.0;
  s.trigger.policy = policy;
  s.channel.delay = delay;
  return s;
}
// The trend claim on a scenario, with its verdicts and its points (details).
proofs::ClaimResult trend(const core::Scenario& s) {
  rt::Executor ex(s);
  rt::Recorder rec;
  rt::MetricsSink metrics;
  rt::SinkList sinks;
  sinks.add(rec);
  sinks.add(metrics);
  ex.run(sinks);
  const core::Topology topology = core::Topology::build(s.topology, 4);
  return proofs::claim("C3-trend")
      .check({s, ex.model(), topology, rec.recording(), metrics.metrics()});
}
}  // namespace

// Under `periodic` s_sigma and s_D play no part: the three runs are identical, b does not
// change, the growth is exactly 0 and the trend passes.
TEST(C3Trend, PassesWhereTheConstantsDoNothing) {
  const auto r = trend(trend_case("periodic", 0.0));
  ASSERT_EQ(r.verdicts.size(), 2u);
  for (const auto& v : r.verdicts) {
    EXPECT_EQ(v.measured, 0.0) << v.detail;
    EXPECT_TRUE(v.pass);
  }
}

// A measured counterexample, not an obvious one: with a 50 ms channel delay under `event`, b
// grows along both shrinking sequences (19.70, 20.01, 20.10 mm over s_sigma; 19.67, 20.01,
// 20.19 mm over s_D, at 6156beb): the trend must fail. Event decisions fall on the sample grid,
// so rounding-level changes of the model do not move these numbers; if a deliberate model
// change does, find a new counterexample rather than loosen this one.
TEST(C3Trend, FailsWhereTheBoundGrows) {
  const auto r = trend(trend_case("event", 0.05));
  ASSERT_EQ(r.verdicts.size(), 2u);
  for (const auto& v : r.verdicts) {
    EXPECT_GT(v.measured, 1e-4) << v.detail;
    EXPECT_FALSE(v.pass) << v.detail;
  }
}

// The verdict agrees with the points it reports: measured is the largest step-to-step growth of
// b, and smaller thresholds trigger more often.
TEST(C3Trend, VerdictMatchesItsPoints) {
  const auto r = trend(trend_case("self", 0.0));
  ASSERT_EQ(r.details.size(), 2u);
  for (std::size_t c = 0; c < 2; ++c) {
    const auto& f = r.details[c].fields;
    const auto& values = std::get<std::vector<double>>(f[1].second);
    const auto& b = std::get<std::vector<double>>(f[2].second);
    const auto& ratio = std::get<std::vector<double>>(f[3].second);
    ASSERT_EQ(b.size(), 3u);
    EXPECT_DOUBLE_EQ(values[0], c == 0 ? 0.2 : 0.1);
    EXPECT_DOUBLE_EQ(values[2], c == 0 ? 0.05 : 0.025);
    const double growth = std::max(b[1] - b[0], b[2] - b[1]);
    EXPECT_DOUBLE_EQ(r.verdicts[c].measured, growth);
    EXPECT_EQ(r.verdicts[c].pass, growth <= 0.0);
    EXPECT_LT(ratio[0], ratio[2]);
  }
}

// Three vehicles on `linear`'s model: AV1's error to the reference e1(t) = 0.2 sin t, AV2's to
// its spacing e2 = 0.3 sin t, AV3's k·e2. k = 2 doubles the spacing error down the chain: both
// gains of the pair (AV2, AV3) are 2, fail; k = 0.5 halves it: 0.5, pass. The pair (AV1, AV2),
// gain 1.5, compares a spacing error with a tracking error: reported, never failing the claim.
// Only t ≥ t_settle counts: a larger AV3 error before it changes nothing.
TEST(C7, AmplificationDownTheChain) {
  for (const double k : {2.0, 0.5}) {
    core::Scenario s = core::linear_scenario();
    s.vehicles.resize(3);
    const core::PlatoonModel pm = core::build_platoon(s);
    const core::Topology topology = core::Topology::build(s.topology, 3);
    rt::Recording rec;
    rec.samples.resize(3);
    rt::PlatoonMetrics metrics;
    for (int j = 0; j <= 4000; ++j) {
      const double t = 0.01 * j;
      const double e1 = 0.2 * std::sin(t), e2 = 0.3 * std::sin(t),
                   e3 = t < s.metrics.t_settle ? 5.0 : k * e2;
      rt::SampleRow a, b, c;
      a.t = b.t = c.t = t;
      a.x[core::slot::p] = pm.reference.at(t, 0).p + pm.vehicles[0].delta[0] + e1;
      b.x[core::slot::p] =
          a.x[core::slot::p] - (pm.vehicles[0].delta[0] - pm.vehicles[1].delta[0]) - e2;
      c.x[core::slot::p] =
          b.x[core::slot::p] - (pm.vehicles[1].delta[0] - pm.vehicles[2].delta[0]) - e3;
      rec.samples[0].push_back(a);
      rec.samples[1].push_back(b);
      rec.samples[2].push_back(c);
    }
    const auto v = proofs::claim("C7").check({s, pm, topology, rec, metrics}).verdicts;
    ASSERT_EQ(v.size(), 4u);
    for (const auto& x : v) {
      if (x.vehicle == 2) {
        EXPECT_NEAR(x.measured, 1.5, 1e-9) << x.what;
        EXPECT_FALSE(x.asserted) << x.what;
        continue;
      }
      EXPECT_EQ(x.vehicle, 3);
      EXPECT_TRUE(x.asserted);
      EXPECT_NEAR(x.measured, k, 1e-9) << x.what;
      EXPECT_EQ(x.pass, k <= 1.0) << x.what;
    }
  }
}

// bounds: AV1's spacing error is e(t) = −0.5 sin(πt/20) on [0, 20] s, −0.5 at t = 10 s. A lower
// bound −0.2 fails there (measured −0.5, margin −0.3, at 10 s); −1 passes; a window after 11 s
// on [−0.2, ∞) still sees −0.5 sin(11π/20) ≈ −0.494 and fails; a window where the error is
// above −0.2 (t ≥ 18 s: −0.5 sin(0.9π) = −0.155) passes; a window past the run has no instant
// and fails; an upper bound 0.1 on −e passes... and on e with hi −0.6 fails.
TEST(Bounds, AnOutputOutsideItsBoundFails) {
  Trace tr;
  tr.samples([](double t) { return -0.5 * std::sin(M_PI * t / 20.0); }, [](double) { return 0.0; });
  const auto with = [&](double lo, double hi, double start, double end, double gain = 1.0) {
    tr.s.metrics.bounds = {
        {"B", {{core::OutputSignal::spacing_error, 1, gain}}, lo, hi, start, end}};
    return tr.check("bounds");
  };
  auto v = with(-0.2, INFINITY, 0, INFINITY);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_FALSE(v[0].pass);
  EXPECT_NEAR(v[0].measured, -0.5, 1e-12);
  EXPECT_NEAR(v[0].margin, -0.3, 1e-12);
  EXPECT_NEAR(v[0].time, 10.0, 1e-9);
  EXPECT_TRUE(with(-1.0, INFINITY, 0, INFINITY)[0].pass);
  EXPECT_FALSE(with(-0.2, INFINITY, 11, INFINITY)[0].pass);
  EXPECT_TRUE(with(-0.2, INFINITY, 18, INFINITY)[0].pass);
  EXPECT_FALSE(with(-0.2, INFINITY, 30, INFINITY)[0].pass);  // no sample instant in the window
  v = with(-INFINITY, 0.6, 0, INFINITY, -1.0);  // −e ≤ 0.6 everywhere (max 0.5 at 10 s)
  ASSERT_EQ(v.size(), 1u);
  EXPECT_TRUE(v[0].pass);
  EXPECT_NEAR(v[0].measured, 0.5, 1e-12);
  EXPECT_FALSE(with(-INFINITY, -0.6, 0, INFINITY)[0].pass);
  EXPECT_EQ(with(-1.0, 1.0, 0, INFINITY).size(), 2u);  // a verdict per finite side
  tr.s.metrics.bounds.clear();
  EXPECT_TRUE(tr.check("bounds").empty());
}
