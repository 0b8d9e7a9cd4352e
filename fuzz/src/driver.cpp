// The libFuzzer driver of every target (docs/robustness.md "Fuzzing"): CMake builds it once per
// target with PLATOON_FUZZ_CHECK naming the check of fuzz/checks.hpp that judges one input.
#include <cstdio>
#include <cstdlib>

#include "platoon/fuzz/checks.hpp"

#ifndef PLATOON_FUZZ_CHECK
#error "build with -DPLATOON_FUZZ_CHECK=<a check of platoon/fuzz/checks.hpp>"
#endif
#define PLATOON_FUZZ_STRING(x) #x
#define PLATOON_FUZZ_NAME(x) PLATOON_FUZZ_STRING(x)

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  const std::string problem =
      platoon::fuzz::PLATOON_FUZZ_CHECK({reinterpret_cast<const char*>(data), size});
  if (problem.empty()) return 0;
  std::fprintf(stderr, "%s: %s\n", PLATOON_FUZZ_NAME(PLATOON_FUZZ_CHECK), problem.c_str());
  std::abort();  // libFuzzer saves the input as a crash
}
