// C5 topology condition (docs/claims.md C5): admissible (a spanning tree rooted at node 0, by
// Boost.Graph BFS) ⇔ every eigenvalue of H = L + B has a positive real part (Eigen). The two
// tests are independent; a disagreement would be a bug, and the detail says so.
#include "builtin.hpp"
#include "platoon/proofs_numeric/numerics.hpp"

namespace platoon::proofs {

namespace {

class C5Topology final : public Claim {
 public:
  std::string_view name() const noexcept override { return "C5"; }
  std::string_view title() const noexcept override {
    return "topology: spanning tree rooted at node 0 <=> Re eig(H) > 0";
  }
  std::string_view scope() const noexcept override {
    return "asserted: the topology is admissible and min Re eig(H) > 0";
  }

  ClaimResult check(const RunRecord& r) const override {
    const core::Topology& t = r.topology;
    const bool tree = t.admissible();
    const double lam = min_real_eigenvalue(t.H());
    const bool positive = lam > 1e-12;
    Verdict vd = make_verdict(name(), "min Re eig(H)", 0, lam, Sense::above, 0.0, 1e-12);
    vd.require(tree);
    vd.detail = fmt::format(
        "spanning tree rooted at node 0 (Boost.Graph BFS): {}; eigenvalues in the open right "
        "half plane: {}; {} edges{}",
        tree ? "yes" : "no", positive ? "yes" : "no", t.edges().size(),
        tree == positive ? "" : " - BUG: the two tests disagree");
    ClaimResult out;
    out.verdicts.push_back(std::move(vd));
    return out;
  }
};

}  // namespace

std::unique_ptr<Claim> make_c5_claim() {
  return std::make_unique<C5Topology>();
}

}  // namespace platoon::proofs
