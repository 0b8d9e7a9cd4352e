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

// The memory the Recorder needs for `s` (every vehicle's row at every sample instant), and the
// most one verified run may take: beyond it verify_scenario refuses (InputError naming the
// duration) instead of running out of memory.
double recording_bytes(const core::Scenario& s);
inline constexpr double kMaxRecordingBytes = 4.0 * (1 << 30);

// Runs the scenario and checks every claim that runs by default, plus those named in `also`
// (ids of claims that are off by default, e.g. "C3-trend").
// @throws InputError for a bad scenario or an unknown claim id in `also`.
// `omegas`: the frequencies of C7-frequency's sweep (empty: its default grid).
// `certify_step` > 0 (`verify --certify`): certified ranges beside the run's (RunRecord).
Report verify_scenario(const core::Scenario& s, const rt::ExecutorOptions& opts = {},
                       const std::vector<std::string>& also = {},
                       const std::vector<double>& omegas = {}, double certify_step = 0.0);

// Runs the scenario and checks exactly the claims named in `only`, by default or not (the
// falsifier's objective: one claim per run, no time spent on the others).
// @throws InputError for a bad scenario or an unknown claim id.
Report verify_claims(const core::Scenario& s, const std::vector<std::string>& only,
                     const rt::ExecutorOptions& opts = {});

}  // namespace platoon::proofs
