// Registry-driven conformance for fault models (core/fault_model.hpp): every registered model —
// a built-in, or one linked into the binary (examples/faults/, a user's own) — is read and
// written by the schema, has every field range-checked under its own name, and each of its
// fault-matrix rows applies to `linear` and changes the run. A new model is tested by being
// registered; what each built-in does is checked in tests/rt_executor/test_faults.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "platoon/core/error.hpp"
#include "platoon/core/fault_model.hpp"
#include "platoon/core/names.hpp"
#include "platoon/io/scenario_io.hpp"
#include "platoon/rt_executor/executor.hpp"

using namespace platoon;

namespace {

// A model's entry at its declared defaults, in [1, 2) s.
core::FaultEntry default_entry(const core::FaultModel& m) {
  core::FaultEntry e;
  for (std::size_t k = 0; k < m.fields().size(); ++k)
    e.values[k] = m.fields()[k].parameter.default_value;
  e.start = 1.0;
  e.end = 2.0;
  return e;
}

bool has_error(const std::vector<std::string>& errors, const std::string& prefix) {
  for (const std::string& e : errors)
    if (e.rfind(prefix, 0) == 0) return true;
  return false;
}

std::string joined(const std::vector<std::string>& errors) {
  std::string all;
  for (const std::string& e : errors) (all += e) += '\n';
  return all;
}

}  // namespace

// Two entries (one open for ever) survive to_yaml_string → parse_scenario, and the list is
// written under the model's own key.
TEST(FaultConformance, EveryModelRoundTripsThroughTheSchema) {
  for (const core::FaultModel* m : core::fault_models().all()) {
    SCOPED_TRACE(std::string(m->name()));
    core::Scenario s = core::linear_scenario();
    core::FaultEntry e = default_entry(*m);
    s.faults.list(m->name()).push_back(e);
    e.start = 3.0;
    e.end = INFINITY;
    s.faults.list(m->name()).push_back(e);
    const std::string yaml = io::to_yaml_string(s);
    EXPECT_NE(yaml.find("  " + std::string(m->name()) + ":\n"), std::string::npos) << yaml;
    const core::Scenario back = io::parse_scenario(yaml, "round trip");
    EXPECT_TRUE(back == s);
    EXPECT_EQ(back.faults.list(m->name()).size(), 2u);
  }
}

// The default entry is valid; each field out of its range (a vehicle id past N, a number past
// its upper end, a pair entry not finite) is an error naming faults.<model>[0].<field>; a file
// that leaves a field out is refused naming it.
TEST(FaultConformance, EveryFieldIsCheckedUnderItsOwnName) {
  for (const core::FaultModel* m : core::fault_models().all()) {
    SCOPED_TRACE(std::string(m->name()));
    const std::string path = "faults." + std::string(m->name()) + "[0].";
    core::Scenario ok = core::linear_scenario();
    ok.faults.list(m->name()).push_back(default_entry(*m));
    EXPECT_TRUE(core::validation_errors(ok).empty()) << joined(core::validation_errors(ok));
    for (std::size_t k = 0; k < m->fields().size(); ++k) {
      const core::FaultField& f = m->fields()[k];
      const std::string key(f.parameter.key);
      core::Scenario bad = ok;
      core::FaultEntry& e = bad.faults.list(m->name())[0];
      std::string expected = path + key;
      if (f.vehicle) {
        e.values[k][0] = 5;  // `linear` has 4 vehicles
        expected += ": must be a vehicle id in [1, 4], got 5";
      } else if (f.parameter.kind == core::ParameterKind::pair) {
        e.values[k][0] = NAN;
        expected += "[0]: must be a finite number";
      } else {
        e.values[k][0] = f.parameter.hi + 1.0 + std::fabs(f.parameter.hi);
        expected += ": must be in";
      }
      const std::vector<std::string> errors = core::validation_errors(bad);
      EXPECT_TRUE(has_error(errors, expected)) << expected << "\n" << joined(errors);

      // The same entry in a file, without this field.
      std::string entry = "{";
      for (std::size_t j = 0; j < m->fields().size(); ++j) {
        if (j == k) continue;
        const core::Parameter& g = m->fields()[j].parameter;
        (entry += g.key) += ": ";
        if (g.kind == core::ParameterKind::pair) {
          ((entry += '[') += core::number_text(g.default_value[0])) += ", ";
          (entry += core::number_text(g.default_value[1])) += ']';
        } else {
          entry += core::number_text(g.default_value[0]);
        }
        entry += ", ";
      }
      entry += "start: 1, end: 2}";
      const std::string yaml = "faults: {" + std::string(m->name()) + ": [" + entry + "]}\n";
      try {
        io::parse_scenario(yaml, "missing field");
        ADD_FAILURE() << "accepted without " << key << ": " << yaml;
      } catch (const core::InputError& x) {
        EXPECT_NE(std::string(x.what()).find(key), std::string::npos) << x.what();
      }
    }
  }
}

// Every row a model gives the fault matrix (scripts/robustness.py) is a valid `--set` on
// `linear`, and its first row changes the run's fingerprint: the hooks are installed and act.
TEST(FaultConformance, EveryModelsMatrixRowsApplyAndChangeTheRun) {
  const std::vector<std::string> shorter = {"duration=28", "trigger.policy=periodic"};
  const auto fingerprint = [](const core::Scenario& s) {
    rt::Sink none;
    rt::Executor ex(s);
    return ex.run(none).fingerprint;
  };
  const std::uint64_t unfaulted = fingerprint(io::load_scenario("linear", shorter));
  for (const core::FaultModel* m : core::fault_models().all()) {
    SCOPED_TRACE(std::string(m->name()));
    ASSERT_FALSE(m->robustness_cells().empty());
    for (const core::RobustnessCell& c : m->robustness_cells()) {
      std::vector<std::string> set = shorter;
      set.emplace_back(c.set);
      const core::Scenario s = io::load_scenario("linear", set);
      EXPECT_FALSE(s.faults.list(m->name()).empty()) << c.set;
      EXPECT_TRUE(core::validation_errors(s).empty()) << c.set;
    }
    std::vector<std::string> set = shorter;
    set.emplace_back(m->robustness_cells()[0].set);
    EXPECT_NE(fingerprint(io::load_scenario("linear", set)), unfaulted)
        << m->robustness_cells()[0].set;
  }
}
