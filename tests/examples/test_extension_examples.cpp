// The worked examples of a controller family with constants (examples/controllers/
// pd_consensus.cpp), a plant with a parameter (examples/plants/linear_drag.cpp) and a fault
// model (examples/faults/actuator_losses.cpp), linked into this test as a user would link them:
// one file and one registration line each. Everything
// below reaches them through the registries, the declared parameters and the CLI built with
// them (`platoon_examples`); test_conformance.cpp and test_fault_conformance.cpp, linked in too,
// run the interface contracts over them.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>

#include "platoon/core/controller_family.hpp"
#include "platoon/core/error.hpp"
#include "platoon/core/fault_model.hpp"
#include "platoon/core/parameters.hpp"
#include "platoon/core/plant_model.hpp"
#include "platoon/io/scenario_io.hpp"
#include "platoon/rt_executor/executor.hpp"
#include "run_binary.hpp"

using namespace platoon;
namespace fs = std::filesystem;

namespace {

int run(const std::string& binary, const std::string& args, std::string& out) {
  return platoon_test::run_binary(binary, args, out);
}

std::uint64_t fingerprint_of(const std::vector<std::string>& set) {
  core::Scenario s = io::load_scenario("linear", set);
  rt::Executor ex(s);
  rt::Sink none;
  const rt::RunResult r = ex.run(none);
  EXPECT_FALSE(r.divergence.has_value()) << r.divergence->message();
  return r.fingerprint;
}

}  // namespace

// Registered after the built-ins, with their parameters declared under their own paths.
TEST(ExtensionExamples, RegisteredWithTheirParameters) {
  EXPECT_EQ(core::controller_families().names().back(), "pd-consensus");
  EXPECT_EQ(core::plant_models().names().back(), "linear-drag");
  const core::DeclaredParameter* k_p = core::find_parameter("controller.pd.k_p");
  ASSERT_NE(k_p, nullptr);
  EXPECT_EQ(k_p->owners, "controller.family pd-consensus");
  ASSERT_NE(core::find_parameter("plant.drag.b"), nullptr);
  EXPECT_EQ(core::Scenario{}.parameters.number("plant.drag.b"), 50.0);
}

// Their constants are used: another gain, another run; another drag, another run; and the
// plant is v' = u - (b/m) v + d/m.
TEST(ExtensionExamples, TheirParametersChangeTheRun) {
  const std::vector<std::string> pd = {"controller.family=pd-consensus", "duration=3",
                                       "metrics.t_settle=1"};
  auto with = [&](std::vector<std::string> s, const std::string& extra) {
    s.push_back(extra);
    return s;
  };
  EXPECT_EQ(fingerprint_of(pd), fingerprint_of(with(pd, "controller.pd.k_p=1")));  // default
  EXPECT_NE(fingerprint_of(pd), fingerprint_of(with(pd, "controller.pd.k_p=3")));
  const auto drag = with(pd, "plant.kind=linear-drag");
  EXPECT_NE(fingerprint_of(drag), fingerprint_of(with(drag, "plant.drag.b=500")));
  core::Scenario s = io::load_scenario("linear", {"plant.drag.b=90"});
  core::PlantParams p;
  p.mass = 1800.0;
  const core::PlantModel& plant = core::plant_model("linear-drag");
  plant.configure(s, p);
  const double x[2] = {3.0, 12.0};
  double dx[2];
  plant.rhs(p, 0, x, 0.5, 360.0, dx);
  EXPECT_EQ(dx[0], 12.0);
  EXPECT_DOUBLE_EQ(dx[1], 0.5 - 90.0 / 1800.0 * 12.0 + 360.0 / 1800.0);
}

// The fault model acts at the actuator: at efficiency 0 every input AV2 applies in [1, 2) s is
// 0 and none outside is; at efficiency 1 the run is the unfaulted one, bit for bit.
TEST(ExtensionExamples, TheFaultModelActsAtTheActuator) {
  EXPECT_EQ(core::fault_models().names().back(), "actuator_losses");
  struct Inputs final : rt::Sink {
    std::vector<std::pair<double, double>> u2;  // (t, u_x) at AV2's triggers
    void on_trigger(const rt::TriggerRecord& r, const rt::RunView&) override {
      if (r.vehicle == 2) u2.emplace_back(r.t, r.u[0]);
    }
  };
  core::Scenario s = io::load_scenario("linear", {"duration=3", "metrics.t_settle=1"});
  core::add_fault(s, "actuator_losses", {{"vehicle", 2}, {"efficiency", 0.0}}, 1.0, 2.0);
  Inputs inputs;
  rt::Executor(s).run(inputs);
  std::size_t inside = 0;
  for (const auto& [t, u] : inputs.u2) {
    if (t >= 1.0 && t < 2.0) {
      EXPECT_EQ(u, 0.0) << t;
      ++inside;
    } else {
      EXPECT_NE(u, 0.0) << t;
    }
  }
  EXPECT_GT(inside, 100u);
  EXPECT_EQ(
      fingerprint_of({"duration=3", "metrics.t_settle=1",
                      "faults.actuator_losses=[{vehicle: 2, efficiency: 1, start: 1, end: 2}]"}),
      fingerprint_of({"duration=3", "metrics.t_settle=1"}));
}

// `--compare` keeps its columns aligned with a policy name longer than the built-ins'.
TEST(ExtensionExamples, CompareAlignsALongPolicyName) {
  const fs::path dir = fs::path(testing::TempDir()) / "platoon_compare_long";
  fs::remove_all(dir);
  std::string out;
  ASSERT_EQ(
      run(PLATOON_EXAMPLES_BINARY,
          "run linear --compare self,relative-threshold --set duration=1 --out " + dir.string(),
          out),
      0)
      << out;
  std::vector<std::string> lines;
  std::istringstream in(out);
  for (std::string l; std::getline(in, l);)
    if (l.rfind("  policy", 0) == 0 || l.rfind("  self", 0) == 0 || l.rfind("  relative", 0) == 0)
      lines.push_back(l);
  ASSERT_EQ(lines.size(), 3u) << out;
  for (const std::string& l : lines) EXPECT_EQ(l.size(), lines[0].size()) << out;
  fs::remove_all(dir);
}

// Through the CLI built with them: listed, configurable by --set, validated by name (exit 2),
// run; the stock `platoon`, which does not link them, refuses their names.
TEST(ExtensionExamples, TheCommandBuiltWithThemKnowsThem) {
  std::string out;
  ASSERT_EQ(run(PLATOON_EXAMPLES_BINARY, "parameters", out), 0) << out;
  EXPECT_NE(out.find("controller.pd.k_p"), std::string::npos) << out;
  EXPECT_NE(out.find("plant.drag.b"), std::string::npos) << out;
  out.clear();
  ASSERT_EQ(run(PLATOON_EXAMPLES_BINARY, "--help", out), 0);
  EXPECT_NE(out.find("pd-consensus"), std::string::npos);
  EXPECT_NE(out.find("linear-drag"), std::string::npos);
  const fs::path dir = fs::path(testing::TempDir()) / "platoon_pd_run";
  fs::remove_all(dir);
  out.clear();
  EXPECT_EQ(run(PLATOON_EXAMPLES_BINARY,
                "run linear -q --set controller.family=pd-consensus --set plant.kind=linear-drag "
                "--set plant.drag.b=80 --set controller.pd.k_d=3 --set duration=3 "
                "--set metrics.t_settle=1 --out " +
                    dir.string(),
                out),
            0)
      << out;
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
  fs::remove_all(dir);
  out.clear();
  EXPECT_EQ(
      run(PLATOON_EXAMPLES_BINARY,
          "show-config linear --set controller.family=pd-consensus --set controller.pd.k_p=0", out),
      2);
  EXPECT_NE(out.find("controller.pd.k_p: must be in (0, 100] 1/s^2, got 0"), std::string::npos)
      << out;
  out.clear();
  EXPECT_EQ(run(PLATOON_EXAMPLES_BINARY, "show-config linear --set plant.drag.bb=1", out), 2);
  EXPECT_NE(out.find("did you mean 'b'?"), std::string::npos) << out;
  out.clear();
  EXPECT_EQ(run(PLATOON_BINARY, "show-config linear --set controller.pd.k_p=1", out), 2);
  EXPECT_NE(out.find("controller.pd"), std::string::npos) << out;
  // The fault model: listed, validated by name, unknown to the stock command.
  out.clear();
  ASSERT_EQ(run(PLATOON_EXAMPLES_BINARY, "faults", out), 0) << out;
  EXPECT_NE(out.find("faults.actuator_losses"), std::string::npos) << out;
  const std::string bad =
      " --set 'faults.actuator_losses=[{vehicle: 2, efficiency: 2, start: 1, end: 2}]'";
  out.clear();
  EXPECT_EQ(run(PLATOON_EXAMPLES_BINARY, "show-config linear" + bad, out), 2);
  EXPECT_NE(out.find("faults.actuator_losses[0].efficiency: must be in [0, 1], got 2"),
            std::string::npos)
      << out;
  out.clear();
  EXPECT_EQ(run(PLATOON_BINARY, "show-config linear" + bad, out), 2);
  EXPECT_NE(out.find("actuator_losses"), std::string::npos) << out;
}

// A scenario written by the command with the examples linked in names their blocks only where
// it uses them (or changed them), so the stock `platoon` reads what it wrote for the paper.
TEST(ExtensionExamples, AScenarioTheyDoNotUseReadsWithoutThem) {
  const fs::path dir = fs::path(testing::TempDir()) / "platoon_examples_written";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string paper, pd;
  ASSERT_EQ(
      run(PLATOON_EXAMPLES_BINARY, "show-config linear > " + (dir / "paper.yaml").string(), paper),
      0);
  ASSERT_EQ(
      run(PLATOON_EXAMPLES_BINARY,
          "show-config linear --set controller.family=pd-consensus > " + (dir / "pd.yaml").string(),
          pd),
      0);
  std::string out;
  EXPECT_EQ(run(PLATOON_BINARY, "show-config " + (dir / "paper.yaml").string(), out), 0) << out;
  out.clear();
  EXPECT_EQ(run(PLATOON_EXAMPLES_BINARY, "show-config " + (dir / "pd.yaml").string(), out), 0);
  EXPECT_NE(out.find("pd:"), std::string::npos) << out;  // written where it is used
  EXPECT_EQ(out.find("drag:"), std::string::npos) << out;
}
