#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "platoon/core/error.hpp"
#include "platoon/core/parameters.hpp"
#include "platoon/core/scenario.hpp"

using namespace platoon::core;

namespace {
// The single error message for one bad scenario (the test fails if there is not exactly one).
std::string only_error(const Scenario& s) {
  const auto e = validation_errors(s);
  EXPECT_EQ(e.size(), 1u);
  return e.empty() ? "" : e.front();
}
bool has(const std::string& msg, const std::string& part) {
  return msg.find(part) != std::string::npos;
}
}  // namespace

TEST(Scenario, BuiltinsAreValid) {
  EXPECT_TRUE(validation_errors(linear_scenario()).empty());
  EXPECT_TRUE(validation_errors(linear_queue_scenario()).empty());
  EXPECT_THROW(builtin_scenario("nope"), InputError);
}

// docs/model.md §10's table, spot-checked.
TEST(Scenario, PaperConstants) {
  const Scenario l = linear_scenario(), q = linear_queue_scenario();
  EXPECT_EQ(l.vehicles.size(), 4u);
  EXPECT_EQ(l.vehicles[2].delta[0], -20.0);
  EXPECT_EQ(q.vehicles[2].delta[0], -30.0);
  EXPECT_EQ(q.vehicles[2].p0[1], 8.8);
  EXPECT_EQ(l.vehicles[3].mass, 1760.0);
  EXPECT_EQ(l.trigger.T_max, 0.2);
}

TEST(Scenario, SSigmaOutsideOpenUnitInterval) {
  Scenario s = linear_scenario();
  s.trigger.s_sigma = 1.0;
  const std::string e = only_error(s);
  EXPECT_TRUE(has(e, "trigger.s_sigma")) << e;
  EXPECT_TRUE(has(e, "(0, 1)")) << e;
}

TEST(Scenario, TMaxMustBePositive) {
  Scenario s = linear_scenario();
  s.trigger.T_max = 0.0;
  EXPECT_TRUE(has(only_error(s), "trigger.T_max"));
  s.trigger.T_max = -1.0;
  EXPECT_TRUE(has(only_error(s), "trigger.T_max"));
}

TEST(Scenario, NonFiniteNumbersRefused) {
  Scenario s = linear_scenario();
  s.vehicles[1].p0[0] = NAN;
  std::string e = only_error(s);
  EXPECT_TRUE(has(e, "vehicles[1].p0[0]") && has(e, "finite")) << e;
  s = linear_scenario();
  s.parameters.set("observer.L1", INFINITY);
  e = only_error(s);
  EXPECT_TRUE(has(e, "observer.L1")) << e;
}

TEST(Scenario, UnitsInMessages) {
  Scenario s = linear_scenario();
  s.vehicles[0].mass = -5;
  const std::string e = only_error(s);
  EXPECT_TRUE(has(e, "vehicles[0].mass") && has(e, "kg")) << e;
}

TEST(Scenario, EveryProblemListed) {
  Scenario s = linear_scenario();
  s.trigger.s_D = 0;
  s.measurement.zeta_bar = -1;
  s.parameters.set("controller.rbf.count", 99);
  EXPECT_EQ(validation_errors(s).size(), 3u);
  EXPECT_THROW(validate(s), InputError);
}

TEST(Scenario, NonAdmissibleTopologyNamesVehicles) {
  Scenario s = linear_scenario();
  s.topology.kind = TopologyKind::explicit_edges;
  s.topology.edges = {{0, 1}, {1, 2}, {2, 4}};
  const std::string e = only_error(s);
  EXPECT_TRUE(has(e, "AV3") && has(e, "topology")) << e;
}

TEST(Scenario, SampleGridAndDuration) {
  Scenario s = linear_scenario();
  s.measurement.T = 1.5e-10;
  EXPECT_FALSE(validation_errors(s).empty());
  s = linear_scenario();
  s.metrics.t_settle = 60;
  EXPECT_TRUE(has(only_error(s), "metrics.t_settle"));
}

// An unknown policy names the field, the registered names and the closest one.
TEST(Scenario, UnknownPolicySuggestsClosest) {
  Scenario s = linear_scenario();
  s.trigger.policy = "self+gaurd";
  const std::string e = only_error(s);
  EXPECT_TRUE(has(e, "trigger.policy")) << e;
  EXPECT_TRUE(has(e, "self, periodic, event, self+guard")) << e;
  EXPECT_TRUE(has(e, "did you mean 'self+guard'")) << e;
}

// The event queue's packed keys (20-bit vehicle, 42-bit insertion counter) are limits of the
// scenario: 1e6 s at T = 1 µs puts 6e12 events on the sample grid of 4 vehicles, more than half
// of 2^42 (2.2e12); 100,001 vehicles are one more than the 20 bits are allowed to carry.
TEST(Scenario, EventQueueKeyLimits) {
  Scenario s = linear_scenario();
  s.duration = 1e6;
  s.measurement.T = 1e-6;
  s.integrator.h_max = 1e-6;
  s.controller.udot_step = 1e-7;
  EXPECT_TRUE(has(only_error(s), "duration: duration/measurement.T x (vehicles + 2)"));
  s = linear_scenario();
  s.vehicles.resize(kMaxVehicles + 1, s.vehicles.back());
  const auto e = validation_errors(s);
  ASSERT_FALSE(e.empty());
  EXPECT_TRUE(has(e.front(), "vehicles: must list between 1 and 100000")) << e.front();
}

// v_end on a hold segment would be ignored and then lost from the written scenario.yaml (found
// by fuzz_set_paths: the round trip differed), so it is refused.
TEST(Scenario, VEndOnlyOnQuinticSegments) {
  Scenario s = linear_scenario();
  ASSERT_EQ(s.reference_x.segments[0].kind, SpeedSegment::Kind::hold);
  s.reference_x.segments[0].v_end = 15.0;
  EXPECT_NE(only_error(s).find("reference.x.segments[0].v_end: a hold segment does not ramp"),
            std::string::npos);
}

// Declared parameters (core/parameters.hpp) read as their defaults until set; two sets of values
// are equal when every declared parameter reads the same, however they were stored; an
// undeclared path is a programming error.
TEST(Parameters, ValuesReadTheirDefaultsAndCompareByValue) {
  ParameterValues a, b;
  EXPECT_EQ(a.number("controller.cacc.h"), 0.5);
  EXPECT_EQ(a.pair("controller.K2"), (std::array<double, 2>{35.0, 5.0}));
  b.set("controller.cacc.h", 0.5);  // stored, but the default: still equal
  EXPECT_EQ(a, b);
  b.set("controller.cacc.h", 0.25);
  EXPECT_FALSE(a == b);
  EXPECT_EQ(b.number("controller.cacc.h"), 0.25);
  EXPECT_THROW(a.number("controller.cacc.hh"), std::logic_error);
  EXPECT_THROW(b.set("plant.no_such", 1.0), std::logic_error);
  // Every declared path is found, once, with its owners.
  std::set<std::string> paths;
  for (const DeclaredParameter& d : declared_parameters()) {
    EXPECT_TRUE(paths.insert(d.path).second) << d.path;
    EXPECT_EQ(find_parameter(d.path), &d);
    EXPECT_FALSE(d.owners.empty());
  }
  EXPECT_EQ(find_parameter("controller.cacc.k_p")->owners, "controller.family cacc, acc");
  EXPECT_EQ(find_parameter("nothing"), nullptr);
}
