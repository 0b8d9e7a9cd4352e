#pragma once
// Internal to rt_executor: loops over a vehicle's state compiled for its size. A family declares
// its layout (ControllerFamily::axis_stride); every state has two axis blocks, so its size is
// even, and each even size up to core::kMaxStateSize gets its own instantiation: loops without
// remainders for whatever family runs, with no family named here.
#include <type_traits>

#include "platoon/core/vehicle.hpp"

namespace platoon::rt {

// A lambda handed to with_state_size inside a function compiled for another instruction set
// (core/isa.hpp) must be inlined into it, or its body would be compiled for the baseline.
#define PLATOON_INLINE_LAMBDA __attribute__((always_inline))

template <int N>
using StateSize = std::integral_constant<int, N>;

// f(StateSize<n>{}) for an even n ≤ kMaxStateSize, f(StateSize<0>{}) (size known at run time
// only) otherwise.
template <class F>
[[gnu::always_inline]] inline decltype(auto) with_state_size(int n, F&& f) {
  static_assert(core::kMaxStateSize == 30, "one case per even size below");
  switch (n) {
    case 2:
      return f(StateSize<2>{});
    case 4:
      return f(StateSize<4>{});
    case 6:
      return f(StateSize<6>{});
    case 8:
      return f(StateSize<8>{});
    case 10:
      return f(StateSize<10>{});
    case 12:
      return f(StateSize<12>{});
    case 14:
      return f(StateSize<14>{});
    case 16:
      return f(StateSize<16>{});
    case 18:
      return f(StateSize<18>{});
    case 20:
      return f(StateSize<20>{});
    case 22:
      return f(StateSize<22>{});
    case 24:
      return f(StateSize<24>{});
    case 26:
      return f(StateSize<26>{});
    case 28:
      return f(StateSize<28>{});
    case 30:
      return f(StateSize<30>{});
    default:
      return f(StateSize<0>{});
  }
}

}  // namespace platoon::rt
