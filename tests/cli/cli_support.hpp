#pragma once
// Shared by the end-to-end tests that drive the real `platoon` binary (PLATOON_BINARY).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace platoon_test {

namespace fs = std::filesystem;

struct Result {
  int code;
  std::string out, err;
};

// A fresh path under the test's temporary folder (removed if it exists).
inline fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(testing::TempDir()) / ("platoon_cli_" + name);
  fs::remove_all(p);
  return p;
}

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs `platoon ARGS`, capturing stdout, stderr and the exit code.
inline Result run(const std::string& args) {
  static int calls = 0;  // ctest runs tests in parallel processes: one capture file per call
  const fs::path err =
      scratch("stderr_" + std::to_string(::getpid()) + "_" + std::to_string(calls++) + ".txt");
  const std::string cmd = std::string(PLATOON_BINARY) + " " + args + " 2>" + err.string();
  Result r{0, "", ""};
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) r.out.append(buf, n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = slurp(err);
  fs::remove(err);
  return r;
}

}  // namespace platoon_test
