// The event queue against the priority queues a user would pick instead (docs/benchmarks.md
// "Event queue against its rivals"), in one hold model: n pending events, one per "vehicle";
// each step pops the earliest and schedules that vehicle's next event a random distance later,
// and every 12th step also cancels a random vehicle's pending event and reschedules it. That
// is the executor's pattern under `self+guard` on `linear`: 26,724 guard triggers, each
// cancelling the pending rule trigger, in 318,684 events (8.4 %); `self` and `event` cancel
// nothing (cancel_every = 0).
//
// Every queue orders the same 128-bit packed key (rt::PackedKey), so the comparison measures
// the data structures, not the key compare. Rivals: std::priority_queue with lazy cancellation
// (a generation per vehicle; stale entries are skipped when they surface), and
// boost::heap::d_ary_heap (arity 4, mutable), pairing_heap and fibonacci_heap with true
// erase through their handles.
#include <benchmark/benchmark.h>

#include <boost/heap/d_ary_heap.hpp>
#include <boost/heap/fibonacci_heap.hpp>
#include <boost/heap/pairing_heap.hpp>
#include <cstdint>
#include <queue>
#include <vector>

#include "platoon/rt_executor/event_queue.hpp"

using namespace platoon::rt;

namespace {

// Deterministic increments in [0, 2^20) ns (xorshift64), the same stream for every queue.
struct Draw {
  std::uint64_t x = 88172645463325252ULL;
  std::uint64_t next() noexcept {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    return x;
  }
  std::int64_t gap() noexcept { return static_cast<std::int64_t>(next() >> 44); }
};

struct Entry {
  PackedKey key;
  std::uint32_t vehicle;
  std::uint32_t generation;  // std::priority_queue: stale when it differs from the vehicle's
};
struct Later {  // boost and std heaps are max-heaps: "less" means later
  bool operator()(const Entry& a, const Entry& b) const noexcept { return b.key < a.key; }
};

PackedKey key_of(std::int64_t tick, std::uint32_t vehicle, std::uint64_t seq) noexcept {
  return PackedKey::of({tick, Phase::trigger, vehicle, seq});
}
std::int64_t tick_of(const PackedKey& k) noexcept {
  return static_cast<std::int64_t>(k.hi ^ (1ULL << 63));
}

// The platoon queue behind its EventQueue interface, as the executor uses it.
struct Ours {
  explicit Ours(QueueKind kind) : q(make_queue(kind)) {}
  std::unique_ptr<EventQueue> q;
  std::vector<EventHandle> pending;
  void reserve(std::size_t n) {
    q->reserve(n + 1);
    pending.resize(n);
  }
  void schedule(std::uint32_t v, std::int64_t tick) {
    pending[v] = q->insert(tick, Phase::trigger, v, 0, 0);
  }
  std::pair<std::uint32_t, std::int64_t> pop_earliest() {
    const Event e = q->pop();
    return {e.key.vehicle, e.key.tick};
  }
  void cancel(std::uint32_t v) { q->cancel(pending[v]); }
  std::string label() const { return std::string(q->name()); }
};

struct StdLazy {
  std::priority_queue<Entry, std::vector<Entry>, Later> q;
  std::vector<std::uint32_t> generation;
  std::uint64_t seq = 0;
  void reserve(std::size_t n) {
    std::vector<Entry> storage;
    storage.reserve(2 * n + 16);
    q = std::priority_queue<Entry, std::vector<Entry>, Later>(Later{}, std::move(storage));
    generation.assign(n, 0);
  }
  void schedule(std::uint32_t v, std::int64_t tick) {
    q.push({key_of(tick, v, seq++), v, generation[v]});
  }
  std::pair<std::uint32_t, std::int64_t> pop_earliest() {
    for (;;) {
      const Entry e = q.top();
      q.pop();
      if (e.generation == generation[e.vehicle]) return {e.vehicle, tick_of(e.key)};
    }
  }
  void cancel(std::uint32_t v) { ++generation[v]; }
  std::string label() const { return "std::priority_queue (lazy cancel)"; }
};

template <class Heap>
struct Boost {
  Heap q;
  std::vector<typename Heap::handle_type> pending;
  std::uint64_t seq = 0;
  const char* name;
  explicit Boost(const char* n) : name(n) {}
  void reserve(std::size_t n) {
    if constexpr (requires { q.reserve(n); }) q.reserve(n + 1);
    pending.resize(n);
  }
  void schedule(std::uint32_t v, std::int64_t tick) {
    pending[v] = q.push({key_of(tick, v, seq++), v, 0});
  }
  std::pair<std::uint32_t, std::int64_t> pop_earliest() {
    const Entry e = q.top();
    q.pop();
    return {e.vehicle, tick_of(e.key)};
  }
  void cancel(std::uint32_t v) { q.erase(pending[v]); }
  std::string label() const { return name; }
};

using DAry = boost::heap::d_ary_heap<Entry, boost::heap::arity<4>, boost::heap::mutable_<true>,
                                     boost::heap::compare<Later>>;
using Pairing = boost::heap::pairing_heap<Entry, boost::heap::compare<Later>>;
using Fibonacci = boost::heap::fibonacci_heap<Entry, boost::heap::compare<Later>>;

// One hold step per iteration (plus a cancel and reschedule every `cancel_every`-th).
template <class Q>
void hold(benchmark::State& state, Q q) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto cancel_every = static_cast<std::uint64_t>(state.range(1));
  q.reserve(n);
  Draw d;
  for (std::uint32_t v = 0; v < n; ++v) q.schedule(v, d.gap());
  std::uint64_t step = 0;
  for (auto _ : state) {
    const auto [v, tick] = q.pop_earliest();
    q.schedule(v, tick + d.gap());
    if (cancel_every != 0 && ++step % cancel_every == 0) {
      // Another vehicle's pending event is replaced (a guard trigger cancels the rule's):
      // never the one just scheduled, so exactly n stay pending.
      auto w = static_cast<std::uint32_t>(d.next() % n);
      if (w == v) w = static_cast<std::uint32_t>((w + 1) % n);
      if (w != v) {
        q.cancel(w);
        q.schedule(w, tick + d.gap());
      }
    }
    benchmark::DoNotOptimize(tick);
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(q.label());
}

void BM_RivalOursIndexed(benchmark::State& s) {
  hold(s, Ours(QueueKind::indexed_heap));
}
void BM_RivalOursLazy(benchmark::State& s) {
  hold(s, Ours(QueueKind::lazy_heap));
}
void BM_RivalStdPriorityQueue(benchmark::State& s) {
  hold(s, StdLazy{});
}
void BM_RivalBoostDAry4(benchmark::State& s) {
  hold(s, Boost<DAry>("boost d_ary_heap<4>"));
}
void BM_RivalBoostPairing(benchmark::State& s) {
  hold(s, Boost<Pairing>("boost pairing_heap"));
}
void BM_RivalBoostFibonacci(benchmark::State& s) {
  hold(s, Boost<Fibonacci>("boost fibonacci_heap"));
}

#define PLATOON_RIVAL(fn) \
  BENCHMARK(fn)->ArgsProduct({{10, 1000, 100000}, {0, 12}})->ArgNames({"pending", "cancel_every"})
PLATOON_RIVAL(BM_RivalOursIndexed);
PLATOON_RIVAL(BM_RivalOursLazy);
PLATOON_RIVAL(BM_RivalStdPriorityQueue);
PLATOON_RIVAL(BM_RivalBoostDAry4);
PLATOON_RIVAL(BM_RivalBoostPairing);
PLATOON_RIVAL(BM_RivalBoostFibonacci);
#undef PLATOON_RIVAL

}  // namespace
