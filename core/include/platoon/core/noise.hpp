#pragma once
// Counter-based random numbers (docs/model.md §4, §5): every draw is a pure function of what it
// describes (seed, vehicle, axis, sample index; or seed, link, packet sequence), so the noise
// never depends on event order, thread count or which other draws happened.
#include <cstddef>
#include <cstdint>

namespace platoon::core {

// SplitMix64 finaliser (Steele, Lea, Flood 2014): a bijective 64-bit mixer.
constexpr std::uint64_t splitmix64(std::uint64_t x) noexcept {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Stream tags keep the measurement, channel and topology generators independent.
enum class Stream : std::uint64_t {
  measurement = 1,
  channel = 2,
  topology = 3,
  initial = 4,
  spikes = 5,
  sweep = 6  // a sweep's per-case seeds and draws (sweep/case.hpp)
};

// counter_hash in two parts: the rounds of (seed, stream, a, b), which a caller drawing for many
// c keeps (the executor, one per vehicle and axis: six of eight serial multiplications per
// draw), and the last round, for c.
constexpr std::uint64_t counter_prefix(std::uint64_t seed, Stream stream, std::uint64_t a,
                                       std::uint64_t b) noexcept {
  std::uint64_t h = splitmix64(seed ^ (static_cast<std::uint64_t>(stream) << 56));
  h = splitmix64(h ^ a);
  return splitmix64(h ^ (b + 0x632be59bd9b4e019ULL));
}
constexpr std::uint64_t counter_final(std::uint64_t prefix, std::uint64_t c) noexcept {
  return splitmix64(prefix ^ (c + 0x8cb92ba72f3d8dd7ULL));
}

constexpr std::uint64_t counter_hash(std::uint64_t seed, Stream stream, std::uint64_t a,
                                     std::uint64_t b, std::uint64_t c) noexcept {
  return counter_final(counter_prefix(seed, stream, a, b), c);
}

// Uniform in [0, 1) with 53 random bits.
constexpr double unit_uniform(std::uint64_t h) noexcept {
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

// ζ uniform in [−ζ̄, ζ̄] for (vehicle, axis, sample k): docs/model.md §4. The prefix form
// takes measurement_prefix(seed, vehicle, axis), the same draw.
constexpr std::uint64_t measurement_prefix(std::uint64_t seed, int vehicle, int axis) noexcept {
  return counter_prefix(seed, Stream::measurement, static_cast<std::uint64_t>(vehicle),
                        static_cast<std::uint64_t>(axis));
}
constexpr double measurement_noise(std::uint64_t prefix, std::int64_t k, double zeta_bar) noexcept {
  const double u = unit_uniform(counter_final(prefix, static_cast<std::uint64_t>(k)));
  return zeta_bar * (2.0 * u - 1.0);
}
constexpr double measurement_noise(std::uint64_t seed, int vehicle, int axis, std::int64_t k,
                                   double zeta_bar) noexcept {
  return measurement_noise(measurement_prefix(seed, vehicle, axis), k, zeta_bar);
}

// A sensor spike for (vehicle, axis, sample k): ±magnitude with the given probability, else 0
// (docs/model.md §4). `fault` tells two spike windows of one vehicle apart.
constexpr double sensor_spike(std::uint64_t seed, int vehicle, int axis, std::int64_t k,
                              std::size_t fault, double probability, double magnitude) noexcept {
  const std::uint64_t h =
      counter_hash(seed, Stream::spikes,
                   static_cast<std::uint64_t>(vehicle) | (static_cast<std::uint64_t>(fault) << 32),
                   static_cast<std::uint64_t>(axis), static_cast<std::uint64_t>(k));
  if (!(unit_uniform(h) < probability)) return 0.0;
  return (splitmix64(h) & 1) ? magnitude : -magnitude;
}

}  // namespace platoon::core
