// `platoon falsify` end to end (docs/falsify.md): its exit codes (0 not falsified, 3 falsified,
// 2 a bad spec or folder, naming the field or option) and its files.
#include <gtest/gtest.h>

#include <fstream>

#include "cli_support.hpp"

using namespace platoon_test;

namespace {

// PLAD01's BND30 on e_1 with `lo`, 40 random points (no local search): about a second.
fs::path write_spec(const std::string& name, const std::string& lo) {
  const fs::path dir = scratch("falsify_spec_" + name);
  fs::create_directories(dir);
  std::ofstream(dir / "spec.yaml")
      << "name: " << name << "\nbase: " << PLATOON_SOURCE_DIR
      << "/examples/benchmarks/arch-plad01.yaml\n"
         "set: [measurement.T=0.01, integrator.h_max=0.01, 'metrics.bounds[6].lo="
      << lo
      << "']\nclaim: bounds\ntarget: BND30-e1\nevaluations: 40\nsearch: {starts: 0, global: 40}\n"
         "leader: {pieces: 10, lo: -9, hi: 1}\n";
  return dir / "spec.yaml";
}

}  // namespace

TEST(FalsifyCli, ExitCodesSayWhetherTheClaimWasFalsified) {
  const fs::path held = scratch("falsify_held"), broken = scratch("falsify_broken");
  const Result a =
      run("falsify " + write_spec("held", "-30").string() + " -q --out " + held.string());
  EXPECT_EQ(a.code, 0) << a.err;
  EXPECT_NE(a.out.find("not falsified"), std::string::npos) << a.out;
  for (const char* f : {"result.json", "history.jsonl", "history.csv", "worst.yaml"})
    EXPECT_TRUE(fs::exists(held / f)) << f;
  const Result b =
      run("falsify " + write_spec("broken", "-1").string() + " -q --out " + broken.string());
  EXPECT_EQ(b.code, 3) << b.err;
  EXPECT_NE(b.out.find("FALSIFIED"), std::string::npos) << b.out;
  // The worst input is a scenario that fails the same bound when verified.
  const Result v =
      run("verify " + (broken / "worst.yaml").string() + " --json " + (broken / "v.json").string());
  EXPECT_EQ(v.code, 3);
  EXPECT_NE(slurp(broken / "v.json").find("BND30-e1"), std::string::npos);
}

TEST(FalsifyCli, BadSpecsAndFoldersExitTwoNamingWhat) {
  const fs::path dir = scratch("falsify_bad");
  fs::create_directories(dir);
  std::ofstream(dir / "spec.yaml") << "name: t\nbase: linear\nclaim: C6\nleader: {pieces: 4}\n";
  const Result a = run("falsify " + (dir / "spec.yaml").string());
  EXPECT_EQ(a.code, 2);
  EXPECT_NE(a.err.find("leader.lo"), std::string::npos) << a.err;
  const Result b = run("falsify " + write_spec("again", "-30").string() + " -q --resume --out " +
                       (dir / "none").string());
  EXPECT_EQ(b.code, 2);
  EXPECT_NE(b.err.find("--resume"), std::string::npos) << b.err;
  const Result c = run("falsify " + write_spec("full", "-30").string() + " -q --out " +
                       dir.string());  // holds spec.yaml: not an empty folder
  EXPECT_EQ(c.code, 2);
  EXPECT_NE(c.err.find("--out"), std::string::npos) << c.err;
}
