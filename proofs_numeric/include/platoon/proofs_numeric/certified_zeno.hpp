#pragma once
// A certified lower bound on the time between a policy's triggers, valid for every run of the
// scenario's loop (Tabuada's τ: from every initial state; `event`'s: from the scenario's, for
// every leader acceleration in the reference's box), with the rounding of its computation accounted
// for (docs/certification.md). C1 holds the measured intervals to it and marks its verdict
// certified. Providers register per trigger policy; built in: `tabuada` on Tabuada 2007's loop,
// and `event` on a linear loop (event_zeno.cpp, with `verify --certify`).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "platoon/core/scenario.hpp"

namespace platoon::proofs {

struct CertifiedZenoBound {
  double bound = 0.0;  // every interval is at least this long [s]
  std::string basis;   // how it was obtained, for the verdict's detail
  // Per vehicle (index i), where the provider bounds each on its own; empty: `bound` for all.
  std::vector<double> vehicle_bound;
  std::vector<std::string> vehicle_basis;
  // Why the loop has no certified bound, when one was asked for and cannot be given ("": the
  // bound above holds). Said in C1's detail as "not certifiable: ...", never a number.
  std::string not_certifiable;
};

// certify_step: 0 when the run did not ask for certified verdicts (`verify` without
// `--certify`: only a provider as cheap as a closed form answers), else `--certify-step`, the
// grid of a provider that computes a reachable set.
using CertifiedZenoProvider = std::optional<CertifiedZenoBound> (*)(const core::Scenario&,
                                                                    double certify_step);

// nullopt: no certified bound for this scenario (its policy has no provider, or the provider's
// theorem does not apply to the loop and nothing was asked).
std::optional<CertifiedZenoBound> certified_zeno_bound(const core::Scenario& s,
                                                       double certify_step = 0.0);

// A plug-in's own (static registration from its file, as for policies): one per policy name,
// replacing any before it; nullptr removes the policy's.
bool register_certified_zeno(std::string_view policy, CertifiedZenoProvider provider);

// Tabuada 2007's τ with rounding accounted for: the lower end of τ(ā, b̄, σ), ā ≥ ‖A + BK‖₂ and
// b̄ ≥ ‖BK‖₂ proved by a Cholesky factorisation in ball arithmetic (τ falls as a or b grow).
// Exposed for its tests.
std::optional<CertifiedZenoBound> certified_tabuada_tau(const Eigen::MatrixXd& A,
                                                        const Eigen::VectorXd& B, double k_q,
                                                        double k_v, double sigma);

}  // namespace platoon::proofs
