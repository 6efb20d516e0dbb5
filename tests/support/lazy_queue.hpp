#pragma once
// std::priority_queue with lazy deletion, the textbook alternative to an indexed heap: decrease-key
// and remove push nothing into the heap's middle; they leave stale entries that pop() skips. An
// entry is live iff its id is still queued and its key is the id's current key. Not a library
// queue: the reference point of the queue tests and benchmarks (tests/planners/queue_test.cpp,
// bench/queue_bench.cpp, which includes it from here), usable in the A* core (the interface of
// IndexedHeap). The heap grows with every update, not with the number of queued ids.
#include <cassert>
#include <cstdint>
#include <functional>
#include <queue>
#include <vector>

#include "urabench/planners/search/indexed_heap.hpp"

namespace urabench::testing {

using planners::search::kNotQueued;
using planners::search::PositionArray;

inline constexpr std::int32_t kLazyQueued = 0;  // slot value of a queued id

template <class Key, class Less = std::less<Key>>
class LazyQueue {
 public:
  struct Entry {
    Key key;
    std::uint32_t id;
  };

  explicit LazyQueue(PositionArray* positions = nullptr) { bind(positions); }
  // The current keys live beside the caller's slots, one per id.
  void bind(PositionArray* positions) {
    pos_ = positions;
    if (pos_ != nullptr && current_.size() < pos_->size()) current_.resize(pos_->size());
  }

  bool empty() const noexcept { return live_ == 0; }
  std::size_t size() const noexcept { return live_; }
  bool contains(std::uint32_t id) const noexcept { return (*pos_)[id] >= 0; }
  const Key& key_of(std::uint32_t id) const noexcept { return current_[id]; }
  std::size_t capacity_bytes() const noexcept {
    return heap_.capacity() * sizeof(Entry) + current_.capacity() * sizeof(Key);
  }

  const Key& top_key() {
    drop_stale();
    return heap_.top().key;
  }

  void push(std::uint32_t id, const Key& key) {
    assert((*pos_)[id] < 0);
    (*pos_)[id] = kLazyQueued;
    ++live_;
    current_[id] = key;
    heap_.push({key, id});
  }
  void push_or_update(std::uint32_t id, const Key& key) {
    if ((*pos_)[id] < 0) {
      push(id, key);
      return;
    }
    current_[id] = key;
    heap_.push({key, id});
  }

  std::uint32_t pop() {
    drop_stale();
    const std::uint32_t id = heap_.top().id;
    heap_.pop();
    (*pos_)[id] = kNotQueued;
    --live_;
    return id;
  }

  void remove(std::uint32_t id) {
    if ((*pos_)[id] < 0) return;
    (*pos_)[id] = kNotQueued;
    --live_;
  }

  void clear() noexcept {
    while (!heap_.empty()) {
      (*pos_)[heap_.top().id] = kNotQueued;
      heap_.pop();
    }
    live_ = 0;
  }

 private:
  struct Greater {
    bool operator()(const Entry& a, const Entry& b) const { return Less{}(b.key, a.key); }
  };
  // Exposes the container's capacity (std::priority_queue keeps it as the protected member c).
  struct Heap : std::priority_queue<Entry, std::vector<Entry>, Greater> {
    std::size_t capacity() const noexcept { return this->c.capacity(); }
  };

  bool same(const Key& a, const Key& b) const { return !Less{}(a, b) && !Less{}(b, a); }
  void drop_stale() {
    assert(live_ > 0);
    while ((*pos_)[heap_.top().id] < 0 || !same(heap_.top().key, current_[heap_.top().id])) heap_.pop();
  }

  PositionArray* pos_ = nullptr;
  std::vector<Key> current_;
  Heap heap_;
  std::size_t live_ = 0;
};

}  // namespace urabench::testing
