#pragma once
// A counting global allocator for the benchmark binary: how many heap allocations happen in a
// stretch of code, and the peak bytes live (memory per vehicle). Not thread-safe by design:
// the benchmarks are single-threaded.
#include <cstddef>
#include <cstdint>

namespace platoon::bench {
struct AllocStats {
  std::uint64_t allocations = 0;
  std::int64_t live_bytes = 0, peak_bytes = 0;
};
AllocStats& alloc_stats();
inline void reset_peak() {
  alloc_stats().peak_bytes = alloc_stats().live_bytes;
}
}  // namespace platoon::bench
