#pragma once
// One case run and checked: what results.jsonl holds for it (docs/sweeps.md), deterministic
// (no wall time: that goes to timing.jsonl, so results.jsonl is byte-identical whatever the
// thread or rank count).
#include <nlohmann/json.hpp>

#include "platoon/sweep/case.hpp"

namespace platoon::sweep {

struct Outcome {
  nlohmann::json line;      // the results.jsonl record
  bool failed = false;      // some asserted verdict failed, or the run diverged
  double wall_seconds = 0;  // timing.jsonl
};

// Runs and verifies the case (metrics and the claims' recording; no trajectory files).
Outcome run_case(const SweepSpec& spec, const Case& c);

// The case's draws as its record's `params` holds them: a value that reads as a number as that
// number, else its text (a policy name).
nlohmann::json params_json(const Case& c);

// The record's text: one line, no trailing newline, keys sorted (nlohmann's default).
std::string line_text(const nlohmann::json& line);

}  // namespace platoon::sweep
