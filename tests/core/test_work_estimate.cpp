// The work estimate the CLI asks --yes on (core/work_estimate.hpp): its counts follow the
// scenario, and a random topology's expected link count is what the drawn topologies have.
#include <gtest/gtest.h>

#include "platoon/core/scenario.hpp"
#include "platoon/core/topology.hpp"
#include "platoon/core/work_estimate.hpp"

using namespace platoon::core;

TEST(WorkEstimate, CountsFollowDurationPeriodVehiclesAndLinks) {
  Scenario s = linear_scenario();
  s.topology = TopologySpec{};  // predecessor: one link each
  s.duration = 50;
  s.measurement.T = 1e-3;
  const WorkEstimate w = estimate_work(s);
  const double n = static_cast<double>(s.vehicles.size());
  EXPECT_DOUBLE_EQ(w.vehicle_samples, 50000 * n);
  EXPECT_DOUBLE_EQ(w.link_samples, 50000 * n);
  EXPECT_DOUBLE_EQ(w.seconds, w.vehicle_samples * kSecondsPerVehicleSample +
                                  w.link_samples * kSecondsPerLinkSample);
  s.duration = 100;
  EXPECT_DOUBLE_EQ(estimate_work(s).vehicle_samples, 2 * w.vehicle_samples);
  s.measurement.T = 2e-3;
  EXPECT_DOUBLE_EQ(estimate_work(s).vehicle_samples, w.vehicle_samples);
  s.topology.kind = TopologyKind::leader_predecessor;
  EXPECT_DOUBLE_EQ(estimate_work(s).link_samples, 50000 * (2 * n - 1));
  s.topology.kind = TopologyKind::explicit_edges;
  s.topology.edges = {{0, 1}, {1, 2}, {2, 3}, {0, 3}, {3, 4}, {1, 4}, {0, 2}};
  EXPECT_DOUBLE_EQ(estimate_work(s).link_samples, 50000 * 7.0);
  EXPECT_NE(w.text().find("vehicle-samples"), std::string::npos);
}

TEST(WorkEstimate, RandomTopologyLinksAreTheDrawnOnesExpectedCount) {
  for (const double p : {0.02, 0.1, 0.3}) {
    TopologySpec t;
    t.kind = TopologyKind::random;
    t.random.extra_edge_probability = p;
    t.random.pin_probability = 0.2;
    const int n = 300;
    double drawn = 0;
    const int seeds = 5;
    for (int seed = 1; seed <= seeds; ++seed) {
      t.random.seed = static_cast<std::uint64_t>(seed);
      drawn += static_cast<double>(topology_edges(t, n).size()) / seeds;
    }
    Scenario s = linear_scenario();
    s.vehicles.resize(n, s.vehicles.front());
    s.topology = t;
    s.duration = 1;
    s.measurement.T = 1e-3;
    const double expected = estimate_work(s).link_samples / 1000;
    // Duplicates (a tree or pin edge drawn again) make the drawn count a little lower; the
    // binomial spread over 5 seeds is far below 3 %.
    EXPECT_NEAR(drawn / expected, 1.0, 0.03) << "p = " << p;
  }
}
