#pragma once
// The instruction set the right-hand side and the RK4 step run on: SSE2 (every x86-64) or,
// when the CPU has it, AVX2, chosen once at start-up.
//
// Both versions are compiled from the same source (an always-inlined body, instantiated in a
// plain function and in a PLATOON_TARGET_AVX2 one) without FMA (-ffp-contract=off, and the
// avx2 target does not enable FMA), so every operation is the same IEEE operation and the
// results are identical bit for bit: tests/io/test_fingerprints.cpp checks the recorded
// fingerprints under both (PLATOON_ISA=sse2 in ctest). AVX2's three-operand encoding saves
// register copies and its 256-bit registers halve the RK4 combinations: measured 0.92× at the
// median of 9 interleaved rounds of `linear`, equal minima (docs/benchmarks.md, "Speed").
#include <atomic>

namespace platoon::core {

enum class Isa { sse2, avx2 };

// AVX2 when the CPU has it, unless the environment variable PLATOON_ISA is "sse2". Any other
// value but "auto" is ignored with a warning on stderr (a library cannot exit); the CLI
// refuses it first with check_isa_setting().
Isa isa() noexcept;

// @throws InputError("PLATOON_ISA", ...) when PLATOON_ISA is set to neither sse2 nor auto.
void check_isa_setting();

namespace detail {
// −1 until the first avx2() call, then 0 or 1. Atomic because threads (a sweep's workers) may
// race to set it, each to the same value.
inline constinit std::atomic<int> avx2_chosen{-1};
}  // namespace detail

// isa() == Isa::avx2 at the cost of one load: the per-call dispatch of the hot paths (a
// function-local static there cost a guard test and five register saves per call, ~2 % of a
// `linear` run).
inline bool avx2() noexcept {
  int v = detail::avx2_chosen.load(std::memory_order_relaxed);
  if (v < 0) [[unlikely]] {
    v = isa() == Isa::avx2 ? 1 : 0;
    detail::avx2_chosen.store(v, std::memory_order_relaxed);
  }
  return v != 0;
}

}  // namespace platoon::core

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define PLATOON_TARGET_AVX2 __attribute__((target("avx2")))
#else
#define PLATOON_TARGET_AVX2
#endif
