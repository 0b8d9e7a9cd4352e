#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "platoon/io/scenario_io.hpp"
#include "platoon/proofs_numeric/claims.hpp"
#include "platoon/proofs_numeric/random_case.hpp"

using namespace platoon;
namespace fs = std::filesystem;

namespace {

struct Trace {
  core::Scenario s = core::linear_scenario();
  core::PlatoonModel pm = core::build_platoon(s);
  rt::Recording rec;
  rt::PlatoonMetrics metrics;
  Trace() {
    rec.samples.resize(1);
    rec.triggers.resize(1);
    rec.arrivals.resize(1);
  }
  proofs::RunRecord record() const { return {s, pm, rec, metrics}; }
};

int run_binary(const std::string& args, std::string& out) {
  FILE* p = popen((std::string(PLATOON_BINARY) + " " + args + " 2>/dev/null").c_str(), "r");
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int st = pclose(p);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

}  // namespace

// Intervals 1, 2, 3 ms: the minimum is 1 ms. With |u̇̂| = 100, τ_rule = 0.05/100 = 0.5 ms ≤ 1 ms:
// pass. With u̇̂ = 0 the rule's floor is s_D/s_Λ = 50 ms, which 1 ms violates: fail.
TEST(C1, MinIntervalAgainstTauRule) {
  Trace tr;
  double t = 0;
  for (double gap : {std::nan(""), 0.001, 0.002, 0.003}) {
    rt::TriggerRecord r;
    if (!std::isnan(gap)) t += gap;
    r.t = t;
    r.since_last = gap;
    r.u[0] = 1.0;
    r.u_dot[0] = 100.0;
    r.u_dot[1] = 0.0;
    tr.rec.triggers[0].push_back(r);
  }
  auto v = proofs::check_c1(tr.record());
  ASSERT_EQ(v.size(), 1u);
  EXPECT_DOUBLE_EQ(v[0].measured, 0.001);
  EXPECT_DOUBLE_EQ(v[0].time, 0.001);
  EXPECT_NEAR(v[0].bound, 0.0005, 1e-15);
  EXPECT_TRUE(v[0].pass);
  for (auto& r : tr.rec.triggers[0]) r.u_dot[0] = 0.0;
  v = proofs::check_c1(tr.record());
  EXPECT_NEAR(v[0].bound, 0.05, 1e-15);
  EXPECT_FALSE(v[0].pass);
}

// u = 1 gives the threshold 0.1·1 + 0.05 = 0.15; ū = 1 − 0.225 makes ρ = 0.225/0.15 = 1.5, which
// fails C2 where it is asserted (event) and is only reported under self.
TEST(C2, HoldErrorRatio) {
  Trace tr;
  for (int k = 0; k < 10; ++k) {
    rt::SampleRow r;
    r.t = 0.001 * k;
    r.u[0] = 1.0;
    r.u_bar[0] = k == 7 ? 1.0 - 0.225 : 1.0 - 0.075;
    tr.rec.samples[0].push_back(r);
  }
  tr.s.trigger.policy = core::TriggerPolicy::event;
  auto v = proofs::check_c2(tr.record());
  EXPECT_NEAR(v[0].measured, 1.5, 1e-12);
  EXPECT_DOUBLE_EQ(v[0].time, 0.007);
  EXPECT_FALSE(v[0].pass);
  EXPECT_TRUE(v[0].asserted);
  tr.s.trigger.policy = core::TriggerPolicy::self;
  v = proofs::check_c2(tr.record());
  EXPECT_FALSE(v[0].asserted);
}

// AV3 isolated: no spanning tree and an eigenvalue 0 of H: C5 fails, and both sides agree.
TEST(C5, IsolatedVehicleFails) {
  const core::Topology t(4, {{0, 1}, {1, 2}, {2, 4}});
  const auto v = proofs::check_c5(t);
  EXPECT_FALSE(v[0].pass);
  EXPECT_EQ(v[0].detail.find("BUG"), std::string::npos) << v[0].detail;
  EXPECT_TRUE(
      proofs::check_c5(core::Topology::build({core::TopologyKind::predecessor, {}, {}}, 4))[0]
          .pass);
}

// The whole pipeline on `linear` under self+guard: C1, C3, C5, C6 and the asserted C2 hold.
TEST(Verify, LinearSelfGuard) {
  core::Scenario s = core::linear_scenario();
  s.trigger.policy = core::TriggerPolicy::self_guard;
  const proofs::Report rep = proofs::verify_scenario(s);
  for (const auto& v : rep.verdicts)
    if (v.claim != "C4") {
      EXPECT_TRUE(v.pass) << v.claim << " AV" << v.vehicle << ": " << v.detail;
    }
  EXPECT_EQ(rep.verdicts.size(), 4u + 4u + 8u + 2u + 1u + 1u);  // C4: V and its tracking part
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
}

// A failing random case written as YAML reproduces its failure through `platoon verify FILE`.
TEST(Verify, CounterexampleYamlReproduces) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const core::Scenario s = proofs::random_case(proofs::draw_case(seed, 2, 6, 5.0));
    const proofs::Report rep = proofs::verify_scenario(s);
    const auto bad = std::find_if(rep.verdicts.begin(), rep.verdicts.end(),
                                  [](const auto& v) { return v.asserted && !v.pass; });
    if (bad == rep.verdicts.end()) continue;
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
      same = same ||
             (v["claim"] == bad->claim && !v["pass"].get<bool>() &&
              v["vehicle"] == (bad->vehicle ? nlohmann::json("AV" + std::to_string(bad->vehicle))
                                            : nlohmann::json("all")));
    EXPECT_TRUE(same) << bad->claim << " did not fail again";
    EXPECT_EQ(j["fingerprint"].get<std::string>().size(), 16u);
    return;
  }
  GTEST_SKIP() << "no failing case among seeds 1..20: nothing to reproduce";
}

// The trend check runs three values per constant and passes exactly when b never grows along
// the shrinking sequence; its verdict must agree with the numbers it reports.
TEST(C3, TrendVerdictMatchesItsPoints) {
  core::Scenario s = core::linear_scenario();
  s.duration = 5.0;
  s.metrics.t_settle = 2.0;
  std::vector<proofs::TrendPoint> pts;
  const auto v = proofs::check_c3_trend(s, &pts);
  ASSERT_EQ(v.size(), 2u);
  ASSERT_EQ(pts.size(), 6u);
  EXPECT_DOUBLE_EQ(pts[0].s_sigma, 0.2);
  EXPECT_DOUBLE_EQ(pts[2].s_sigma, 0.05);
  EXPECT_DOUBLE_EQ(pts[5].s_D, 0.025);
  for (int c = 0; c < 2; ++c) {
    const auto* p = &pts[static_cast<std::size_t>(3 * c)];
    const double growth = std::max(p[1].bound - p[0].bound, p[2].bound - p[1].bound);
    EXPECT_DOUBLE_EQ(v[static_cast<std::size_t>(c)].measured, growth);
    EXPECT_EQ(v[static_cast<std::size_t>(c)].pass, growth <= 0.0);
    // Smaller thresholds trigger more often: the ratio must rise along the sequence.
    EXPECT_LT(p[0].triggers_ratio, p[2].triggers_ratio);
  }
}

// verify --random: the output files are byte-identical whatever the thread count.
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
  const std::string ja = slurp(a / "verify-random.json");
  EXPECT_GT(ja.size(), 100u);
  EXPECT_EQ(ja, slurp(b / "verify-random.json"));
}
