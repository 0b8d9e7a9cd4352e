#pragma once
// The built-in certified inter-event bound of `event` on a linear loop (event_zeno.cpp says the
// argument); registered by zeno_bound.cpp.
#include <optional>

#include "platoon/core/scenario.hpp"
#include "platoon/proofs_numeric/certified_zeno.hpp"

namespace platoon::proofs {

std::optional<CertifiedZenoBound> certified_event_bound(const core::Scenario& s,
                                                        double certify_step);

}  // namespace platoon::proofs
