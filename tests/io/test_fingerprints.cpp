// Refactor guard: the fingerprints, events.csv and trajectories.csv of the built-in scenarios
// under every trigger policy and both integrators, compared against values recorded at commit
// 6156beb, before the extension-point refactor (issue 10). A change that should not move
// results must leave every row equal; a deliberate change of results must re-record them
// (PLATOON_PRINT_FINGERPRINTS=1 prints the table) and say why in its commit.
//
// Uses only the scenario-loading path a user has (built-in name + `--set` overrides), so the
// same file ran unchanged before and after the refactor.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "platoon/io/scenario_io.hpp"
#include "platoon/rt_executor/csv_sink.hpp"
#include "platoon/rt_executor/executor.hpp"

using namespace platoon;

namespace {

// FNV-1a 64 over the bytes: a cheap, stable content hash for a CSV.
std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  return h;
}

struct Recorded {
  const char* scenario;
  const char* policy;
  const char* integrator;
  double duration;    // CVODE rows run 10 s to keep the suite short; rk4 rows the full 50 s
  const char* extra;  // one more `--set` (e.g. the timing), or ""
  std::uint64_t fingerprint, events_csv, trajectories_csv;
};

// Recorded at 6156beb (g++ 12.2 -O3, Debian 12, glibc 2.36); re-recorded when the right-hand
// side's exp and tanh moved to core/simd.hpp (rounding-level changes, docs/benchmarks.md
// "Speed"; tests/io/test_noise_free.cpp bounds what moved). They must hold under both
// instruction sets (ctest fingerprints_sse2).
constexpr Recorded kRecorded[] = {
#include "fingerprints.inc"
};

class Fingerprint : public testing::TestWithParam<Recorded> {};

TEST_P(Fingerprint, UnchangedByRefactors) {
  const Recorded& r = GetParam();
  std::vector<std::string> set = {std::string("trigger.policy=") + r.policy,
                                  std::string("integrator.kind=") + r.integrator,
                                  "duration=" + std::to_string(r.duration),
                                  "metrics.t_settle=" + std::to_string(r.duration / 5)};
  if (*r.extra) set.emplace_back(r.extra);
  const core::Scenario s = io::load_scenario(r.scenario, set);
  std::ostringstream traj, events;
  rt::CsvSink csv(&traj, &events);
  rt::Executor ex(s);
  const rt::RunResult res = ex.run(csv);
  const std::uint64_t e = fnv1a(events.str()), t = fnv1a(traj.str());
  if (std::getenv("PLATOON_PRINT_FINGERPRINTS"))
    std::printf(
        "    {\"%s\", \"%s\", \"%s\", %g, \"%s\", 0x%016llxULL, 0x%016llxULL, 0x%016llxULL},\n",
        r.scenario, r.policy, r.integrator, r.duration, r.extra,
        static_cast<unsigned long long>(res.fingerprint), static_cast<unsigned long long>(e),
        static_cast<unsigned long long>(t));
  EXPECT_EQ(res.fingerprint, r.fingerprint);
  EXPECT_EQ(e, r.events_csv);
  EXPECT_EQ(t, r.trajectories_csv);
}

std::string name_of(const testing::TestParamInfo<Recorded>& info) {
  std::string n = std::string(info.param.scenario) + "_" + info.param.policy + "_" +
                  info.param.integrator + (*info.param.extra ? "_sampled" : "");
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(BuiltIns, Fingerprint, testing::ValuesIn(kRecorded), name_of);

}  // namespace
