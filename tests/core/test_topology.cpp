#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "platoon/core/error.hpp"
#include "platoon/core/topology.hpp"

using namespace platoon::core;

// The predecessor chain's H is lower bidiagonal with 1 on the diagonal (each vehicle has one
// in-edge): triangular, so every eigenvalue is exactly 1.
TEST(Topology, PredecessorHHasUnitEigenvalues) {
  const Topology t = Topology::build({TopologyKind::predecessor, {}, {}}, 4);
  const Eigen::MatrixXd H = t.H();
  const Eigen::VectorXcd ev = H.eigenvalues();
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(std::abs(ev[i] - 1.0), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(H(1, 0), -1.0);
  EXPECT_DOUBLE_EQ(H(0, 0), 1.0);
}

// AV3 has no in-edge, so node 0 cannot reach it: the error must name AV3 and only AV3.
TEST(Topology, UnreachableVehicleIsNamed) {
  const Topology t(4, {{0, 1}, {1, 2}, {2, 4}});
  EXPECT_EQ(t.unreachable_from_reference(), std::vector<int>{3});
  try {
    t.require_admissible();
    FAIL() << "not rejected";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("AV3"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("AV4"), std::string::npos) << msg;
  }
}

// A cycle not reached from node 0 makes both its vehicles unreachable.
TEST(Topology, UnreachableCycle) {
  const Topology t(3, {{0, 1}, {3, 2}, {2, 3}});
  EXPECT_EQ(t.unreachable_from_reference(), (std::vector<int>{2, 3}));
}

// Rows of L sum to zero; B marks exactly the pinned vehicles.
TEST(Topology, LaplacianAndPinning) {
  const Topology t = Topology::build({TopologyKind::leader_predecessor, {}, {}}, 4);
  const Eigen::MatrixXd L = t.laplacian();
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(L.row(i).sum(), 0.0, 1e-15);
  EXPECT_EQ(t.pinning().trace(), 4.0);
  const Topology b = Topology::build({TopologyKind::bidirectional, {}, {}}, 4);
  EXPECT_EQ(b.edges().size(), 4u + 3u);
  EXPECT_EQ(b.in_neighbours(2), (std::vector<int>{1, 3}));
}

// Bad edges are rejected with their index.
TEST(Topology, BadEdges) {
  EXPECT_THROW(Topology(3, {{0, 1}, {1, 1}}), InputError);
  EXPECT_THROW(Topology(3, {{0, 1}, {0, 1}}), InputError);
  EXPECT_THROW(Topology(3, {{0, 4}}), InputError);
  try {
    Topology(3, {{0, 1}, {5, 2}});
    FAIL() << "an edge from node 5 of 3 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "topology.edges[1].from");
  }
}

// `random` contains a spanning tree rooted at node 0 by construction, for any seed and size.
TEST(Topology, RandomIsAlwaysAdmissibleAndSeeded) {
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    TopologySpec spec{TopologyKind::random, {}, {0.1, 0.1, seed}};
    const int n = 1 + static_cast<int>(seed % 12);
    const Topology t = Topology::build(spec, n);
    ASSERT_TRUE(t.admissible()) << "seed " << seed;
    ASSERT_EQ(Topology::build(spec, n).edges(), t.edges());
  }
}
