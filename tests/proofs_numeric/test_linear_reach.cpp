// Certified reachability of switched linear systems (proofs_numeric/linear_reach.hpp): enclosures
// of closed forms, a case plain double arithmetic gets wrong, and ARCH-COMP PLAD01 against the
// reachable minimum computed independently from the benchmark's matrices.
#include <gtest/gtest.h>

#include <cmath>

#include "../../proofs_numeric/src/certified/generator_sum.hpp"  // white-box: the sums
#include "../../proofs_numeric/src/certified/step_integral.hpp"
#include "../io/arch_platoon_model.hpp"
#include "plad01_problem.hpp"
#include "platoon/core/error.hpp"
#include "platoon/io/scenario_io.hpp"
#include "platoon/proofs_numeric/certified_zeno.hpp"
#include "platoon/proofs_numeric/linear_reach.hpp"
#include "platoon/proofs_numeric/verification.hpp"

using namespace platoon;
using proofs::CertifiedVerdict;

namespace {

proofs::LinearReachProblem scalar(double a, double w_lo, double w_hi, double duration, int steps) {
  proofs::LinearReachProblem p;
  p.name = "scalar";
  p.modes = {{"only", Eigen::MatrixXd::Constant(1, 1, a), Eigen::MatrixXd::Constant(1, 1, 1.0)}};
  p.schedule = {{0.0, 0}};
  p.x0_lo = p.x0_hi = Eigen::VectorXd::Zero(1);
  p.w_lo = Eigen::VectorXd::Constant(1, w_lo);
  p.w_hi = Eigen::VectorXd::Constant(1, w_hi);
  p.duration = duration;
  p.steps = steps;
  proofs::OutputBound b;
  b.name = "x";
  b.c = Eigen::RowVectorXd::Ones(1);
  p.outputs = {b};
  return p;
}

}  // namespace

// ẋ = a x + w, x(0) = 0, |w| <= 1: the largest x(t) over [0, T] is (1 − e^{aT})/(−a) at T (for
// a < 0 the input w = 1 throughout), the smallest its negative. Certified encloses, attained is
// reached, and both are within a step's change of it.
TEST(LinearReach, ScalarClosedFormIsEnclosed) {
  for (const double a : {-2.0, -0.5, -0.01, 0.3}) {
    const double T = 3.0;
    const double exact = std::expm1(a * T) / a;
    const auto r = proofs::certify_linear_reach(scalar(a, -1, 1, T, 300)).outputs[0];
    SCOPED_TRACE(a);
    EXPECT_GE(r.certified_hi, exact);
    EXPECT_LE(r.certified_lo, -exact);
    EXPECT_LE(r.attained_hi, exact);
    EXPECT_GE(r.attained_lo, -exact);
    // The attained value is at the last grid instant before T: a step (0.01 s) of |ẋ| <= 1 + |a|x.
    const double step_change = 0.01 * (1 + std::fabs(a) * exact);
    EXPECT_GT(r.attained_hi, exact - step_change);
    EXPECT_LT(r.certified_hi, exact + step_change);
  }
}

// ẋ1 = x2, ẋ2 = −x1 + w, |w| <= 1: x1(t) = ∫ sin(t − s) w(s) ds, largest at t = 6 with w the
// sign of sin(6 − s): ∫_0^6 |sin u| du = 3 + cos 6. The integrand changes sign once, at s = 6 − π,
// inside a step: the method's sign test must catch it.
TEST(LinearReach, OscillatorClosedFormIsEnclosed) {
  proofs::LinearReachProblem p = scalar(0, -1, 1, 6.0, 600);
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, -1, 0;
  B << 0, 1;
  p.modes = {{"only", A, B}};
  p.x0_lo = p.x0_hi = Eigen::VectorXd::Zero(2);
  p.outputs[0].c = Eigen::RowVectorXd::Unit(2, 0);
  const auto r = proofs::certify_linear_reach(p).outputs[0];
  const double exact = 3 + std::cos(6.0);
  EXPECT_GE(r.certified_hi, exact);
  EXPECT_LE(r.attained_hi, exact);
  // Over a step the direction e^{Aᵀτ}ℓ = ℓ + τ e_2 + O(τ²) is enclosed, which adds at most
  // h·∫_0^6 |cos u| du = h (4 + sin 6) = 0.0372: h times the input's total effect on x2.
  EXPECT_LT(r.certified_hi - exact, 0.01 * (4 + std::sin(6.0)));
  EXPECT_GT(r.attained_hi, exact - 0.01);
  EXPECT_LE(r.certified_lo, -exact);
}

// ẋ = x from x(0) ∈ [1, 1.5], no input, 10 steps of 0.1: x(t) = x0 e^t is convex, so the output
// between grid instants rises above the first-order extrapolation x_k (1 + h) by up to
// h² x/2 ≈ 0.0136 at the end: the bound's second-order term must cover it (and the initial box's
// part of the support function is exercised).
TEST(LinearReach, ConvexGrowthBetweenGridInstantsIsCovered) {
  proofs::LinearReachProblem p = scalar(1.0, 0, 0, 1.0, 10);
  p.x0_lo[0] = 1.0;
  p.x0_hi[0] = 1.5;
  const auto r = proofs::certify_linear_reach(p).outputs[0];
  EXPECT_GE(r.certified_hi, 1.5 * std::exp(1.0));
  EXPECT_LE(r.certified_lo, 1.0);
  EXPECT_LE(r.attained_hi, 1.5 * std::exp(0.9) * (1 + 1e-15));  // the last grid instant before 1
  EXPECT_GE(r.attained_hi, 1.5 * std::exp(0.9) * (1 - 1e-12));
  EXPECT_LT(r.certified_hi, 1.5 * std::exp(1.0) + 0.05);
}

// Switching between two equal modes is no switching: the bounds carried through the segments'
// generators (the sums over earlier steps) enclose the same closed form, as tightly.
TEST(LinearReach, SwitchingBetweenEqualModesChangesNothing) {
  for (const double a : {-0.5, 0.3}) {
    SCOPED_TRACE(a);
    proofs::LinearReachProblem p = scalar(a, -1, 1, 3.0, 300);
    const auto one = proofs::certify_linear_reach(p).outputs[0];
    p.modes.push_back(p.modes[0]);
    p.modes[1].name = "again";
    p.schedule = {{0, 0}, {0.5, 1}, {1.0, 0}, {2.0, 1}, {2.5, 0}};
    const auto two = proofs::certify_linear_reach(p).outputs[0];
    const double exact = std::expm1(a * 3.0) / a;
    EXPECT_GE(two.certified_hi, exact);
    EXPECT_LE(two.attained_hi, exact);
    EXPECT_NEAR(two.attained_hi, one.attained_hi, 1e-12);
    EXPECT_NEAR(two.certified_hi, one.certified_hi, 0.01 * 0.01 * exact);  // O(h²)
  }
}

// The case a plain double computation gets wrong: ẋ = w with w = 1 exactly, over [0, 1] in ten
// steps of 0.1. x(1) = 1, but 0.1 added ten times in double is 0.9999999999999999, so a bound
// from that recursion — the shortcut without rounding — would certify x <= 1 − 1.1e-16, which
// the input w = 1 breaks. The certified bound must contain 1.
TEST(LinearReach, ABoundWithoutItsRoundingIsCaught) {
  double naive = 0;
  for (int k = 0; k < 10; ++k) naive += 0.1 * 1.0;
  ASSERT_LT(naive, 1.0);  // the shortcut's answer is below the true supremum
  const auto r = proofs::certify_linear_reach(scalar(0, 1, 1, 1.0, 10)).outputs[0];
  EXPECT_GE(r.certified_hi, 1.0);
  EXPECT_LE(r.certified_lo, 0.0);         // x(0) = 0
  EXPECT_LE(r.attained_hi, 0.9 + 1e-15);  // reached at t = 0.9, the last grid instant before 1
}

// ARCH-COMP PLAD01: the certified lower bounds of e_1, e_2, e_3 lie below the smallest value the
// benchmark reaches on the 10 ms grid with inputs constant on its steps (computed independently,
// tests/io/arch_platoon_model.hpp), and within 1 m of it; the attained values are that minimum.
TEST(LinearReach, Plad01CertifiedBelowTheReachableMinimum) {
  const proofs::LinearReachProblem p = platoon_test::plad01_problem(2000, -30);
  const auto result = proofs::certify_linear_reach(p);
  for (int j = 0; j < 3; ++j) {
    const auto& r = result.outputs[j];
    const auto exact = arch_platoon::plad01_reachable_min(j + 1, 0.01, 1, 20, -9, 1);
    std::printf(
        "e%d: certified >= %.4f (step at %.2f s), attained %.4f (%.2f s), grid minimum "
        "%.4f (%.2f s)\n",
        j + 1, r.certified_lo, r.certified_lo_time, r.attained_lo, r.attained_lo_time, exact.value,
        exact.time);
    EXPECT_LE(r.certified_lo, exact.value);
    // Issue 26 asks for 1 m; the bound is second order in the step (measured 1–2 mm).
    EXPECT_GT(r.certified_lo, exact.value - 0.01);
    EXPECT_NEAR(r.attained_lo, exact.value, 1e-9 * std::fabs(exact.value));
    EXPECT_EQ(r.verdict, CertifiedVerdict::certified);  // BND30, and so BND42 and BND50
  }
}

TEST(LinearReach, VerdictsFollowTheBounds) {
  proofs::LinearReachProblem p = scalar(-1, -1, 1, 3.0, 300);
  const double exact = -std::expm1(-3.0);  // 0.9502
  p.outputs[0].hi = 1.0;                   // above the certified bound: certified
  EXPECT_EQ(proofs::certify_linear_reach(p).outputs[0].verdict, CertifiedVerdict::certified);
  p.outputs[0].hi = 0.9;  // below what w = 1 reaches: falsified
  EXPECT_EQ(proofs::certify_linear_reach(p).outputs[0].verdict, CertifiedVerdict::falsified);
  const auto r = proofs::certify_linear_reach(p).outputs[0];
  p.outputs[0].hi = (r.attained_hi + r.certified_hi) / 2;  // between: neither
  ASSERT_LT(r.attained_hi, exact);
  EXPECT_EQ(proofs::certify_linear_reach(p).outputs[0].verdict, CertifiedVerdict::inconclusive);
  // A window: over [0, 0.5] only, x stays below 1 − e^{−0.51} = 0.3995 (the bound covers the
  // steps that touch the window, the last [0.5, 0.51]), plus the O(h) of the step's enclosure.
  p.outputs[0].hi = 0.42;
  p.outputs[0].end = 0.5;
  EXPECT_EQ(proofs::certify_linear_reach(p).outputs[0].verdict, CertifiedVerdict::certified);
}

// The attained values come from admissible inputs and initial states only: with nothing moving
// (A = 0, B = 0) and x(0) in [1, 3] the output ranges over exactly [1, 3], and the bound [1, 3]
// is certified — not falsified by a corner just outside the box (a review found the enlarged
// box of the certified side used for the attained side too). ẋ = w, w in [0, 1], over [0, 0.5]:
// the bound covers the steps meeting the window, not the one that starts at its end.
TEST(LinearReach, AttainedValuesAreAdmissibleAndWindowsEndWhereTheySay) {
  proofs::LinearReachProblem p = scalar(0, 0, 0, 1.0, 10);
  p.modes[0].B(0, 0) = 0;
  p.x0_lo[0] = 1;
  p.x0_hi[0] = 3;
  p.outputs[0].lo = 1;
  p.outputs[0].hi = 3;
  auto r = proofs::certify_linear_reach(p).outputs[0];
  EXPECT_EQ(r.attained_lo, 1.0);
  EXPECT_EQ(r.attained_hi, 3.0);
  EXPECT_EQ(r.verdict, CertifiedVerdict::certified);
  p = scalar(0, 0, 1, 1.0, 10);
  p.outputs[0].end = 0.5;
  r = proofs::certify_linear_reach(p).outputs[0];
  EXPECT_GE(r.certified_hi, 0.5);
  EXPECT_LT(r.certified_hi, 0.5 + 1e-12);
  EXPECT_GE(r.attained_lo, 0.0);
}

TEST(LinearReach, AnUnstableSystemBeyondDoubleRangeIsNotCertifiable) {
  const auto r = proofs::certify_linear_reach(scalar(800, -1, 1, 1.0, 100)).outputs[0];
  EXPECT_EQ(r.verdict, CertifiedVerdict::not_certifiable);
}

TEST(LinearReach, BadProblemsNameTheField) {
  auto field_of = [](const proofs::LinearReachProblem& p) {
    try {
      proofs::validate(p);
    } catch (const core::InputError& e) {
      return e.field();
    }
    return std::string("(accepted)");
  };
  proofs::LinearReachProblem p = scalar(-1, -1, 1, 1.0, 100);
  EXPECT_EQ(field_of(p), "(accepted)");
  auto q = p;
  q.modes[0].A(0, 0) = NAN;
  EXPECT_EQ(field_of(q), "modes.only.A[0][0]");
  q = p;
  q.w_hi[0] = INFINITY;
  EXPECT_EQ(field_of(q), "input.lo[0]");
  q = p;
  q.schedule.push_back({0.505, 0});
  EXPECT_EQ(field_of(q), "schedule[1].start");
  q.schedule.back().start = 0.5000000009;  // within 1e-9 s of the grid: still not on it
  EXPECT_EQ(field_of(q), "schedule[1].start");
  q.schedule.back().start = 0.5;
  EXPECT_EQ(field_of(q), "(accepted)");
  q = p;
  q.outputs[0].c = Eigen::RowVectorXd::Ones(2);
  EXPECT_EQ(field_of(q), "bounds[0].c");
  q = p;
  q.steps = 0;
  EXPECT_EQ(field_of(q), "step");
}

// The long sums' rounding bounds (proofs_numeric/src/certified/generator_sum.hpp), each needed:
// two cases the bound is below the true value without it.
TEST(GeneratorSum, CancellationInADotProductIsBounded) {
  // v = (2^53, 1, −2^53), d = (1, 1, 1): vᵀd = 1 exactly, but double computes 2^53 + 1 = 2^53
  // (ties to even), then 0. Without the dot product's γ_n term the upper bound would be ~0.
  proofs::certified::GeneratorSet g;
  g.n = 3;
  g.h = 0.01;
  const double v[] = {0x1p53, 1.0, -0x1p53}, d[] = {1, 1, 1}, zero[] = {0, 0, 0};
  g.add(v, 0.0, zero, 0.0, 0.0);
  double naive = 0;
  for (int c = 0; c < 3; ++c) naive += v[c] * d[c];
  ASSERT_EQ(naive, 0.0);
  const auto s = proofs::certified::abs_sum(g, d, zero);
  EXPECT_GE(s.upper, 1.0);
  EXPECT_LE(s.lower, 1.0);
}

TEST(GeneratorSum, AnIntegrandThatChangesSignWithinTheStepIsBounded) {
  // u(τ) = cos(2πτ/h) over a step h: ∫u = 0 (v = 0), ∫|u| = 2h/π; u strays 1 from v/h. Taking
  // ∫|u| = |∫u| where the sign changes would give 0.
  proofs::certified::GeneratorSet g;
  g.n = 1;
  g.h = 0.01;
  const double v[] = {0.0}, d[] = {1.0}, zero[] = {0.0};
  g.add(v, 0.0, zero, 0.0, 1.0);
  const auto s = proofs::certified::abs_sum(g, d, zero);
  EXPECT_GE(s.upper, 2 * 0.01 / M_PI);
  // And where the integrand keeps its sign, no straying is added: u = 1 + cos/2 > 0.
  proofs::certified::GeneratorSet k = g;
  k.vm = {0.01};
  k.vn = {0.01};
  k.wm = {0.0};
  k.stray = {0.5};
  const auto t = proofs::certified::abs_sum(k, d, zero);
  EXPECT_GE(t.upper, 0.01);
  EXPECT_LT(t.upper, 0.01 * (1 + 1e-12));
}

TEST(StepIntegral, AnIntegrandThatMayChangeSignIsNotTakenAsItsIntegral) {
  // c(τ) = cos(2πτ/h): ∫c = 0, c ∈ [−1, 1], ∫|c| = 2h/π.
  arb_t integral, integrand, h;
  arb_init(integral), arb_init(integrand), arb_init(h);
  arb_set_d(h, 0.01);
  arb_zero(integral);
  arb_zero(integrand);
  mag_set_d(arb_radref(integrand), 1.0);
  EXPECT_GE(proofs::certified::abs_integral_upper(integral, integrand, h), 2 * 0.01 / M_PI);
  // c(τ) = 2 + cos: keeps its sign, ∫|c| = ∫c = 2h exactly as the integral's ball says.
  arb_set_d(integral, 0.02);
  arb_set_d(integrand, 2.0);
  EXPECT_EQ(proofs::certified::abs_integral_upper(integral, integrand, h), 0.02);
  arb_clear(integral), arb_clear(integrand), arb_clear(h);
}

// Tabuada 2007's bound with rounding accounted for (certified_zeno.hpp): A + BK = [[0, 1],
// [−1, −1]] has ‖·‖₂ the golden ratio φ, BK = [[0, 0], [1, −4]] has √17, so τ = ln(φ(1 + σ)/(φ +
// √17 σ))/(φ − √17) in closed form, here in long double (64-bit mantissa, 11 bits more than the
// certified computation needs to be held to). The certified value is below it, and within 1e-8.
TEST(CertifiedZeno, TabuadasTauIsBelowItsClosedFormAndClose) {
  Eigen::MatrixXd A(2, 2);
  A << 0, 1, -2, 3;
  const Eigen::VectorXd B = Eigen::Vector2d(0, 1);
  const auto c = proofs::certified_tabuada_tau(A, B, 1, -4, 0.05);
  ASSERT_TRUE(c.has_value());
  const long double phi = (1 + std::sqrt(5.0L)) / 2, r17 = std::sqrt(17.0L), s = 0.05L;
  const long double tau = std::log(phi * (1 + s) / (phi + r17 * s)) / (phi - r17);
  EXPECT_LE(static_cast<long double>(c->bound), tau);
  EXPECT_GT(static_cast<long double>(c->bound), tau * (1 - 1e-8L));
  // σ = 0 (trigger at once): no positive bound exists, none is claimed.
  EXPECT_FALSE(proofs::certified_tabuada_tau(A, B, 1, -4, 0.0).has_value());
}

// `verify` on the example: C1's verdict is certified (the bound proved for every run of the
// loop); off the theorem's loop (a sensor's noise) it is held on the run only.
TEST(CertifiedZeno, C1OnTabuadasLoopIsCertifiedAndOffItIsNot) {
  const auto c1 = [](const std::vector<std::string>& settings) {
    const core::Scenario s = io::load_scenario(
        std::string(PLATOON_SOURCE_DIR) + "/examples/benchmarks/tabuada2007.yaml", settings);
    for (const proofs::Verdict& v : proofs::verify_scenario(s).verdicts)
      if (v.claim == "C1") return v;
    return proofs::Verdict{};
  };
  const proofs::Verdict on = c1({});
  EXPECT_TRUE(on.pass);
  EXPECT_STREQ(proofs::verdict_kind(on), "certified");
  EXPECT_LT(on.bound, on.measured);
  const proofs::Verdict off = c1({"measurement.zeta_bar=0.001"});
  EXPECT_TRUE(off.pass);
  EXPECT_STREQ(proofs::verdict_kind(off), "held on runs");
}
