#pragma once
// One verified run: the scenario run once with a Recorder and metrics, then every registered
// claim (claim.hpp) checked on the recording, in registry order.
#include <string>
#include <vector>

#include "platoon/proofs_numeric/claim.hpp"
#include "platoon/rt_executor/executor.hpp"

namespace platoon::proofs {

struct ClaimOutcome {
  const Claim* claim;
  ClaimResult result;
};

struct Report {
  std::vector<ClaimOutcome> claims;  // registry order
  std::vector<Verdict> verdicts;     // every claim's verdicts, in the same order
  rt::RunResult result;
  bool all_asserted_pass() const {
    for (const auto& v : verdicts)
      if (v.asserted && !v.pass) return false;
    return true;
  }
};

// Runs the scenario and checks every claim that runs by default, plus those named in `also`
// (ids of claims that are off by default, e.g. "C3-trend").
// @throws InputError for a bad scenario or an unknown claim id in `also`.
Report verify_scenario(const core::Scenario& s, const rt::ExecutorOptions& opts = {},
                       const std::vector<std::string>& also = {});

}  // namespace platoon::proofs
