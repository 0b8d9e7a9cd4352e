#include "alloc_counter.hpp"

#include <cstdlib>
#include <new>

namespace platoon::bench {
AllocStats& alloc_stats() {
  static AllocStats s;
  return s;
}
}  // namespace platoon::bench

namespace {
// A size header in front of each block lets operator delete know how many bytes go.
constexpr std::size_t kHeader = alignof(std::max_align_t);
void* counted_alloc(std::size_t n) {
  auto& s = platoon::bench::alloc_stats();
  ++s.allocations;
  s.live_bytes += static_cast<std::int64_t>(n);
  if (s.live_bytes > s.peak_bytes) s.peak_bytes = s.live_bytes;
  auto* p = static_cast<unsigned char*>(std::malloc(n + kHeader));
  if (!p) throw std::bad_alloc();
  *reinterpret_cast<std::size_t*>(p) = n;
  return p + kHeader;
}
void counted_free(void* q) noexcept {
  if (!q) return;
  auto* p = static_cast<unsigned char*>(q) - kHeader;
  platoon::bench::alloc_stats().live_bytes -=
      static_cast<std::int64_t>(*reinterpret_cast<std::size_t*>(p));
  std::free(p);
}
}  // namespace

void* operator new(std::size_t n) {
  return counted_alloc(n);
}
void* operator new[](std::size_t n) {
  return counted_alloc(n);
}
void operator delete(void* p) noexcept {
  counted_free(p);
}
void operator delete[](void* p) noexcept {
  counted_free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  counted_free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  counted_free(p);
}
