#include "platoon/core/isa.hpp"

#include "platoon/core/error.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace platoon::core {

namespace {

const char* setting() noexcept {
  const char* value = std::getenv("PLATOON_ISA");
  return value != nullptr && *value != '\0' ? value : nullptr;
}
bool allowed(const char* value) noexcept {
  return std::strcmp(value, "sse2") == 0 || std::strcmp(value, "auto") == 0;
}

Isa detect() noexcept {
  if (const char* forced = setting()) {
    if (std::strcmp(forced, "sse2") == 0) return Isa::sse2;
    if (!allowed(forced))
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

void check_isa_setting() {
  const char* value = setting();
  if (value != nullptr && !allowed(value))
    throw InputError("PLATOON_ISA", std::string("must be sse2 or auto (the environment variable "
                                                "that forces the baseline code path), got '") +
                                        value + "'");
}

}  // namespace platoon::core
