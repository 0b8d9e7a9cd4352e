#include "platoon/core/isa.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace platoon::core {

namespace {

Isa detect() noexcept {
  const char* forced = std::getenv("PLATOON_ISA");
  if (forced != nullptr && *forced != '\0') {
    if (std::strcmp(forced, "sse2") == 0) return Isa::sse2;
    if (std::strcmp(forced, "auto") != 0)
      std::fprintf(stderr, "platoon: PLATOON_ISA=%s ignored (allowed: sse2, auto)\n", forced);
  }
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2")) return Isa::avx2;
#endif
  return Isa::sse2;
}

}  // namespace

Isa isa() noexcept {
  static const Isa chosen = detect();
  return chosen;
}

const char* isa_name(Isa i) noexcept {
  return i == Isa::avx2 ? "avx2" : "sse2";
}

}  // namespace platoon::core
