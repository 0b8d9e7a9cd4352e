#include "platoon/rt_executor/event_queue.hpp"

#include <algorithm>

namespace platoon::rt {

// ---------------------------------------------------------------- IndexedHeapQueue
EventHandle IndexedHeapQueue::insert(std::int64_t tick, Phase phase, std::uint32_t vehicle,
                                     std::uint32_t kind, std::uint32_t payload) {
  std::uint32_t s;
  if (!free_.empty()) {
    s = free_.back();
    free_.pop_back();
  } else {
    s = static_cast<std::uint32_t>(slots_.size());
    slots_.emplace_back();
  }
  slots_[s].event = Event{EventKey{tick, phase, vehicle, seq_++}, kind, payload};
  const Node node{PackedKey::of(slots_[s].event.key), s};
  if (hole_) {
    hole_ = false;
    sift_into_root_hole(node);
  } else {
    heap_.key.push_back(node.key);
    heap_.slot.push_back(node.slot);
    sift_up(heap_.size() - 1);
  }
  return {s, slots_[s].generation};
}

void IndexedHeapQueue::sift_up(std::size_t pos) noexcept {
  const Node s = heap_.get(pos);
  while (pos > 0) {
    const std::size_t parent = (pos - 1) / 2;
    if (!(s.key < heap_.key[parent])) break;
    place(pos, heap_.get(parent));
    pos = parent;
  }
  place(pos, s);
}

void IndexedHeapQueue::sift_down(std::size_t pos) noexcept {
  const std::size_t n = heap_.size();
  const Node s = heap_.get(pos);
  for (;;) {
    std::size_t child = 2 * pos + 1;
    if (child >= n) break;
    if (child + 1 < n && heap_.key[child + 1] < heap_.key[child]) ++child;
    if (!(heap_.key[child] < s.key)) break;
    place(pos, heap_.get(child));
    pos = child;
  }
  place(pos, s);
}

// Bottom-up deletion (Wegener): walk the hole from the root to a leaf along the smaller
// children, then sift n up from there. About log2(n) comparisons instead of 2·log2(n), and no
// unpredictable early exit.
//
// The walk is latency-bound: each level's loads wait for the previous level's comparison. So it
// goes two levels per iteration: the comparison of the two children and those of both pairs of
// grandchildren are independent and run in parallel, and two branch-free selections pick the
// path. The result is exactly that of the one-level walk.
void IndexedHeapQueue::sift_into_root_hole(const Node& n) noexcept {
  const std::size_t size = heap_.size();
  std::size_t pos = 0;
  for (;;) {
    const std::size_t c = 2 * pos + 1;  // children c, c + 1
    const std::size_t g = 2 * c + 1;    // grandchildren g, g + 1 (of c) and g + 2, g + 3 (of c + 1)
    if (g + 3 < size) {
      const auto right = static_cast<std::size_t>(heap_.key[c + 1] < heap_.key[c]);
      const auto left_pair = static_cast<std::size_t>(heap_.key[g + 1] < heap_.key[g]);
      const auto right_pair = static_cast<std::size_t>(heap_.key[g + 3] < heap_.key[g + 2]);
      const std::size_t child = c + right;
      // right ? right_pair : left_pair, without a branch
      const std::size_t pair = left_pair ^ ((left_pair ^ right_pair) & (0 - right));
      const std::size_t grandchild = g + 2 * right + pair;
      place(pos, heap_.get(child));
      place(child, heap_.get(grandchild));
      pos = grandchild;
    } else if (c + 1 < size) {
      const std::size_t child = c + static_cast<std::size_t>(heap_.key[c + 1] < heap_.key[c]);
      place(pos, heap_.get(child));
      pos = child;
    } else {
      if (c < size) {  // a lone left child
        place(pos, heap_.get(c));
        pos = c;
      }
      break;
    }
  }
  heap_.key[pos] = n.key;
  heap_.slot[pos] = n.slot;
  sift_up(pos);
}

void IndexedHeapQueue::fill_hole() noexcept {
  hole_ = false;
  const Node last = heap_.get(heap_.size() - 1);
  heap_.key.pop_back();
  heap_.slot.pop_back();
  sift_into_root_hole(last);  // pop() leaves a hole only when another event remains
}

void IndexedHeapQueue::release(std::uint32_t slot) noexcept {
  slots_[slot].heap_pos = UINT32_MAX;
  ++slots_[slot].generation;
  free_.push_back(slot);
}

void IndexedHeapQueue::remove_at(std::size_t pos) noexcept {
  const std::uint32_t victim = heap_.slot[pos];
  const Node last = heap_.get(heap_.size() - 1);
  heap_.key.pop_back();
  heap_.slot.pop_back();
  if (pos < heap_.size()) {
    place(pos, last);
    // The moved element may need to go either way.
    if (pos > 0 && last.key < heap_.key[(pos - 1) / 2])
      sift_up(pos);
    else
      sift_down(pos);
  }
  release(victim);
}

Event IndexedHeapQueue::pop() {
  if (hole_) fill_hole();
  assert(heap_.size() > 0);
  const std::uint32_t victim = heap_.slot[0];
  const Event e = slots_[victim].event;
  if (heap_.size() == 1) {
    heap_.key.pop_back();
    heap_.slot.pop_back();
  } else {
    hole_ = true;  // refilled by the next insert (or by the next pop, peek or cancel)
  }
  release(victim);
  return e;
}

bool IndexedHeapQueue::cancel(EventHandle h) {
  if (!h.valid() || h.slot >= slots_.size()) return false;
  Slot& s = slots_[h.slot];
  if (s.generation != h.generation || s.heap_pos == UINT32_MAX) return false;
  if (hole_) fill_hole();  // moves s.heap_pos
  remove_at(s.heap_pos);
  return true;
}

void IndexedHeapQueue::reserve(std::size_t n) {
  slots_.reserve(n);
  heap_.key.reserve(n);
  heap_.slot.reserve(n);
  free_.reserve(n);
}

// ---------------------------------------------------------------- LazyHeapQueue
namespace {
struct Later {
  template <class E>
  bool operator()(const E& a, const E& b) const noexcept {
    return b.event.key < a.event.key;
  }
};
}  // namespace

EventHandle LazyHeapQueue::insert(std::int64_t tick, Phase phase, std::uint32_t vehicle,
                                  std::uint32_t kind, std::uint32_t payload) {
  std::uint32_t s;
  if (!free_.empty()) {
    s = free_.back();
    free_.pop_back();
  } else {
    s = static_cast<std::uint32_t>(slots_.size());
    slots_.emplace_back();
  }
  slots_[s].live = true;
  const EventKey key{tick, phase, vehicle, seq_++};
  heap_.push_back({PackedKey::of(key), Event{key, kind, payload}, s});
  std::push_heap(heap_.begin(), heap_.end(), Later{});
  ++live_;
  return {s, slots_[s].generation};
}

void LazyHeapQueue::drop_dead_top() {
  while (!heap_.empty() && !slots_[heap_.front().slot].live) {
    const std::uint32_t s = heap_.front().slot;
    std::pop_heap(heap_.begin(), heap_.end(), Later{});
    heap_.pop_back();
    ++slots_[s].generation;  // the slot can be reused only once its entry has left the heap
    free_.push_back(s);
  }
}

const Event& LazyHeapQueue::peek() {
  drop_dead_top();
  return heap_.front().event;
}

Event LazyHeapQueue::pop() {
  drop_dead_top();
  assert(!heap_.empty());
  const Entry top = heap_.front();
  std::pop_heap(heap_.begin(), heap_.end(), Later{});
  heap_.pop_back();
  slots_[top.slot].live = false;
  ++slots_[top.slot].generation;
  free_.push_back(top.slot);
  --live_;
  return top.event;
}

bool LazyHeapQueue::cancel(EventHandle h) {
  if (!h.valid() || h.slot >= slots_.size()) return false;
  SlotState& s = slots_[h.slot];
  if (s.generation != h.generation || !s.live) return false;
  s.live = false;  // the entry stays in the heap until it surfaces (then the generation moves)
  --live_;
  return true;
}

void LazyHeapQueue::reserve(std::size_t n) {
  heap_.reserve(n);
  slots_.reserve(n);
  free_.reserve(n);
}

std::unique_ptr<EventQueue> make_queue(QueueKind k) {
  if (k == QueueKind::lazy_heap) return std::make_unique<LazyHeapQueue>();
  return std::make_unique<IndexedHeapQueue>();
}

}  // namespace platoon::rt
