// Random-topology property tests (docs/claims.md "Property-based tests"). Case counts are bounded
// so the suite stays within a few minutes; `platoon verify --random N` runs larger sweeps.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numeric>

#include "platoon/io/scenario_io.hpp"
#include "platoon/proofs_numeric/random_case.hpp"
#include "platoon/proofs_numeric/verification.hpp"

using namespace platoon;
using R = proofs::RandomRanges;

namespace {

// Any digraph over nodes 0..n (admissible or not): edges from, to with from ≠ to, to ≥ 1.
rc::Gen<std::pair<int, std::vector<core::Edge>>> any_digraph() {
  return rc::gen::mapcat(rc::gen::inRange(1, 13), [](int n) {
    return rc::gen::map(
        rc::gen::container<std::vector<std::pair<int, int>>>(
            rc::gen::pair(rc::gen::inRange(0, n + 1), rc::gen::inRange(1, n + 1))),
        [n](const std::vector<std::pair<int, int>>& raw) {
          std::vector<core::Edge> e;
          for (auto [f, t] : raw)
            if (f != t && std::find(e.begin(), e.end(), core::Edge{f, t}) == e.end())
              e.push_back({f, t});
          return std::make_pair(n, e);
        });
  });
}

rc::Gen<double> in(double lo, double hi) {
  return rc::gen::map(rc::gen::inRange(0, 1001),
                      [lo, hi](int k) { return lo + (hi - lo) * k / 1000.0; });
}

// An admissible case: a random order of the vehicles, each one's parent among node 0 and the
// vehicles before it (a spanning tree rooted at node 0), plus extra edges and pins.
rc::Gen<proofs::RandomCase> admissible_case(double duration) {
  return rc::gen::mapcat(rc::gen::inRange(2, 13), [duration](int n) {
    return rc::gen::exec([n, duration] {
      proofs::RandomCase c;
      c.duration = duration;
      c.seed = *rc::gen::inRange<std::uint64_t>(1, 1000000);
      std::vector<int> order(static_cast<std::size_t>(n));
      std::iota(order.begin(), order.end(), 1);
      const auto keys = *rc::gen::container<std::vector<int>>(static_cast<std::size_t>(n),
                                                              rc::gen::inRange(0, 1000));
      std::stable_sort(order.begin(), order.end(),
                       [&](int a, int b) { return keys[a - 1] < keys[b - 1]; });
      for (int k = 0; k < n; ++k) {
        const int pick = *rc::gen::inRange(0, k + 1);
        c.edges.push_back({pick == 0 ? 0 : order[static_cast<std::size_t>(pick - 1)],
                           order[static_cast<std::size_t>(k)]});
      }
      const auto extra = *rc::gen::container<std::vector<std::pair<int, int>>>(
          rc::gen::pair(rc::gen::inRange(0, n + 1), rc::gen::inRange(1, n + 1)));
      for (auto [f, t] : extra)
        if (f != t && std::find(c.edges.begin(), c.edges.end(), core::Edge{f, t}) == c.edges.end())
          c.edges.push_back({f, t});
      c.vehicles.resize(static_cast<std::size_t>(n));
      for (auto& v : c.vehicles) {
        v.mass = *in(R::mass_lo, R::mass_hi);
        v.offset = {*in(-R::dp, R::dp),         *in(-R::dpy, R::dpy),
                    *in(-R::dv, R::dv),         *in(-R::dp_hat, R::dp_hat),
                    *in(-R::dp_hat, R::dp_hat), *in(-R::dv_hat, R::dv_hat)};
      }
      c.s_sigma = *in(R::s_sigma_lo, R::s_sigma_hi);
      c.s_D = *in(R::s_D_lo, R::s_D_hi);
      c.s_Lambda = *in(R::s_Lambda_lo, R::s_Lambda_hi);
      c.T_max = *in(R::T_max_lo, R::T_max_hi);
      return c;
    });
  });
}

// On failure the (eventually shrunk) case is saved as a scenario YAML that `platoon run`
// reproduces; rapidcheck's last failing evaluation is the minimal one, so the file ends up
// holding it.
void save_failure(const core::Scenario& s, const std::string& what) {
  const std::filesystem::path p =
      std::filesystem::path(testing::TempDir()) / "platoon-random-failure.yaml";
  std::ofstream(p) << "# " << what << "\n" << io::to_yaml_string(s);
  RC_LOG() << what << "; case saved to " << p.string() << " (reproduce: platoon verify "
           << p.string() << ")\n";
}

// Iterates the claim registry: every asserted verdict of a claim that is expected to hold on
// random cases (Claim::expected_on_random_cases) must pass; the others are classified, so the
// run reports how often each documented finding shows up.
void check_case(const proofs::RandomCase& c, const std::string& policy) {
  core::Scenario s = proofs::random_case(c);
  s.trigger.policy = policy;
  const proofs::Report rep = proofs::verify_scenario(s);
  const core::Topology topology =
      core::Topology::build(s.topology, static_cast<int>(c.vehicles.size()));
  // The claims read the recording only through their verdicts here; the RunRecord tells a
  // claim's expectation the scenario and topology.
  const rt::Recording none;
  const rt::PlatoonMetrics no_metrics;
  const core::PlatoonModel pm = core::build_platoon(s);
  const proofs::RunRecord rr{s, pm, topology, none, no_metrics};
  for (const auto& o : rep.claims) {
    const bool expected = o.claim->expected_on_random_cases(rr);
    bool failed = false;
    for (const auto& v : o.result.verdicts) {
      if (!v.asserted || v.pass) continue;
      failed = true;
      if (expected) {
        save_failure(s, v.claim + " failed for AV" + std::to_string(v.vehicle) + ": " + v.detail);
        RC_FAIL(v.claim + " failed");
      }
    }
    RC_CLASSIFY(!expected, std::string(o.claim->name()) + " not expected here");
    RC_CLASSIFY(failed, std::string(o.claim->name()) + " fails");
  }
}

}  // namespace

// C5: Boost.Graph's spanning-tree test and the eigenvalues of H agree on every digraph.
RC_GTEST_PROP(RandomTopology, SpanningTreeIffHurwitzH, ()) {
  const auto [n, edges] = *any_digraph();
  const core::Topology t(n, edges);
  const core::Scenario s = core::linear_scenario();
  const core::PlatoonModel pm = core::build_platoon(s);
  const rt::Recording rec;
  const rt::PlatoonMetrics metrics;
  const auto v = proofs::claim("C5").check({s, pm, t, rec, metrics}).verdicts;
  RC_CLASSIFY(t.admissible(), "admissible");
  RC_ASSERT(v[0].detail.find("BUG") == std::string::npos);
  RC_ASSERT(v[0].pass == t.admissible());
}

// C1, C3, C5, C6 on random admissible platoons of 2..12 vehicles under the paper's `self`.
TEST(RandomTopology, ClaimsHoldUnderSelf) {
  const auto r = rc::check("claims under self", [] { check_case(*admissible_case(6.0), "self"); });
  EXPECT_TRUE(r);
}

// ... and under self+guard, where the hold-error bound C2 is asserted at sample instants.
TEST(RandomTopology, ClaimsHoldUnderSelfGuard) {
  const auto r =
      rc::check("claims under self+guard", [] { check_case(*admissible_case(6.0), "self+guard"); });
  EXPECT_TRUE(r);
}
