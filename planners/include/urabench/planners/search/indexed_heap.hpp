#pragma once
// A d-ary (binary by default) min-heap of cell ids with a position index, so that a queued id can have its key
// changed (either way) or be removed in O(log n). The position array is owned by the caller's
// workspace, sized to the grid, and needs no clearing between searches: an id's slot is written
// on push and read only while the id is queued.
//
// Pop order: the smallest key first; among equal keys the heap's layout decides. For a key that
// names its id (TotalFKey, KeyCarriesId) no two keys are equal, so every correct heap pops the same
// sequence, and pop() may defer restoring the root: it leaves the root empty (a hole) for the next
// push(), which fills it with one sift-down instead of the pop's descent plus the push's sift-up
// (a best-first search pops a state and then inserts its successors). Every other operation fills
// the hole first, and top() reads the minimum without filling it. For other keys pop() restores the
// root at once, so the order among equal keys stays the one the layout gives (the A* family's
// counters depend on it). Callers see one pop(); docs/benchmarks.md has the measurements.
#include <cassert>
#include <concepts>
#include <cstdint>
#include <functional>
#include <type_traits>
#include <utility>
#include <vector>

#include "urabench/planners/search/zero_page_allocator.hpp"

namespace urabench::planners::search {

inline constexpr std::int32_t kNotQueued = -1;

// The queues' position index: one slot per cell, in zero-page storage so that a workspace sized to
// a large grid costs nothing until cells are touched (slots are written before they are read).
using PositionArray = std::vector<std::int32_t, ZeroPageAllocator<std::int32_t>>;

// A key that names its id (TotalFKey) is stored as the heap entry itself, with no id beside it.
template <class Key>
concept KeyCarriesId = requires(const Key& k) {
  { k.id() } -> std::same_as<std::uint32_t>;
};

template <class Key>
struct KeyIdEntry {
  Key key;
  std::uint32_t id;
};

template <class Key, class Less = std::less<Key>, unsigned Arity = 2>
class IndexedHeap {
  static_assert(Arity >= 2);

 public:
  using Entry = std::conditional_t<KeyCarriesId<Key>, Key, KeyIdEntry<Key>>;

  // positions: one slot per id, shared with the caller; kNotQueued means "not in this heap".
  explicit IndexedHeap(PositionArray* positions = nullptr) : pos_(positions) {}
  void bind(PositionArray* positions) { pos_ = positions; }

  // Whether pop() leaves a hole (see the header comment).
  static constexpr bool kDefersRootRepair = KeyCarriesId<Key>;

  bool empty() const noexcept { return heap_.size() == hole_; }
  std::size_t size() const noexcept { return heap_.size() - hole_; }
  // The entry pop() returns next. With a hole it is the smallest child of the empty root, the
  // entry that filling the hole would put there.
  const Entry& top() const {
    assert(!empty());
    return hole_ ? heap_[min_child(1, heap_.size())] : heap_.front();
  }
  const Key& top_key() const { return key_in(top()); }
  std::uint32_t top_id() const { return id_in(top()); }
  bool contains(std::uint32_t id) const noexcept { return (*pos_)[id] >= 0; }
  const Key& key_of(std::uint32_t id) const noexcept { return key_in(heap_[static_cast<std::size_t>((*pos_)[id])]); }
  std::size_t capacity_bytes() const noexcept { return heap_.capacity() * sizeof(Entry); }
  void reserve(std::size_t n) { heap_.reserve(n); }
  const std::vector<Entry>& entries() const noexcept {
    assert(!hole_);
    return heap_;
  }

  void push(std::uint32_t id, const Key& key) {
    assert((*pos_)[id] < 0);
    if (hole_) {  // one sift-down from the root instead of a leaf-to-root fill plus a sift-up
      hole_ = false;
      heap_.front() = make_entry(id, key);
      sift_down(0);
      return;
    }
    heap_.push_back(make_entry(id, key));
    sift_up(heap_.size() - 1);
  }

  // Appends id without restoring heap order, for a batch of insertions that a rebuild() follows
  // (ARA*'s OPEN u INCONS): O(1) instead of a sift-up each; pop() and top() are wrong until then.
  void push_unordered(std::uint32_t id, const Key& key) {
    assert((*pos_)[id] < 0);
    fill_hole();
    (*pos_)[id] = static_cast<std::int32_t>(heap_.size());
    heap_.push_back(make_entry(id, key));
  }

  // Inserts id, or moves it to `key` when it is already queued.
  void push_or_update(std::uint32_t id, const Key& key) {
    const std::int32_t p = (*pos_)[id];
    if (p < 0) {
      push(id, key);
      return;
    }
    fill_hole();  // it may move the entry
    const auto i = static_cast<std::size_t>((*pos_)[id]);
    const bool up = less_(key, key_in(heap_[i]));
    heap_[i] = make_entry(id, key);
    if (up) sift_up(i);
    else sift_down(i);
  }

  std::uint32_t pop() {
    fill_hole();
    assert(!heap_.empty());
    const std::uint32_t id = id_in(heap_.front());
    (*pos_)[id] = kNotQueued;
    if constexpr (kDefersRootRepair) hole_ = true;
    else remove_root();
    return id;
  }

  void remove(std::uint32_t id) {
    const std::int32_t p = (*pos_)[id];
    if (p < 0) return;
    fill_hole();
    const auto i = static_cast<std::size_t>((*pos_)[id]);
    (*pos_)[id] = kNotQueued;
    const Entry last = heap_.back();
    heap_.pop_back();
    if (i == heap_.size()) return;
    const bool up = less_(key_in(last), key_in(heap_[i]));
    heap_[i] = last;
    if (up) sift_up(i);
    else sift_down(i);
  }

  // Empties the heap, marking every queued id as not queued.
  void clear() noexcept {
    fill_hole();
    for (const Entry& e : heap_) (*pos_)[id_in(e)] = kNotQueued;
    heap_.clear();
  }

  // Recomputes every key with rekey(id) and restores heap order in O(n) (ARA*'s "update all
  // priorities"). Positions stay right throughout: sift_down moves entries with place().
  template <class Rekey>
  void rebuild(Rekey&& rekey) {
    fill_hole();
    for (Entry& e : heap_) e = make_entry(id_in(e), rekey(id_in(e)));
    heapify();
  }

  // rebuild() that also takes out every entry whose new key satisfies cold(key): those ids are
  // appended to `out` and are no longer queued; only the rest is heap-ordered.
  template <class Rekey, class Cold>
  void rebuild_without(Rekey&& rekey, Cold&& cold, std::vector<std::uint32_t>& out) {
    fill_hole();
    std::size_t kept = 0;
    for (std::size_t i = 0; i < heap_.size(); ++i) {
      const std::uint32_t id = id_in(heap_[i]);
      const Key key = rekey(id);
      if (cold(key)) {
        (*pos_)[id] = kNotQueued;
        out.push_back(id);
      } else {
        (*pos_)[id] = static_cast<std::int32_t>(kept);
        heap_[kept++] = make_entry(id, key);
      }
    }
    heap_.resize(kept);
    heapify();
  }

  // For tests: whether the root is a hole left by pop().
  bool has_hole_for_testing() const noexcept { return hole_; }
  // Debug check of the heap property and the position index (below the root while it is a hole).
  bool valid() const {
    const std::size_t first = hole_ ? 1 : 0;  // a hole's slot holds a stale copy
    for (std::size_t i = first; i < heap_.size(); ++i) {
      if ((*pos_)[id_in(heap_[i])] != static_cast<std::int32_t>(i)) return false;
      if (i == 0) continue;
      const std::size_t parent = (i - 1) / Arity;
      if (parent >= first && less_(key_in(heap_[i]), key_in(heap_[parent]))) return false;
    }
    return true;
  }

 private:
  void fill_hole() {
    if (!hole_) return;
    hole_ = false;
    remove_root();
  }
  // Takes the root's entry out (its position already cleared) and restores the heap.
  void remove_root() {
    const Entry last = heap_.back();
    heap_.pop_back();
    if (heap_.empty()) return;
    // Bottom-up (Wegener 1993): the hole at the root follows the smaller children to a leaf, and
    // the last entry, which mostly belongs near the leaves, is sifted up from there. This skips
    // the compare with it on every level and its exit branch, which mispredicts.
    std::size_t i = 0;
    const std::size_t n = heap_.size();
    for (std::size_t first = 1; first < n; first = Arity * i + 1) {
      const std::size_t child = min_child(first, n);
      place(i, heap_[child]);
      i = child;
    }
    heap_[i] = last;
    sift_up(i);
  }
  static std::uint32_t id_in(const Entry& e) noexcept {
    if constexpr (KeyCarriesId<Key>) return e.id();
    else return e.id;
  }
  static const Key& key_in(const Entry& e) noexcept {
    if constexpr (KeyCarriesId<Key>) return e;
    else return e.key;
  }
  static Entry make_entry(std::uint32_t id, const Key& key) noexcept {
    if constexpr (KeyCarriesId<Key>) {
      assert(key.id() == id);
      return key;
    } else {
      return {key, id};
    }
  }
  bool less(const Entry& a, const Entry& b) const noexcept { return less_(key_in(a), key_in(b)); }

  // Floyd's O(n) construction over entries whose positions are already right.
  void heapify() {
    for (std::size_t i = heap_.size() / 2; i-- > 0;) sift_down(i);
  }
  void place(std::size_t i, const Entry& e) {
    heap_[i] = e;
    (*pos_)[id_in(e)] = static_cast<std::int32_t>(i);
  }
  void sift_up(std::size_t i) {
    const Entry e = heap_[i];
    while (i > 0) {
      const std::size_t parent = (i - 1) / Arity;
      if (!less(e, heap_[parent])) break;
      place(i, heap_[parent]);
      i = parent;
    }
    place(i, e);
  }
  // The smallest of the children first, first + 1, ... (the first of equal ones), chosen without
  // data-dependent branches: they mispredict about half the time. Four children are compared as
  // a tournament, two independent compares and a final one, rather than a chain of three; each
  // choice is a mask, since GCC turns `less ? b : a` on 128-bit keys into a branch.
  std::size_t min_child(std::size_t first, std::size_t n) const {
    if (Arity == 4 && first + 4 <= n) {
      const Entry* c = &heap_[first];
      const auto pick = [&](std::size_t a, std::size_t b) {
        const std::size_t take_b = -static_cast<std::size_t>(less(c[b], c[a]));
        return a ^ ((a ^ b) & take_b);
      };
      return first + pick(pick(0, 1), pick(2, 3));
    }
    std::size_t child = first;
    const std::size_t last = first + Arity < n ? first + Arity : n;
    for (std::size_t c = first + 1; c < last; ++c) child = less(heap_[c], heap_[child]) ? c : child;
    return child;
  }
  void sift_down(std::size_t i) {
    const Entry e = heap_[i];
    const std::size_t n = heap_.size();
    while (true) {
      const std::size_t first = Arity * i + 1;
      if (first >= n) break;
      const std::size_t child = min_child(first, n);
      if (!less(heap_[child], e)) break;
      place(i, heap_[child]);
      i = child;
    }
    place(i, e);
  }

  PositionArray* pos_;
  std::vector<Entry> heap_;  // with a hole, heap_[0] is the popped entry's stale copy
  bool hole_ = false;
  [[no_unique_address]] Less less_{};
};

}  // namespace urabench::planners::search
