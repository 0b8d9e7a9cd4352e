#include <gtest/gtest.h>

#include <cmath>

#include "platoon/core/noise.hpp"

using namespace platoon::core;

// The generator is a pure function of its key: drawing anything else first cannot change it.
TEST(Noise, IndependentOfWhatWasDrawnBefore) {
  const double first = measurement_noise(1, 2, 1, 1000, 0.02);
  double sink = 0;
  for (int k = 0; k < 1000; ++k) sink += measurement_noise(1, 3, 0, k, 0.02);
  EXPECT_EQ(first, measurement_noise(1, 2, 1, 1000, 0.02));
  EXPECT_TRUE(std::isfinite(sink));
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
