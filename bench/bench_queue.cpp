// Event-queue hold model: n pending events; each step pops the earliest and schedules one new
// event a random distance later (the classic future-event-set benchmark).
#include <benchmark/benchmark.h>

#include "platoon/rt_executor/event_queue.hpp"

using namespace platoon::rt;

namespace {

void BM_QueueHold(benchmark::State& state) {
  const auto kind = static_cast<QueueKind>(state.range(0));
  const auto n = static_cast<std::size_t>(state.range(1));
  auto q = make_queue(kind);
  q->reserve(n + 1);
  std::uint64_t x = 88172645463325252ULL;
  auto next = [&] {  // xorshift64: cheap, deterministic increments in [0, 2^20) ns
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    return static_cast<std::int64_t>(x >> 44);
  };
  for (std::size_t i = 0; i < n; ++i)
    q->insert(next(), Phase::trigger, static_cast<std::uint32_t>(i & 1023), 0, 0);
  for (auto _ : state) {
    const Event e = q->pop();
    q->insert(e.key.tick + next(), Phase::trigger, e.key.vehicle, 0, 0);
    benchmark::DoNotOptimize(e);
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::string(q->name()));
}
BENCHMARK(BM_QueueHold)
    ->ArgsProduct({{static_cast<int>(QueueKind::indexed_heap),
                    static_cast<int>(QueueKind::lazy_heap)},
                   {10, 1000, 100000}})
    ->ArgNames({"impl", "pending"});

}  // namespace
