// The lane maths of core/simd.hpp: errors in ulps against long double on the ranges the
// right-hand side uses and beyond, the libm fallback outside [−708, 708], and lane/scalar
// agreement bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "platoon/core/simd.hpp"

using namespace platoon::core;

namespace {

// |got − exact| in units of the last place of the double nearest exact.
double ulps(double got, long double exact) {
  const double e = static_cast<double>(exact);
  if (e == 0.0) return got == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
  const double ulp =
      std::nextafter(std::fabs(e), std::numeric_limits<double>::infinity()) - std::fabs(e);
  return static_cast<double>(std::fabs(static_cast<long double>(got) - exact) / ulp);
}

template <class F, class G>
double worst_ulps(F f, G exact, double lo, double hi, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = u(rng);
    worst = std::fmax(worst, ulps(f(x), exact(x)));
  }
  return worst;
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(Simd, ExpIsWithinOneUlp) {
  auto f = [](double x) { return simd::exp(x); };
  auto e = [](double x) { return std::exp(static_cast<long double>(x)); };
  // The RBF arguments −d₀² ∈ (−676, 0] and 2Δd₀ − Δ² ∈ (−700, 700), then small ones.
  EXPECT_LE(worst_ulps(f, e, -708.0, 708.0, 200000, 1), 1.0);
  EXPECT_LE(worst_ulps(f, e, -1.0, 1.0, 200000, 2), 1.0);
  EXPECT_LE(worst_ulps(f, e, -1e-3, 1e-3, 100000, 3), 1.0);
  EXPECT_EQ(simd::exp(0.0), 1.0);
}

TEST(Simd, Expm1IsWithinOneAndAHalfUlps) {
  auto f = [](double x) { return simd::expm1(x); };
  auto e = [](double x) { return std::expm1(static_cast<long double>(x)); };
  EXPECT_LE(worst_ulps(f, e, -80.0, 0.0, 200000, 4), 1.5);  // tanh's arguments −2|y|
  EXPECT_LE(worst_ulps(f, e, -0.7, 0.7, 200000, 5), 1.5);
  EXPECT_LE(worst_ulps(f, e, -1e-6, 1e-6, 100000, 6), 1.5);
  EXPECT_LE(worst_ulps(f, e, 0.0, 708.0, 100000, 7), 1.5);
  EXPECT_TRUE(same_bits(simd::expm1(0.0), 0.0));
}

TEST(Simd, TanhIsWithinTwoAndAHalfUlps) {
  auto f = [](double x) { return simd::tanh(x); };
  auto e = [](double x) { return std::tanh(static_cast<long double>(x)); };
  EXPECT_LE(worst_ulps(f, e, -25.0, 25.0, 200000, 8), 2.5);
  EXPECT_LE(worst_ulps(f, e, -1.0, 1.0, 200000, 9), 2.5);  // z₂/ε in a run
  EXPECT_LE(worst_ulps(f, e, -1e-4, 1e-4, 100000, 10), 2.5);
  EXPECT_LE(worst_ulps(f, e, -1e-300, 1e-300, 1000, 11), 2.5);
  EXPECT_EQ(simd::tanh(50.0), 1.0);
  EXPECT_EQ(simd::tanh(-1e300), -1.0);
  EXPECT_TRUE(std::signbit(simd::tanh(-0.0)));
}

TEST(Simd, OutsideTheTableRangeLibmAnswers) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(simd::exp(-745.5), 0.0);
  EXPECT_EQ(simd::exp(-740.0), std::exp(-740.0));  // subnormal
  EXPECT_EQ(simd::exp(710.0), inf);
  EXPECT_EQ(simd::exp(-inf), 0.0);
  EXPECT_EQ(simd::expm1(-800.0), -1.0);
  EXPECT_TRUE(std::isnan(simd::exp(NAN)));
  EXPECT_TRUE(std::isnan(simd::expm1(NAN)));
  EXPECT_TRUE(std::isnan(simd::tanh(NAN)));
  // One lane out of range does not change the other lane's value.
  const simd::Lanes mixed = simd::exp(simd::Lanes{0.5, 800.0});
  EXPECT_TRUE(same_bits(mixed[0], std::exp(0.5)));
  EXPECT_EQ(mixed[1], inf);
}

TEST(Simd, EachLaneEqualsTheScalarFunction) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-30.0, 30.0);
  for (int i = 0; i < 10000; ++i) {
    const double a = u(rng), b = u(rng) * 1e-3;
    const simd::Lanes e = simd::exp(simd::Lanes{a, b}), m = simd::expm1(simd::Lanes{a, b}),
                      t = simd::tanh(simd::Lanes{a, b});
    ASSERT_TRUE(same_bits(e[0], simd::exp(a)) && same_bits(e[1], simd::exp(b))) << a << " " << b;
    ASSERT_TRUE(same_bits(m[0], simd::expm1(a)) && same_bits(m[1], simd::expm1(b)));
    ASSERT_TRUE(same_bits(t[0], simd::tanh(a)) && same_bits(t[1], simd::tanh(b)));
  }
}

// exp2 (four lanes at once, the RBF's two exponentials) gives exp's bits on each pair, and falls
// back to exp (libm outside the table's range) when either pair is out of range.
TEST(Simd, Exp2EqualsTwoExpCalls) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(-700.0, 700.0), small(-30.0, 30.0);
  for (int i = 0; i < 10000; ++i) {
    const simd::Lanes a{small(rng), u(rng)}, b{u(rng) * 1e-3, small(rng)};
    simd::Lanes ea, eb;
    simd::exp2(a, b, ea, eb);
    const simd::Lanes wa = simd::exp(a), wb = simd::exp(b);
    for (int l = 0; l < 2; ++l)
      ASSERT_TRUE(same_bits(ea[l], wa[l]) && same_bits(eb[l], wb[l])) << a[l] << " " << b[l];
  }
  simd::Lanes ea, eb;
  simd::exp2(simd::Lanes{1.0, 800.0}, simd::Lanes{-2.0, 0.5}, ea, eb);
  EXPECT_TRUE(same_bits(ea[0], simd::exp(1.0)));
  EXPECT_EQ(ea[1], std::exp(800.0));
  EXPECT_TRUE(same_bits(eb[0], simd::exp(-2.0)) && same_bits(eb[1], simd::exp(0.5)));
}

}  // namespace
