#pragma once
// Internal to sweep: the falsifier's search (docs/falsify.md "The search"). The global phase's
// points are counter-based draws of (seed, k); the local searches start from its best points
// and run side by side, each sequential: which evaluations exist, and their values, depend on
// the spec alone. An evaluation already in `known` (a resumed history) is not run again; it
// must be at the same point, else the history is not this spec's.
#include <functional>
#include <map>
#include <utility>
#include <vector>

#include "platoon/sweep/falsify.hpp"

namespace platoon::sweep::detail {

using History = std::map<std::pair<int, int>, Evaluation>;  // (start, k) → evaluation
// Called once per evaluation as it finishes, from any thread (it must be thread-safe).
using EvaluationRecord = std::function<void(const Evaluation&, bool reused)>;

// Every evaluation of the search, in canonical order: the global phase by k, then each local
// search by (start, k). @throws rt::Interrupted when a stop was requested (the evaluations
// recorded so far are kept by `record`); core::InputError("--resume") when `known` disagrees.
// The first error of any task stops the others at their next evaluation. `nlopt_results`: each
// local search's NLopt return code (nlopt_result), in order.
std::vector<Evaluation> search(const FalsifySpec& spec, const History& known, int jobs,
                               const EvaluationRecord& record,
                               std::vector<int>* nlopt_results = nullptr);

// The worst evaluation of `all` (smallest margin; the first in canonical order on a tie).
const Evaluation& worst_of(const std::vector<Evaluation>& all);

}  // namespace platoon::sweep::detail
