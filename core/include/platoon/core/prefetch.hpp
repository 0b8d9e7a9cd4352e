#pragma once
// Prefetching an object's cache lines ahead of its use. At 10,000 vehicles the per-vehicle data
// (21 MB) no longer fits the caches, and the executor visits the vehicles in order at every
// sample instant, so it asks for the next pair's lines while it integrates the current one
// (docs/benchmarks.md, "Speed"). A hint only: results cannot depend on it.
#include <cstddef>

namespace platoon::core {

template <class T>
inline void prefetch(const T& object) noexcept {
  const char* p = reinterpret_cast<const char*>(&object);
  for (std::size_t offset = 0; offset < sizeof(T); offset += 64) __builtin_prefetch(p + offset);
}

// The elements of a contiguous container (std::vector), from its data pointer: the caller must
// have the container object itself in cache, or reading the pointer misses.
template <class C>
inline void prefetch_array(const C& c) noexcept {
  const char* p = reinterpret_cast<const char*>(c.data());
  const std::size_t bytes = c.size() * sizeof(*c.data());
  for (std::size_t offset = 0; offset < bytes; offset += 64) __builtin_prefetch(p + offset);
}

}  // namespace platoon::core
