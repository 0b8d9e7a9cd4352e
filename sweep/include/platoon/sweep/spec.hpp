#pragma once
// A sweep spec (docs/sweeps.md): a base scenario, the ranges each case draws its parameters from,
// the case count (or a full grid), and the claims to check. Validated like a scenario: every
// problem is a core::InputError naming the field (`vary.trigger.s_sigma: ...`).
#include <cstdint>
#include <string>
#include <vector>

#include "platoon/core/scenario.hpp"

namespace platoon::sweep {

// One varied scenario field (a `--set` key path): a uniform range [lo, hi], or a set of values
// (strings as written in YAML: numbers, names) drawn uniformly, or stepped through in a grid.
struct Dimension {
  std::string key;  // e.g. trigger.s_sigma
  bool range = true;
  double lo = 0, hi = 0;
  std::vector<std::string> values;
  std::size_t size() const noexcept { return range ? 0 : values.size(); }
};

// Random platoons (optional): N uniform in [lo, hi], masses and initial offsets in the documented
// ranges, a random admissible digraph (docs/claims.md "Property-based tests").
struct RandomPlatoon {
  bool enabled = false;
  int lo = 4, hi = 4;
  double extra_edge_probability = 0.15, pin_probability = 0.2;
};

struct SweepSpec {
  std::string name = "sweep";   // cases are named <name>-<index>
  std::string base = "linear";  // a built-in scenario or a file (relative to the spec's folder)
  core::Scenario base_scenario;
  std::uint64_t seed = 1;
  std::uint64_t cases = 1;  // a grid: the product of the value-set sizes
  bool grid = false;
  RandomPlatoon vehicles;
  std::vector<Dimension> vary;
  std::vector<std::string> claims;  // empty: every claim that runs by default
  // `mode: metrics`: each case is run with the metrics sink only — no recording, no claims —
  // for throughput (docs/sweeps.md "Throughput"); the lines carry no claim verdicts.
  bool metrics_only = false;
  // `certify: STEP` (s, in (0, 1]): each case is verified as `verify --certify --certify-step
  // STEP` (docs/certification.md); 0: not. The lines count each claim's certified verdicts.
  double certify_step = 0.0;
  std::string text;  // the spec as read (resume checks it is unchanged)
};

// Reads and validates a spec file. @throws core::InputError naming the field.
SweepSpec load_spec(const std::string& path);
// The same from YAML text (`origin` names it in messages; files are relative to `folder`).
SweepSpec parse_spec(const std::string& text, const std::string& origin,
                     const std::string& folder = ".");

}  // namespace platoon::sweep
