#pragma once
// The falsifier (docs/falsify.md): a search over the inputs a spec leaves free — the leader's
// acceleration, piecewise constant on a grid within bounds, and scalar scenario fields within
// ranges (outage times, initial offsets, a channel's seed) — for the input that minimises one
// claim's margin. A space-filling global phase (counter-based draws, run on the threads) picks
// the starts of local searches (NLopt's derivative-free BOBYQA, COBYLA, Nelder-Mead or Sbplx),
// which run side by side, each sequential and deterministic: the search, its history and its
// answer depend on the spec alone, not on the thread count or the order evaluations finish.
// Every evaluation is appended to DIR/history.jsonl as it finishes; an interrupted search
// resumes (`--resume`) by replaying it, and ends with the same answer.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "platoon/core/scenario.hpp"

namespace platoon::sweep {

// The leader's acceleration on one reference axis: `pieces` equal pieces on [start, end), the
// value of each within [lo, hi] m/s²; the speed holds before `start` and after `end`.
struct LeaderProfile {
  bool enabled = false;
  int axis = 0;
  double start = 0.0, end = 0.0;
  int pieces = 0;
  double lo = 0.0, hi = 0.0;
};

// A scalar scenario field (a `--set` key path) free in [lo, hi].
struct FreeField {
  std::string key;
  double lo = 0.0, hi = 0.0;
};

// A link outage window with a free start and length: entries of the base's faults.link_outages
// (indices) all move to [start, start + length) (ARCH-COMP PLAN01's loss at an unknown time).
struct FreeOutage {
  std::vector<int> entries;
  double start_lo = 0.0, start_hi = 0.0, length_lo = 0.0, length_hi = 0.0;
};

enum class LocalMethod { bobyqa, cobyla, neldermead, sbplx };

struct FalsifySpec {
  std::string name = "falsify";  // the default output folder is out/<name>
  std::string base;              // a built-in scenario or a file (relative to the spec's folder)
  core::Scenario base_scenario;  // with the spec's `set:` overrides applied
  std::string claim;             // the claim whose margin is minimised
  std::string target;  // "": every asserted verdict of it; else those whose quantity is `target`
                       // or starts with "`target`:" (a bound's name)
  LeaderProfile leader;
  std::vector<FreeField> vary;
  std::vector<FreeOutage> outages;
  std::uint64_t seed = 1;
  int evaluations = 2000;  // the budget, global phase included
  int global = 0;          // the global phase's evaluations (default: a tenth of the budget)
  int corners = 0;         // of them, random corners of the box first (the others uniform)
  int starts = 4;          // local searches, from the best points of the global phase
  LocalMethod local = LocalMethod::bobyqa;
  std::string text;  // the spec as read (resume checks it is unchanged)

  // The search space: the leader's pieces first, then the fields in spec order, then each
  // outage's start and length.
  std::size_t dimension() const noexcept;
  double lower(std::size_t d) const;
  double upper(std::size_t d) const;
  std::string coordinate_name(std::size_t d) const;  // a_x[3], trigger.s_sigma, outages[0].start
  int local_budget(int start) const;                 // evaluations of local search `start`
};

// @throws core::InputError naming the field.
FalsifySpec load_falsify_spec(const std::string& path);
FalsifySpec parse_falsify_spec(const std::string& text, const std::string& origin,
                               const std::string& folder = ".");

// The scenario at point `x` of the search space. @throws core::InputError when it is invalid.
core::Scenario falsify_scenario(const FalsifySpec& spec, const std::vector<double>& x);

// One evaluation: which one, where, and the claim's margin there.
struct Evaluation {
  int start = -1;  // -1: the global phase; else the local search's number
  int k = 0;       // its number within the phase or search
  std::vector<double> x;
  double margin = 0.0;  // −∞: the run diverged; +∞: the scenario is invalid (not admissible)
  std::string what;     // the verdict with the smallest margin
  int vehicle = 0;
  double time = 0.0;
  std::string status = "ok";  // ok, diverged, invalid
  std::string detail;
};

// Runs the scenario at x and checks the spec's claim.
Evaluation evaluate(const FalsifySpec& spec, const std::vector<double>& x);

struct FalsifyOptions {
  std::filesystem::path out;
  int jobs = 1;
  bool resume = false;
  bool progress = true;
};

struct FalsifyResult {
  Evaluation worst;
  std::uint64_t evaluations = 0, reused = 0;  // reused: replayed from history.jsonl
  bool interrupted = false;
  std::string summary_text;
};

// @throws core::InputError for a bad --out / --resume (naming the option), and (its files
// written) when no evaluation was admissible: the claim never gave a verdict there.
FalsifyResult run_falsify(const FalsifySpec& spec, const FalsifyOptions& o);

}  // namespace platoon::sweep
