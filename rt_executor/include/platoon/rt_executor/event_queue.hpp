#pragma once
// Future event set (ns-3 scheduler / OMNeT++ FES style).
//
// Key: (tick, phase, vehicle, seq), compared lexicographically. Ticks are integer nanoseconds
// so simultaneous events tie exactly; phase orders what happens at one instant
// (sample < packet < trigger < record, docs/model.md §9); vehicle orders triggers AV1 first; seq is
// a counter bumped on every insert, so equal (tick, phase, vehicle) run FIFO and every run is
// repeatable.
//
// Two implementations behind one interface:
//   IndexedHeapQueue  binary heap whose slots store their heap index:
//                     insert O(log n), pop O(log n), peek O(1), cancel O(log n) (true removal).
//   LazyHeapQueue     plain binary heap with lazy cancellation (ns-3 style): cancel O(1) marks
//                     the slot dead, pop skips dead entries; amortised O(log n) per event, but
//                     cancelled entries occupy memory until they reach the top.
// Both: memory O(capacity); after warm-up no heap allocation (vectors keep their capacity, and
// freed slots are reused through a free list). Handles carry a generation counter, so a stale
// handle (event already run or cancelled) is harmless to cancel.
#include <cassert>
#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "platoon/core/scenario.hpp"

namespace platoon::rt {

enum class Phase : std::uint8_t { sample = 0, packet = 1, trigger = 2, record = 3 };

struct EventKey {
  std::int64_t tick = 0;
  Phase phase = Phase::sample;
  std::uint32_t vehicle = 0;
  std::uint64_t seq = 0;
  friend constexpr bool operator<(const EventKey& a, const EventKey& b) noexcept {
    if (a.tick != b.tick) return a.tick < b.tick;
    if (a.phase != b.phase) return a.phase < b.phase;
    if (a.vehicle != b.vehicle) return a.vehicle < b.vehicle;
    return a.seq < b.seq;
  }
  friend constexpr bool operator==(const EventKey&, const EventKey&) = default;
};

struct Event {
  EventKey key;
  std::uint32_t kind = 0;     // interpreted by the executor
  std::uint32_t payload = 0;  // e.g. an index into a packet pool
};

// The key packed into two words so that a heap comparison is one branch-free 128-bit compare
// (cmp + sbb): hi = tick with its sign bit flipped (unsigned order = signed order), lo = phase
// (2 bits) | vehicle (20 bits) | seq (42 bits). Limits: vehicle < 2^20 (scenarios allow
// 100,000), seq < 2^42 ≈ 4.4·10^12 inserts per run.
// Validation (core/scenario.hpp) keeps every run inside these limits.
static_assert(core::kMaxVehicles + 1 < (1U << 20), "vehicle ids must fit the key's 20 bits");
static_assert(core::kMaxScheduledEvents <= (1ULL << 42), "insertions must fit the key's 42 bits");
struct PackedKey {
  std::uint64_t lo;
  std::uint64_t hi;
  static PackedKey of(const EventKey& k) noexcept {
    return {(static_cast<std::uint64_t>(k.phase) << 62) |
                (static_cast<std::uint64_t>(k.vehicle) << 42) | (k.seq & ((1ULL << 42) - 1)),
            static_cast<std::uint64_t>(k.tick) ^ (1ULL << 63)};
  }
  friend bool operator<(const PackedKey& a, const PackedKey& b) noexcept {
    // A branch on the ticks would be mispredicted about half the time inside the sift loops.
    __extension__ using u128 = unsigned __int128;
    return ((static_cast<u128>(a.hi) << 64) | a.lo) < ((static_cast<u128>(b.hi) << 64) | b.lo);
  }
};

struct EventHandle {
  std::uint32_t slot = UINT32_MAX;
  std::uint32_t generation = 0;
  bool valid() const noexcept { return slot != UINT32_MAX; }
};

class EventQueue {
 public:
  virtual ~EventQueue() = default;
  // Schedules an event; the queue assigns key.seq.
  virtual EventHandle insert(std::int64_t tick, Phase phase, std::uint32_t vehicle,
                             std::uint32_t kind, std::uint32_t payload) = 0;
  virtual bool empty() const noexcept = 0;
  virtual const Event& peek() = 0;  // precondition: !empty()
  virtual Event pop() = 0;          // precondition: !empty()
  // Removes a pending event; returns false when the handle is stale.
  virtual bool cancel(EventHandle h) = 0;
  virtual std::size_t size() const noexcept = 0;  // live events
  virtual void reserve(std::size_t n) = 0;
  virtual std::string_view name() const noexcept = 0;
};

// Deferred refill: pop() leaves a hole at the root and refills it at the next operation. When
// that is an insert (a discrete-event loop's usual pattern: the handler of the event just
// popped schedules its successor), the new event drops into the hole directly: one root-to-leaf
// pass instead of two partial ones, and no detour through the back of the array.
class IndexedHeapQueue final : public EventQueue {
 public:
  EventHandle insert(std::int64_t tick, Phase phase, std::uint32_t vehicle, std::uint32_t kind,
                     std::uint32_t payload) override;
  bool empty() const noexcept override { return size() == 0; }
  const Event& peek() override {
    if (hole_) fill_hole();
    return slots_[heap_.slot[0]].event;
  }
  Event pop() override;
  bool cancel(EventHandle h) override;
  std::size_t size() const noexcept override { return heap_.key.size() - (hole_ ? 1 : 0); }
  void reserve(std::size_t n) override;
  std::string_view name() const noexcept override { return "indexed-heap"; }

 private:
  struct Slot {
    Event event;
    std::uint32_t heap_pos = UINT32_MAX;  // UINT32_MAX: free
    std::uint32_t generation = 0;
  };
  // The heap stores (packed key, slot) pairs as two parallel arrays, so the comparisons of the
  // sift loops read only keys (four per cache line); sifting touches the slots only to record
  // the new position (one store per move).
  struct Node {
    PackedKey key;
    std::uint32_t slot;
  };
  struct Heap {
    std::vector<PackedKey> key;
    std::vector<std::uint32_t> slot;
    Node get(std::size_t i) const noexcept { return {key[i], slot[i]}; }
    std::size_t size() const noexcept { return key.size(); }
  };
  void place(std::size_t pos, const Node& n) noexcept {
    heap_.key[pos] = n.key;
    heap_.slot[pos] = n.slot;
    slots_[n.slot].heap_pos = static_cast<std::uint32_t>(pos);
  }
  void sift_up(std::size_t pos) noexcept;
  void sift_down(std::size_t pos) noexcept;
  void sift_into_root_hole(const Node& n) noexcept;
  void fill_hole() noexcept;
  void remove_at(std::size_t pos) noexcept;
  void release(std::uint32_t slot) noexcept;

  std::vector<Slot> slots_;
  Heap heap_;
  std::vector<std::uint32_t> free_;
  std::uint64_t seq_ = 0;
  bool hole_ = false;  // heap_[0] is a popped event whose place has not been refilled yet
};

class LazyHeapQueue final : public EventQueue {
 public:
  EventHandle insert(std::int64_t tick, Phase phase, std::uint32_t vehicle, std::uint32_t kind,
                     std::uint32_t payload) override;
  bool empty() const noexcept override { return live_ == 0; }
  const Event& peek() override;
  Event pop() override;
  bool cancel(EventHandle h) override;
  std::size_t size() const noexcept override { return live_; }
  void reserve(std::size_t n) override;
  std::string_view name() const noexcept override { return "lazy-heap"; }

 private:
  struct Entry {
    PackedKey key;
    Event event;
    std::uint32_t slot;
  };
  struct SlotState {
    std::uint32_t generation = 0;
    bool live = false;
  };
  void drop_dead_top();
  std::vector<Entry> heap_;  // std::push_heap / pop_heap with a greater-than comparator
  std::vector<SlotState> slots_;
  std::vector<std::uint32_t> free_;
  std::size_t live_ = 0;
  std::uint64_t seq_ = 0;
};

enum class QueueKind { indexed_heap, lazy_heap };
std::unique_ptr<EventQueue> make_queue(QueueKind k);

}  // namespace platoon::rt
