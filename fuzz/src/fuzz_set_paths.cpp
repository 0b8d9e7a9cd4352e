// libFuzzer target: `--set key.path=value` assignments, one per line (docs/robustness.md).
#include <cstdio>
#include <cstdlib>

#include "platoon/fuzz/checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  const std::string problem =
      platoon::fuzz::check_set_paths({reinterpret_cast<const char*>(data), size});
  if (problem.empty()) return 0;
  std::fprintf(stderr, "fuzz_set_paths: %s\n", problem.c_str());
  std::abort();  // libFuzzer saves the input as a crash
}
