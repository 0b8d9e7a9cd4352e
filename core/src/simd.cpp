#include "platoon/core/simd.hpp"

namespace platoon::core::simd::detail {

const ExpEntry kExpTable[128] = {
#include "exp_table.inc"
};

}  // namespace platoon::core::simd::detail
