#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "platoon/core/noise.hpp"

using namespace platoon::core;

// The generator is a pure function of its key: it is usable in a constant expression, which
// cannot read any state another draw could have changed (a stateful stream would not compile).
static_assert(measurement_noise(1, 2, 1, 1000, 0.02) >= -0.02 &&
              measurement_noise(1, 2, 1, 1000, 0.02) <= 0.02);

// Each key component selects its own draw: a generator that ignored one (say the axis, giving
// x and y the same noise) would repeat values. 4 seeds × 10 vehicles × 2 axes × 500 samples give
// 40,000 distinct draws (53-bit values: a chance collision has probability ~1e-7).
TEST(Noise, EveryKeyComponentSelectsItsOwnDraw) {
  std::set<double> seen;
  std::size_t n = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed)
    for (int vehicle = 1; vehicle <= 10; ++vehicle)
      for (int axis = 0; axis < 2; ++axis)
        for (std::int64_t k = 0; k < 500; ++k, ++n)
          seen.insert(measurement_noise(seed, vehicle, axis, k, 1.0));
  EXPECT_EQ(seen.size(), n);
}

// Uniform on [−ζ̄, ζ̄]: every draw inside, mean ≈ 0, variance ≈ ζ̄²/3.
TEST(Noise, UniformOnTheInterval) {
  const double zb = 0.02;
  double sum = 0, sq = 0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double z = measurement_noise(7, 1, 0, k, zb);
    ASSERT_LE(std::fabs(z), zb);
    sum += z;
    sq += z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 5 * zb / std::sqrt(3.0 * n));
  EXPECT_NEAR(sq / n, zb * zb / 3.0, 0.02 * zb * zb / 3.0);
}

// Different keys (vehicle, axis, seed) give different streams.
TEST(Noise, KeysSeparateStreams) {
  EXPECT_NE(measurement_noise(1, 1, 0, 5, 1.0), measurement_noise(1, 2, 0, 5, 1.0));
  EXPECT_NE(measurement_noise(1, 1, 0, 5, 1.0), measurement_noise(1, 1, 1, 5, 1.0));
  EXPECT_NE(measurement_noise(1, 1, 0, 5, 1.0), measurement_noise(2, 1, 0, 5, 1.0));
  EXPECT_EQ(measurement_noise(1, 1, 0, 5, 0.0), 0.0);
}
