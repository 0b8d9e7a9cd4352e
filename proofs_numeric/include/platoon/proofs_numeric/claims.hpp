#pragma once
// The claim checkers C1–C6 of CLAIMS.md. Each consumes a recorded run plus the scenario and
// returns verdict records; a claim may fail, and then the verdict says where and by how much.
// Bounds are the ones CLAIMS.md states; none is loosened to make a check pass.
#include <cmath>
#include <string>
#include <vector>

#include "platoon/core/platoon.hpp"
#include "platoon/proofs_numeric/numerics.hpp"
#include "platoon/rt_executor/executor.hpp"
#include "platoon/rt_executor/metrics.hpp"
#include "platoon/rt_executor/recorder.hpp"

namespace platoon::proofs {

struct Verdict {
  std::string claim;  // C1 … C6
  std::string what;   // the quantity, e.g. "min inter-event time [s]"
  int vehicle = 0;    // 0: the whole platoon
  bool pass = false;
  bool asserted = true;  // false: reported only (C2 under `self`, as CLAIMS.md says)
  double measured = NAN, bound = NAN;
  double margin = NAN;  // bound − measured for "≤" claims, measured − bound for "≥" claims
  int axis = -1;
  double time = NAN;  // where the worst case happened
  std::string detail;
};

struct RunRecord {
  const core::Scenario& scenario;
  const core::PlatoonModel& model;
  const rt::Recording& rec;
  const rt::PlatoonMetrics& metrics;
};

// Extra numbers for docs and JSON beside the verdicts.
struct C1Detail {
  double measured = 0, tau_rule = 0, tau_proof = 0, udot_max = 0, upsilon[2] = {0, 0};
  std::size_t jumps = 0;
};
struct C4Detail {
  LyapunovSeries series;
  AlphaBeta ab;
  double V0 = 0, V_settle = 0;
  double rising_outside_fraction = 0;  // of clean instants with V > β/α, the share with V̇ ≥ 0
  double worst_excess = 0, worst_excess_time = 0;  // max V(t) − bound(t)
};

std::vector<Verdict> check_c1(const RunRecord& r, std::vector<C1Detail>* detail = nullptr);
std::vector<Verdict> check_c2(const RunRecord& r);
std::vector<Verdict> check_c3(const RunRecord& r);
std::vector<Verdict> check_c4(const RunRecord& r, C4Detail* detail = nullptr);
// Passes when the topology is admissible and every eigenvalue of H has a positive real part;
// the detail flags a broken equivalence between the two (that would be a bug).
std::vector<Verdict> check_c5(const core::Topology& t);
std::vector<Verdict> check_c6(const RunRecord& r);

struct Report {
  std::vector<Verdict> verdicts;
  std::vector<C1Detail> c1;
  C4Detail c4;
  rt::RunResult result;
  bool all_asserted_pass() const {
    for (const auto& v : verdicts)
      if (v.asserted && !v.pass) return false;
    return true;
  }
};

// C3's trend (CLAIMS.md): the ultimate bound b (largest |longitudinal error| of any vehicle
// after t_settle) must not grow as s_σ and s_D shrink. Runs the scenario at s_σ ∈ {2, 1, ½}×
// and s_D ∈ {2, 1, ½}× the scenario's value (one constant at a time, metrics only) and returns
// one verdict per constant: pass when b is non-increasing along the shrinking sequence.
struct TrendPoint {
  double s_sigma, s_D, bound, triggers_ratio;
};
std::vector<Verdict> check_c3_trend(const core::Scenario& s,
                                    std::vector<TrendPoint>* points = nullptr);

// Runs the scenario with a Recorder and checks C1–C6.
Report verify_scenario(const core::Scenario& s, const rt::ExecutorOptions& opts = {});

}  // namespace platoon::proofs
