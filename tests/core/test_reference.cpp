#include <gtest/gtest.h>

#include "platoon/core/scenario.hpp"

using namespace platoon::core;

namespace {
ReferenceTrajectory paper_reference() {
  const Scenario s = linear_scenario();
  return ReferenceTrajectory(s.reference_x, s.reference_y);
}
}  // namespace

// During the ramp v goes 12 → 6 along a symmetric S-curve, so the mean speed is 9 m/s and the
// distance covered over 6 s is exactly 54 m.
TEST(Reference, RampCoversExactly54Metres) {
  const auto r = paper_reference();
  EXPECT_NEAR(r.at(31.0, 0).p - r.at(25.0, 0).p, 54.0, 1e-12);
}

// r_x(0) = 50; 12 m/s for 25 s adds 300 m; the ramp 54 m; 6 m/s for 19 s adds 114 m.
TEST(Reference, PositionsAtKnots) {
  const auto r = paper_reference();
  EXPECT_DOUBLE_EQ(r.at(0.0, 0).p, 50.0);
  EXPECT_NEAR(r.at(25.0, 0).p, 350.0, 1e-12);
  EXPECT_NEAR(r.at(50.0, 0).p, 518.0, 1e-11);
  EXPECT_DOUBLE_EQ(r.at(10.0, 1).p, 5.4);
  EXPECT_DOUBLE_EQ(r.at(10.0, 1).v, 0.0);
}

// At the ramp's midpoint τ = 1/2: s = 1/2 so v = 9; s'(1/2) = 30/4 − 60/8 + 30/16 = 1.875, so
// r̈ = −6/6 · 1.875.
TEST(Reference, MidRampSpeedAndAcceleration) {
  const auto r = paper_reference();
  const ReferenceSample m = r.at(28.0, 0);
  EXPECT_NEAR(m.v, 9.0, 1e-12);
  EXPECT_NEAR(m.a, -1.875, 1e-12);
  EXPECT_DOUBLE_EQ(r.at(24.0, 0).v, 12.0);
  EXPECT_DOUBLE_EQ(r.at(40.0, 0).v, 6.0);
  EXPECT_DOUBLE_EQ(r.at(40.0, 0).a, 0.0);
}

// ṙ is the derivative of r: a central difference must match to O(h²).
TEST(Reference, SpeedIsDerivativeOfPosition) {
  const auto r = paper_reference();
  for (double t : {1.0, 25.5, 27.3, 30.9, 45.0}) {
    const double h = 1e-5;
    EXPECT_NEAR((r.at(t + h, 0).p - r.at(t - h, 0).p) / (2 * h), r.at(t, 0).v, 1e-6) << "t = " << t;
    EXPECT_NEAR((r.at(t + h, 0).v - r.at(t - h, 0).v) / (2 * h), r.at(t, 0).a, 1e-6) << "t = " << t;
  }
}
