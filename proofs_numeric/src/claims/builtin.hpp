#pragma once
// The built-in claims, one line each, in the order `platoon verify` prints them. A built-in
// claim is a file here defining make_<name>_claim() plus one entry in this list.
#include <fmt/format.h>

#include <limits>
#include <memory>

#include "platoon/proofs_numeric/claim.hpp"

#define PLATOON_BUILTIN_CLAIMS(X) \
  X(c1) X(c2) X(c3) X(c3_trend) X(c4) X(c5) X(c6) X(c7) X(c7_frequency) X(bounds)

namespace platoon::proofs {
#define PLATOON_DECLARE_CLAIM(n) std::unique_ptr<Claim> make_##n##_claim();
PLATOON_BUILTIN_CLAIMS(PLATOON_DECLARE_CLAIM)
#undef PLATOON_DECLARE_CLAIM

inline constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace platoon::proofs
