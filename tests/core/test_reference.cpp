#include <gtest/gtest.h>

#include <cmath>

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

// A sine segment: v = v0 + A sin ωτ, r̈ = Aω cos ωτ; r, ṙ, r̈ consistent by central differences,
// continuous into the hold that follows (whose speed is the segment's last), and exact at the
// knots: after a whole period the speed is back to v0 and the distance is v0·P.
TEST(Reference, SineSegmentIsConsistentAndContinuous) {
  using K = SpeedSegment::Kind;
  const double w = 0.5, P = 2 * 3.14159265358979323846 / w;
  const ReferenceAxisSpec spec{
      10.0, 20.0, {{K::hold, 2.0, 0, 0, 0}, {K::sine, P, 0, 1.5, w}, {K::sine, 1.0, 0, 1.0, 2.0}}};
  const ReferenceAxis r(spec);
  EXPECT_NEAR(r.at(2.0 + P).v, 20.0, 1e-12);
  EXPECT_NEAR(r.at(2.0 + P).p - r.at(2.0).p, 20.0 * P, 1e-9);
  EXPECT_NEAR(r.at(2.0 + P / 4).v, 21.5, 1e-12);
  EXPECT_NEAR(r.at(2.0).a, 1.5 * w, 1e-12);  // the sine starts with its slope
  for (double t : {2.5, 5.0, 13.9, 2.0 + P + 0.5, 50.0}) {
    const double h = 1e-5;
    EXPECT_NEAR((r.at(t + h).p - r.at(t - h).p) / (2 * h), r.at(t).v, 1e-6) << "t = " << t;
    EXPECT_NEAR((r.at(t + h).v - r.at(t - h).v) / (2 * h), r.at(t).a, 1e-6) << "t = " << t;
  }
  const double end = 3.0 + P;  // into the final hold: the speed at the last segment's end
  EXPECT_NEAR(r.at(end + 1.0).v, 20.0 + std::sin(2.0), 1e-12);
  EXPECT_NEAR(r.at(end + 1e-9).p, r.at(end - 1e-9).p, 1e-7);
}

// A `ramp` segment is a constant acceleration (v_end − v0)/duration: lti-cacc's leader holds
// 20 m/s for 5 s (100 m), ramps to 25 m/s over 5 s at 1 m/s² (112.5 m), holds 10 s (250 m),
// then brakes to 17 m/s over 4 s at −2 m/s² (84 m).
TEST(Reference, RampSegmentIsAConstantAcceleration) {
  const Scenario s = builtin_scenario("lti-cacc");
  const ReferenceTrajectory r(s.reference_x, s.reference_y);
  const ReferenceSample mid = r.at(7.0, 0);
  EXPECT_NEAR(mid.p, 100.0 + 20.0 * 2.0 + 0.5 * 1.0 * 4.0, 1e-12);
  EXPECT_NEAR(mid.v, 22.0, 1e-12);
  EXPECT_DOUBLE_EQ(mid.a, 1.0);
  EXPECT_NEAR(r.at(10.0, 0).p, 212.5, 1e-12);
  EXPECT_NEAR(r.at(20.0, 0).p, 462.5, 1e-12);
  EXPECT_DOUBLE_EQ(r.at(22.0, 0).a, -2.0);
  EXPECT_NEAR(r.at(24.0, 0).p, 546.5, 1e-11);
  EXPECT_NEAR(r.at(24.0, 0).v, 17.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.at(26.0, 0).a, 0.0);  // the speed holds after the last segment
  EXPECT_NEAR(r.at(26.0, 0).p, 546.5 + 34.0, 1e-11);
}

// Many pieces (a falsifier's profile) are found by a binary search, a handful by a scan: both
// must pick the piece that starts at or before t. 40 ramps of 0.5 s alternating +1 and −1 m/s²
// from 10 m/s: at every instant, piece starts included, r̈ is the piece's and ṙ the sum so far.
TEST(Reference, AProfileOfManyPiecesIsReadPieceByPiece) {
  ReferenceAxisSpec spec;
  spec.v0 = 10.0;
  double v = spec.v0;
  for (int k = 0; k < 40; ++k) {
    v += (k % 2 == 0 ? 1.0 : -1.0) * 0.5;
    spec.segments.push_back({SpeedSegment::Kind::ramp, 0.5, v});
  }
  const ReferenceAxis r(spec);
  for (int m = 0; m <= 4000; ++m) {
    const double t = m * 0.005;
    const int k = std::min(static_cast<int>(m / 100), 40);  // the piece that holds t
    const double a = k == 40 ? 0.0 : (k % 2 == 0 ? 1.0 : -1.0);
    const double dt = t - 0.5 * k;
    ASSERT_DOUBLE_EQ(r.at(t).a, a) << "t = " << t;
    ASSERT_NEAR(r.at(t).v, 10.0 + (k % 2 == 0 ? 0.0 : 0.5) + a * dt, 1e-12) << "t = " << t;
  }
  EXPECT_DOUBLE_EQ(r.at(-1.0).a, 1.0);  // before the first piece: the first
}
