// A user's own claim, built out of tree into the user's own `platoon` command
// (tests/consumer/CMakeLists.txt): no vehicle exceeds 40 m/s on the longitudinal axis.
#include <algorithm>
#include <cmath>

#include "platoon/proofs_numeric/claim.hpp"

namespace {

using namespace platoon;

class SpeedLimit final : public proofs::Claim {
 public:
  std::string_view name() const noexcept override { return "speed-limit"; }
  std::string_view title() const noexcept override { return "every vehicle below 40 m/s"; }
  std::string_view scope() const noexcept override {
    return "asserted: max |v_x| <= 40 m/s over the run";
  }
  proofs::ClaimResult check(const proofs::RunRecord& r) const override {
    proofs::ClaimResult out;
    for (std::size_t i = 0; i < r.rec.samples.size(); ++i) {
      double worst = 0.0;
      for (const auto& s : r.rec.samples[i]) worst = std::max(worst, std::fabs(s.x[core::slot::v]));
      out.verdicts.push_back(proofs::make_verdict(
          name(), "max |v_x| [m/s]", static_cast<int>(i + 1), worst, proofs::Sense::at_most, 40.0));
    }
    return out;
  }
};

}  // namespace

PLATOON_REGISTER_CLAIM(SpeedLimit);
