#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <memory>

#include "platoon/rt_executor/event_queue.hpp"

using namespace platoon::rt;

namespace {

struct Op {
  enum Kind { insert, cancel, pop } kind;
  std::int64_t tick;
  std::uint8_t phase;
  std::uint32_t vehicle;
  std::size_t victim;  // index into the handles inserted so far
};

// Runs a random sequence of inserts, cancels and pops on q against a reference list, then pops
// everything. Every pop (and peek) must return the earliest live event of the reference, where
// "earliest" is a stable sort by (tick, phase, vehicle): seq is the insertion order, so that is
// exactly the key order. Interleaved pops exercise the indexed heap's deferred root refill
// (pop, then insert / cancel / peek / pop into the hole).
void check_against_sort(EventQueue& q, const std::vector<Op>& ops) {
  struct Ref {
    EventKey key;
    std::uint32_t payload;
    bool live;
  };
  std::vector<Ref> ref;
  std::vector<EventHandle> handles;
  const auto earlier = [](const Ref& a, const Ref& b) {
    if (a.key.tick != b.key.tick) return a.key.tick < b.key.tick;
    if (a.key.phase != b.key.phase) return a.key.phase < b.key.phase;
    if (a.key.vehicle != b.key.vehicle) return a.key.vehicle < b.key.vehicle;
    return a.payload < b.payload;  // insertion order
  };
  const auto earliest_live = [&]() -> Ref* {
    Ref* best = nullptr;
    for (Ref& r : ref)
      if (r.live && (best == nullptr || earlier(r, *best))) best = &r;
    return best;
  };
  std::size_t live_count = 0;
  for (const Op& op : ops) {
    if (op.kind == Op::cancel && !handles.empty()) {
      const std::size_t k = op.victim % handles.size();
      const bool was_live = ref[k].live;
      RC_ASSERT(q.cancel(handles[k]) == was_live);
      if (was_live) --live_count;
      ref[k].live = false;
      RC_ASSERT(!q.cancel(handles[k]));  // a second cancel is harmless
    } else if (op.kind == Op::pop && live_count > 0) {
      Ref* first = earliest_live();
      RC_ASSERT(q.pop().payload == first->payload);
      first->live = false;
      --live_count;
      RC_ASSERT(!q.cancel(handles[first->payload]));  // an event already run cannot be cancelled
    } else {
      const auto payload = static_cast<std::uint32_t>(ref.size());
      handles.push_back(
          q.insert(op.tick, static_cast<Phase>(op.phase % 4), op.vehicle, 0, payload));
      ref.push_back({EventKey{op.tick, static_cast<Phase>(op.phase % 4), op.vehicle, payload},
                     payload, true});
      ++live_count;
    }
    RC_ASSERT(q.size() == live_count);
    RC_ASSERT(q.empty() == (live_count == 0));
  }
  std::vector<Ref> live;
  std::copy_if(ref.begin(), ref.end(), std::back_inserter(live),
               [](const Ref& r) { return r.live; });
  std::sort(live.begin(), live.end(), earlier);
  RC_ASSERT(q.size() == live.size());
  for (const Ref& r : live) {
    RC_ASSERT(!q.empty());
    RC_ASSERT(q.peek().payload == r.payload);
    const Event e = q.pop();
    RC_ASSERT(e.payload == r.payload);
  }
  RC_ASSERT(q.empty());
}

rc::Gen<std::vector<Op>> ops_gen() {
  // Few distinct ticks/vehicles so that ties (the FIFO part of the key) are common; negative
  // ticks check the signed order of the packed key.
  return rc::gen::container<std::vector<Op>>(rc::gen::build<Op>(
      rc::gen::set(&Op::kind, rc::gen::weightedElement<Op::Kind>(
                                  {{4, Op::insert}, {1, Op::cancel}, {2, Op::pop}})),
      rc::gen::set(&Op::tick, rc::gen::inRange<std::int64_t>(-5, 20)),
      rc::gen::set(&Op::phase, rc::gen::inRange<std::uint8_t>(0, 4)),
      rc::gen::set(&Op::vehicle, rc::gen::inRange<std::uint32_t>(0, 4)),
      rc::gen::set(&Op::victim, rc::gen::inRange<std::size_t>(0, 1000))));
}

}  // namespace

RC_GTEST_PROP(EventQueueProperty, IndexedHeapPopsInStableKeyOrder, ()) {
  IndexedHeapQueue q;
  check_against_sort(q, *ops_gen());
}

RC_GTEST_PROP(EventQueueProperty, LazyHeapPopsInStableKeyOrder, ()) {
  LazyHeapQueue q;
  check_against_sort(q, *ops_gen());
}

// Interleaving pops with inserts (the hold model) keeps order too: after popping key k, every
// later pop is ≥ k when inserts are never earlier than the last pop.
TEST(EventQueue, HoldModelNeverGoesBack) {
  for (QueueKind kind : {QueueKind::indexed_heap, QueueKind::lazy_heap}) {
    auto q = make_queue(kind);
    std::uint64_t x = 12345;
    for (int i = 0; i < 1000; ++i)
      q->insert(static_cast<std::int64_t>(i * 7 % 1000), Phase::trigger, 0, 0, 0);
    EventKey last{};
    for (int i = 0; i < 100000; ++i) {
      const Event e = q->pop();
      ASSERT_FALSE(e.key < last) << q->name();
      last = e.key;
      x = x * 6364136223846793005ULL + 1442695040888963407ULL;
      q->insert(e.key.tick + static_cast<std::int64_t>(x >> 54), Phase::trigger, 0, 0, 0);
    }
    EXPECT_EQ(q->size(), 1000u);
  }
}
