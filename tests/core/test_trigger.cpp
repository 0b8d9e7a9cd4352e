#include <gtest/gtest.h>

#include "platoon/core/trigger.hpp"

using namespace platoon::core;

// Defaults s_σ = 0.1, s_D = 0.05, s_Λ = 1, T_max = 0.2 (MODEL.md §9).
// x: (0.1·2 + 0.05)/10 = 0.025 by the rule; y: 0.05/max(0.5, 1) = 0.05 by the floor. min → x.
TEST(SelfTrigger, RuleByHand) {
  const TriggerParams p;
  const double u[2] = {2.0, 0.0}, ud[2] = {10.0, 0.5};
  const TriggerDecision d = self_trigger_interval(p, u, ud);
  EXPECT_DOUBLE_EQ(d.interval, 0.025);
  EXPECT_EQ(d.term, TriggerTerm::rule);
  EXPECT_EQ(d.axis, 0);
}

// |u̇̂| < s_Λ on both axes: the floor sets the interval: y gives 0.05/1 < x's 0.06/1.
TEST(SelfTrigger, SLambdaFloor) {
  const TriggerParams p;
  const double u[2] = {0.1, 0.0}, ud[2] = {0.5, -0.2};
  const TriggerDecision d = self_trigger_interval(p, u, ud);
  EXPECT_DOUBLE_EQ(d.interval, 0.05);
  EXPECT_EQ(d.term, TriggerTerm::s_lambda_floor);
  EXPECT_EQ(d.axis, 1);
}

// (0.1·2 + 0.05)/1 = 0.25 > T_max on x, and y's 0.05/... is also capped by u = 3: T_max wins.
TEST(SelfTrigger, TMaxCap) {
  const TriggerParams p;
  const double u[2] = {2.0, 3.0}, ud[2] = {0.001, 0.0};
  const TriggerDecision d = self_trigger_interval(p, u, ud);
  EXPECT_DOUBLE_EQ(d.interval, 0.2);
  EXPECT_EQ(d.term, TriggerTerm::t_max_cap);
}

// Hold error |u − ū| ≥ s_σ|u| + s_D on either axis (threshold 0.15 for u = 1).
TEST(EventTrigger, HoldErrorThreshold) {
  const TriggerParams p;
  const double u[2] = {1.0, 0.0};
  const double below[2] = {1.14, 0.0}, at[2] = {0.85, 0.0}, y_axis[2] = {1.0, 0.05};
  EXPECT_FALSE(hold_error_reached(p, u, below));
  EXPECT_TRUE(hold_error_reached(p, u, at));
  EXPECT_TRUE(hold_error_reached(p, u, y_axis));
}

// sampled timing: floor(Δ/T + 1e-9) periods, at least one; an exact multiple is not lost to
// rounding (0.003/0.001 = 2.9999999999999996 in binary).
TEST(SampledTiming, Steps) {
  EXPECT_EQ(sampled_steps(0.0005, 0.001), 1);
  EXPECT_EQ(sampled_steps(0.0025, 0.001), 2);
  EXPECT_EQ(sampled_steps(0.003, 0.001), 3);
  EXPECT_EQ(sampled_steps(0.2, 0.001), 200);
}
