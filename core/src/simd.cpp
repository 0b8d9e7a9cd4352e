#include "platoon/core/simd.hpp"

#include <array>
#include <bit>
#include <utility>

namespace platoon::core::simd::detail {

const ExpEntry kExpTable[128] = {
#include "exp_table.inc"
};

namespace {

// Constant i's value (a switch, so that no entry depends on the enumeration's order).
constexpr double value(K i) {
  switch (i) {
    case K::inv_ln2n:
      return kInvLn2N;
    case K::shift:
      return kShift;
    case K::ln2n_hi:
      return kLn2NHi;
    case K::ln2n_lo:
      return kLn2NLo;
    case K::limit:
      return kLimit;
    case K::half:
      return 0.5;
    case K::sixth:
      return 1.0 / 6.0;
    case K::c24:
      return 1.0 / 24.0;
    case K::c120:
      return 1.0 / 120.0;
    case K::c720:
      return 1.0 / 720.0;
    case K::one:
      return 1.0;
    case K::two:
      return 2.0;
    case K::minus_two:
      return -2.0;
    case K::forty:
      return 40.0;
    case K::half_ln2:
      return 0x1.62e42fefa39efp-2;
    case K::tanh_taylor:
      return 1.0 / 32.0;
    case K::t3:
      return -1.0 / 3.0;
    case K::t5:
      return 2.0 / 15.0;
    case K::t7:
      return -17.0 / 315.0;
    case K::t9:
      return 62.0 / 2835.0;
    case K::sign:
      return std::bit_cast<double>(1ULL << 63);
    case K::not_sign:
      return std::bit_cast<double>(~(1ULL << 63));
    case K::count:
      break;
  }
  throw "a constant without a value";  // not a constant expression: a compile error
}

template <std::size_t... I>
constexpr std::array<Splat, sizeof...(I)> table(std::index_sequence<I...>) {
  return {{Splat{{value(K(I)), value(K(I)), value(K(I)), value(K(I))}}...}};
}

}  // namespace

constinit const std::array<Splat, kConstants> kSplats =
    table(std::make_index_sequence<kConstants>());

}  // namespace platoon::core::simd::detail
