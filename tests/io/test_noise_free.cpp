// Noise-free runs whose trigger schedule does not hinge on rounding (`periodic`, and `event` and
// `self` with sampled timing) against positions recorded before the right-hand side's maths
// changed at the rounding level (core/simd.hpp, docs/benchmarks.md "Speed"): every position
// within 1e-9 m. A future change that moves them more changes results, not rounding.
//
// The reference file was written by this same test built against the previous implementation
// (f3ee216) with PLATOON_WRITE_NOISE_FREE=<file>.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "platoon/core/scenario.hpp"
#include "platoon/io/scenario_io.hpp"
#include "platoon/rt_executor/executor.hpp"
#include "platoon/rt_executor/recorder.hpp"

using namespace platoon;

namespace {

struct Case {
  const char* name;
  std::vector<std::string> sets;
};

const std::vector<Case>& cases() {
  static const std::vector<Case> c = {
      {"periodic", {"measurement.zeta_bar=0", "trigger.policy=periodic"}},
      {"event_sampled", {"measurement.zeta_bar=0", "trigger.policy=event"}},
      {"self_sampled", {"measurement.zeta_bar=0", "trigger.policy=self", "trigger.timing=sampled"}},
  };
  return c;
}

// "case vehicle t p_x p_y" lines, every 0.5 s, at full precision.
std::vector<std::string> positions(const Case& c) {
  const core::Scenario s = io::with_overrides(core::builtin_scenario("linear"), c.sets);
  rt::Executor ex(s);
  rt::Recorder rec(500);
  ex.run(rec);
  const rt::Recording& r = rec.recording();
  std::vector<std::string> lines;
  for (std::size_t i = 0; i < r.samples.size(); ++i)
    for (const rt::SampleRow& row : r.samples[i]) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s %zu %.17g %.17g %.17g", c.name, i + 1, row.t, row.x[0],
                    row.x[static_cast<std::size_t>(r.axis_stride)]);
      lines.push_back(buf);
    }
  return lines;
}

TEST(NoiseFree, PositionsWithinANanometreOfTheRecordedOnes) {
  if (const char* out = std::getenv("PLATOON_WRITE_NOISE_FREE")) {
    std::ofstream f(out);
    for (const Case& c : cases())
      for (const std::string& l : positions(c)) f << l << "\n";
    GTEST_SKIP() << "wrote " << out;
  }
  std::ifstream f(std::string(PLATOON_TEST_DATA_DIR) + "/noise_free_positions.txt");
  ASSERT_TRUE(f) << "missing tests/io/data/noise_free_positions.txt";
  std::vector<std::string> recorded;
  for (std::string l; std::getline(f, l);) recorded.push_back(l);
  std::size_t n = 0;
  for (const Case& c : cases()) {
    double worst = 0.0;
    std::string where;
    for (const std::string& l : positions(c)) {
      ASSERT_LT(n, recorded.size()) << "more samples than recorded";
      std::istringstream now(l), then(recorded[n++]);
      std::string name_now, name_then;
      std::size_t v_now = 0, v_then = 0;
      double t_now, t_then, x_now[2], x_then[2];
      now >> name_now >> v_now >> t_now >> x_now[0] >> x_now[1];
      then >> name_then >> v_then >> t_then >> x_then[0] >> x_then[1];
      ASSERT_EQ(name_now, name_then);
      ASSERT_EQ(v_now, v_then);
      ASSERT_EQ(t_now, t_then);
      for (int a = 0; a < 2; ++a)
        if (std::fabs(x_now[a] - x_then[a]) > worst) {
          worst = std::fabs(x_now[a] - x_then[a]);
          where = l;
        }
    }
    EXPECT_LE(worst, 1e-9) << c.name << ": worst at " << where;
    std::printf("%s: largest position change %.3g m\n", c.name, worst);
  }
  EXPECT_EQ(n, recorded.size());
}

}  // namespace
