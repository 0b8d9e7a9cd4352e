// Random-topology property tests (CLAIMS.md "Property-based tests"). Case counts are bounded so
// the suite stays within a few minutes; `platoon verify --random N` runs larger sweeps.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numeric>

#include "platoon/io/scenario_io.hpp"
#include "platoon/proofs_numeric/claims.hpp"
#include "platoon/proofs_numeric/random_case.hpp"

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

void check_case(const proofs::RandomCase& c, core::TriggerPolicy policy) {
  core::Scenario s = proofs::random_case(c);
  s.trigger.policy = policy;
  const proofs::Report rep = proofs::verify_scenario(s);
  // The guard's check at a sample instant sees only the packets of that instant sent by
  // vehicles before it (AV1 first, MODEL.md §9). With an edge from a higher- to a lower-numbered
  // vehicle, a later guard trigger's zero-delay packet lands after the check and ū jumps: ρ > 1
  // until the next sample. That is a found counterexample class (docs/verification.md), so C2 is
  // asserted for self+guard only where every edge points forward.
  const bool forward_only = std::all_of(c.edges.begin(), c.edges.end(),
                                        [](const core::Edge& e) { return e.from < e.to; });
  RC_CLASSIFY(forward_only, "forward-only edges");
  bool c4_fails = false, c2_fails = false;
  for (const auto& v : rep.verdicts) {
    c4_fails = c4_fails || (v.claim == "C4" && !v.pass);
    c2_fails = c2_fails || (v.claim == "C2" && !v.pass);
    // C4 is reported, not asserted, in the property test: it fails already on `linear` (the
    // weight-error term of V does not decay; docs/verification.md), so asserting it here would
    // only re-find that one counterexample.
    const bool must =
        v.claim == "C1" || v.claim == "C5" || v.claim == "C3" || v.claim == "C6" ||
        (v.claim == "C2" && policy == core::TriggerPolicy::self_guard && forward_only);
    if (must && !v.pass) {
      save_failure(s, v.claim + " failed for AV" + std::to_string(v.vehicle) + ": " + v.detail);
      RC_FAIL(v.claim + " failed");
    }
  }
  RC_CLASSIFY(c4_fails, "C4 fails");
  RC_CLASSIFY(c2_fails, "C2 fails");
}

}  // namespace

// C5: Boost.Graph's spanning-tree test and the eigenvalues of H agree on every digraph.
RC_GTEST_PROP(RandomTopology, SpanningTreeIffHurwitzH, ()) {
  const auto [n, edges] = *any_digraph();
  const core::Topology t(n, edges);
  const auto v = proofs::check_c5(t);
  RC_ASSERT(v[0].detail.find("BUG") == std::string::npos);
  RC_ASSERT(v[0].pass == t.admissible());
}

// C1, C3, C5, C6 on random admissible platoons of 2..12 vehicles under the paper's `self`.
TEST(RandomTopology, ClaimsHoldUnderSelf) {
  const auto r = rc::check("claims under self",
                           [] { check_case(*admissible_case(6.0), core::TriggerPolicy::self); });
  EXPECT_TRUE(r);
}

// ... and under self+guard, where the hold-error bound C2 is asserted at sample instants.
TEST(RandomTopology, ClaimsHoldUnderSelfGuard) {
  const auto r = rc::check("claims under self+guard", [] {
    check_case(*admissible_case(6.0), core::TriggerPolicy::self_guard);
  });
  EXPECT_TRUE(r);
}
