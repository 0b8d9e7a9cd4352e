#pragma once
// Certified ranges of a scenario's outputs (docs/certification.md, "A scenario's loop:
// verify --certify"). Where the platoon's closed loop is linear — a family with a linear law
// (ControllerFamily::linear_law: lti) under trigger.policy continuous, a plant with a linear x
// axis (PlantModel::linear_x_axis), faults that only take links down
// (FaultModel::links_taken_down) — its x axis is assembled in ball arithmetic into the switched
// system of linear_reach.hpp:
//   states  r, ṙ, then per vehicle its plant entries with p̃_i = p_i − δ_i in place of p_i
//           (the law reads positions only less their offsets), then ξ_i in the rate form;
//   input   the leader's acceleration r̈, in the hull of the reference's accelerations;
//   modes   one per set of links down, on the schedule the fault windows give.
// A range then holds for every leader acceleration profile in that box (not only the
// scenario's) and at every instant of the output's window, with rounding accounted for.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "platoon/core/output_bound.hpp"
#include "platoon/core/platoon.hpp"
#include "platoon/core/topology.hpp"
#include "platoon/proofs_numeric/claim.hpp"

namespace platoon::proofs {

struct CertifiedRange {
  double lo = -std::numeric_limits<double>::infinity();  // every instant of the window
  double hi = std::numeric_limits<double>::infinity();
  double lo_time = NAN, hi_time = NAN;  // the start of the grid step each is attained on
  // Why this output has no range ("" when it has): a lateral signal, a diverging enclosure.
  std::string not_certifiable;
};

struct CertifiedLoop {
  // Why the loop is not certifiable ("" when it is): "trigger.policy periodic: ...".
  std::string not_certifiable;
  std::vector<CertifiedRange> ranges;  // one per output asked, in order (when the loop is)
  double a_lo = 0.0, a_hi = 0.0;       // the box of r̈ [m/s²]
  double step = 0.0;                   // the grid [s]
  int modes = 0, switches = 0;
  // "every leader acceleration in [−9, 1] m/s², 3 link modes, grid 0.02 s": what the ranges
  // hold for, for a verdict's detail.
  std::string basis() const;
};

// The certified range of each output (core::OutputBound's terms and window; lo and hi unused)
// over [start, min(end, duration)], on a grid of step at most `step` s with every mode switch
// on it. Not certifiable (a reason, never a number) where the loop is not linear as above, an
// output reads the lateral axis or an input that is not a state, or the enclosure diverges.
// The default grid of `verify --certify` [s]: PLAD01's 20 s in about half a second.
inline constexpr double kDefaultCertifyStep = 0.02;

// Adds to verdict v (held at_least its bound when `lower`, else at_most) the certified worst
// value `value` at `time`: v.certified_value, the detail, and v.certified when the value proves
// the bound and the run passed. A run beyond its certified value is said loudly: a bug.
void add_certified(Verdict& v, bool lower, double value, double time, const CertifiedLoop& loop);
// Adds "not certifiable: why" to v's detail (the loop's reason, or the output's).
void add_not_certifiable(Verdict& v, const std::string& why);

CertifiedLoop certify_loop(const core::Scenario& s, const core::PlatoonModel& pm,
                           const core::Topology& topology,
                           const std::vector<core::OutputBound>& outputs, double step);

}  // namespace platoon::proofs
