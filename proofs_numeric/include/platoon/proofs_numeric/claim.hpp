#pragma once
// A claim checker (docs/claims.md): it consumes a recorded run plus the scenario and returns
// verdict records. A claim may fail, and then its verdict says where and by how much. Bounds
// are the ones docs/claims.md states; none is loosened to make a check pass. Each claim is one
// file (the built-ins in proofs_numeric/src/claims/), registered by id; `platoon verify`, its
// JSON, `verify --random` and the property tests iterate the registry, so none of them names a
// claim. docs/extending.md walks through adding one.
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "platoon/core/platoon.hpp"
#include "platoon/core/registry.hpp"
#include "platoon/core/topology.hpp"
#include "platoon/rt_executor/metrics.hpp"
#include "platoon/rt_executor/recorder.hpp"

namespace platoon::proofs {

struct Verdict {
  std::string claim;  // the claim's id: C1 … C6, C3-trend
  std::string what;   // the quantity, e.g. "min inter-event time [s]"
  int vehicle = 0;    // 0: the whole platoon
  bool pass = false;
  bool asserted = true;  // false: reported only (e.g. C2 under `self`)
  double measured = NAN, bound = NAN;
  double margin = NAN;  // bound − measured for "≤" claims, measured − bound for "≥" claims
  int axis = -1;
  double time = NAN;  // where the worst case happened
  std::string detail;
  // The bound is proved for every run of the loop (certified_zeno.hpp, docs/certification.md),
  // not only held on this one; set where the verdict passed.
  bool certified = false;
  // The certified worst value of the quantity over every run of the loop (verify --certify,
  // certified_loop.hpp), where one was computed; it proves the bound when it is on its side.
  double certified_value = NAN;

  // And-s in a condition the comparison does not capture (every signal finite, the fit found).
  Verdict& require(bool condition) noexcept {
    pass = pass && condition;
    return *this;
  }
};

// What kind of verdict it is: "certified" (passed, and its bound is proved for every run),
// "held on runs" (passed on this run), "falsified" (an asserted claim failed: this run is the
// counterexample), "reported" (not asserted, e.g. C2 under `self`).
const char* verdict_kind(const Verdict& v) noexcept;

// How a measured value is held against its bound.
enum class Sense {
  at_most,   // measured ≤ bound + tolerance;  margin = bound − measured
  at_least,  // measured ≥ bound − tolerance;  margin = measured − bound
  above,     // measured > bound + tolerance;  margin = measured − bound
};

// The one place that sets a verdict's margin and pass/fail. A NaN measured value never passes.
Verdict make_verdict(std::string_view claim, std::string what, int vehicle, double measured,
                     Sense sense, double bound, double tolerance = 0.0);

// What a claim reads: the scenario, its const model and topology, the recording (every
// sample instant and trigger) and the streamed metrics.
struct RunRecord {
  const core::Scenario& scenario;
  const core::PlatoonModel& model;
  const core::Topology& topology;
  const rt::Recording& rec;
  const rt::PlatoonMetrics& metrics;
  // The leader frequencies [rad/s] of C7-frequency's sweep (`verify --omegas`); empty: its
  // default grid.
  std::vector<double> omegas = {};
  // > 0 (`verify --certify`): the claims that can (bounds, C6) also compute certified ranges on
  // a grid of at most this step [s] and say "not certifiable: why" where the loop is not linear.
  double certify_step = 0.0;
};

// Extra numbers a claim reports beside its verdicts (verify.json "details"."<id>"): one record
// per vehicle or one for the platoon, each an ordered list of named values.
using DetailValue = std::variant<double, std::int64_t, bool, std::string, std::vector<double>>;
struct DetailRecord {
  std::vector<std::pair<std::string, DetailValue>> fields;
  DetailRecord& add(std::string key, DetailValue value) {
    fields.emplace_back(std::move(key), std::move(value));
    return *this;
  }
};

struct ClaimResult {
  std::vector<Verdict> verdicts;
  std::vector<DetailRecord> details;
  // (file name, contents) written beside verify.json, e.g. C4's lyapunov.csv.
  std::vector<std::pair<std::string, std::string>> files;
};

class Claim {
 public:
  virtual ~Claim() = default;
  // The id verdicts carry and the registry knows it by ("C1").
  virtual std::string_view name() const noexcept = 0;
  virtual std::string_view title() const noexcept = 0;
  // One sentence: what is asserted and what only reported (help texts, docs/claims.md).
  virtual std::string_view scope() const noexcept = 0;
  // false: costly (extra runs), checked only when asked for (`verify --trend` for C3-trend).
  virtual bool by_default() const noexcept { return true; }
  // true: `platoon verify` prints the verdicts' detail lines even when they pass.
  virtual bool explain_always() const noexcept { return false; }
  // Whether every asserted verdict must pass on every admissible random case with parameters
  // in the documented ranges (the property tests and sweeps assert it there). false where
  // docs/verification.md reports that the claim fails there: a finding, kept visible, not a
  // test to make pass.
  virtual bool expected_on_random_cases(const RunRecord&) const { return true; }
  // Whether the claim is about this controller family at all (C4's Lyapunov function is the
  // paper's); verify skips the claims that do not apply.
  virtual bool applies_to(const core::ControllerFamily&) const { return true; }
  // Whether the scenario gives the claim anything to check (`bounds`: its metrics.bounds);
  // verify skips it otherwise, also on a diverged run.
  virtual bool applies_to_scenario(const core::Scenario&) const { return true; }
  virtual ClaimResult check(const RunRecord& r) const = 0;
};

// The registry; the built-ins (C1, C2, C3, C3-trend, C4, C5, C6) are in it from the start.
core::Registry<Claim>& claims();

// @throws InputError("claim", ...) naming the known ids.
inline const Claim& claim(std::string_view id) {
  return claims().get(id, "claim");
}

// Registers a claim defined outside proofs_numeric from its own file:
//   PLATOON_REGISTER_CLAIM(MyClaim);
#define PLATOON_REGISTER_CLAIM(Type)                                       \
  static const ::platoon::proofs::Claim& platoon_registered_claim_##Type = \
      ::platoon::proofs::claims().add(std::make_unique<Type>())

}  // namespace platoon::proofs
