#pragma once
// Shared by the tests of the worked examples: runs `binary args`, appending its stdout and
// stderr to `out`, and returns its exit code.
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace platoon_test {

inline int run_binary(const std::string& binary, const std::string& args, std::string& out) {
  FILE* p = popen((binary + " " + args + " 2>&1").c_str(), "r");
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int st = pclose(p);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

}  // namespace platoon_test
