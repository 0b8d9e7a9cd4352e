#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <memory>

#include "platoon/rt_executor/event_queue.hpp"

using namespace platoon::rt;

namespace {

struct Op {
  bool cancel;
  std::int64_t tick;
  std::uint8_t phase;
  std::uint32_t vehicle;
  std::size_t victim;  // index into the handles inserted so far
};

// Runs a random sequence of inserts and cancels on q, then pops everything: the pop order must
// equal a stable sort by key of the events that were not cancelled (seq is the insertion order,
// so a stable sort by (tick, phase, vehicle) is exactly the key order).
void check_against_sort(EventQueue& q, const std::vector<Op>& ops) {
  struct Ref {
    EventKey key;
    std::uint32_t payload;
    bool live;
  };
  std::vector<Ref> ref;
  std::vector<EventHandle> handles;
  for (const Op& op : ops) {
    if (op.cancel && !handles.empty()) {
      const std::size_t k = op.victim % handles.size();
      const bool was_live = ref[k].live;
      RC_ASSERT(q.cancel(handles[k]) == was_live);
      ref[k].live = false;
      RC_ASSERT(!q.cancel(handles[k]));  // a second cancel is harmless
    } else {
      const auto payload = static_cast<std::uint32_t>(ref.size());
      handles.push_back(
          q.insert(op.tick, static_cast<Phase>(op.phase % 4), op.vehicle, 0, payload));
      ref.push_back({EventKey{op.tick, static_cast<Phase>(op.phase % 4), op.vehicle, payload},
                     payload, true});
    }
  }
  std::vector<Ref> live;
  std::copy_if(ref.begin(), ref.end(), std::back_inserter(live),
               [](const Ref& r) { return r.live; });
  std::stable_sort(live.begin(), live.end(), [](const Ref& a, const Ref& b) {
    if (a.key.tick != b.key.tick) return a.key.tick < b.key.tick;
    if (a.key.phase != b.key.phase) return a.key.phase < b.key.phase;
    return a.key.vehicle < b.key.vehicle;
  });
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
  // Few distinct ticks/vehicles so that ties (the FIFO part of the key) are common.
  return rc::gen::container<std::vector<Op>>(rc::gen::build<Op>(
      rc::gen::set(&Op::cancel, rc::gen::weightedElement<bool>({{3, false}, {1, true}})),
      rc::gen::set(&Op::tick, rc::gen::inRange<std::int64_t>(0, 20)),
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
