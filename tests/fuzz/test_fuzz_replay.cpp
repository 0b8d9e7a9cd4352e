// The fuzz targets' contract (fuzz/checks.hpp), replayed with the ordinary build: every seed of
// fuzz/corpus and every input the fuzzer ever found (fuzz/regressions) is handled as `platoon`
// must handle it; and the contract itself can fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "platoon/core/error.hpp"
#include "platoon/fuzz/checks.hpp"
#include "platoon/io/scenario_io.hpp"

using namespace platoon;
namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Every file under fuzz/<kind>/<target> for kind in corpus, regressions.
std::vector<fs::path> inputs(const std::string& target) {
  std::vector<fs::path> out;
  for (const char* kind : {"corpus", "regressions"}) {
    const fs::path dir = fs::path(PLATOON_SOURCE_DIR) / "fuzz" / kind / target;
    if (!fs::is_directory(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file() && e.path().filename() != "README.md") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(FuzzReplay, ScenarioInputsAreHandled) {
  const auto files = inputs("scenario");
  ASSERT_GE(files.size(), 5u);  // the seed corpus is there
  for (const auto& f : files) EXPECT_EQ(fuzz::check_scenario_text(read(f)), "") << f;
}

TEST(FuzzReplay, SetPathInputsAreHandled) {
  const auto files = inputs("set_paths");
  ASSERT_GE(files.size(), 4u);
  for (const auto& f : files) EXPECT_EQ(fuzz::check_set_paths(read(f)), "") << f;
}

// The seeds are accepted, not refused: they start the fuzzer inside the valid region.
TEST(FuzzReplay, SeedsAreAccepted) {
  const auto seed = [](const fs::path& f) {
    return f.string().find("/corpus/") != std::string::npos;
  };
  for (const auto& f : inputs("scenario")) {
    if (seed(f)) {
      EXPECT_NO_THROW(io::parse_scenario(read(f), f.string())) << f;
    }
  }
  for (const auto& f : inputs("set_paths")) {
    if (!seed(f)) continue;
    std::vector<std::string> lines;
    std::istringstream in(read(f));
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    EXPECT_NO_THROW(io::parse_scenario("{}", f.string(), lines)) << f;
  }
}

// The contract fails for what the CLI would turn into exit 1 and for a scenario that does not
// survive its own YAML (NaN ≠ NaN), and passes a refusal.
TEST(FuzzReplay, TheContractCanFail) {
  EXPECT_NE(fuzz::check_loading([]() -> core::Scenario { throw std::runtime_error("boom"); }), "");
  EXPECT_NE(fuzz::check_loading([] {
              core::Scenario s = core::linear_scenario();
              s.metrics.min_distance = NAN;
              return s;
            }),
            "");
  EXPECT_EQ(fuzz::check_loading([]() -> core::Scenario { throw core::InputError("x", "bad"); }),
            "");
  EXPECT_EQ(fuzz::check_loading([] { return core::linear_scenario(); }), "");
}
