#pragma once
// Run fingerprint (OMNeT++ cFingerprint idea): a 64-bit hash over every dispatched event
// (tick, phase, vehicle) and the final state. Equal fingerprints ⇒ (almost surely) identical
// event sequences: a cheap determinism regression test.
#include <bit>
#include <cstdint>

#include "platoon/core/noise.hpp"

namespace platoon::rt {

class Fingerprint {
 public:
  void add(std::uint64_t v) noexcept { h_ = core::splitmix64(h_ ^ v); }
  void add_double(double d) noexcept { add(std::bit_cast<std::uint64_t>(d)); }
  std::uint64_t value() const noexcept { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

}  // namespace platoon::rt
