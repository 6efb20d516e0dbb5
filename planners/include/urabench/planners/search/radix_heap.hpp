#pragma once
// An indexed radix heap (Ahuja, Mehlhorn, Orlin & Tarjan 1990, "Faster algorithms for the shortest
// path problem") for monotone keys: no key pushed is smaller than the last key popped, which holds
// for Dijkstra and for A* with a consistent heuristic. Keys map to 64-bit radixes ordered like the
// keys (the IEEE-754 bits of a non-negative double are ordered like the double). Bucket b > 0 holds
// the entries whose radix first differs from the last popped radix at bit b - 1; bucket 0 holds
// radixes equal to it. Push is O(1); pop refills bucket 0 from the lowest non-empty bucket, and an
// entry only ever moves to a lower bucket, so it moves at most 64 times. The radix may be coarser
// than the key (it must never decrease as the key grows): keys sharing a radix pop LIFO, so a coarse
// radix is a tolerance the caller chooses (see AStarRadix). Positions
// name a bucket and an index in it, so decrease-key is O(1) and the heap holds one entry per queued id.
// Same interface as IndexedHeap (bind, push, push_or_update, remove, pop, top_key, clear).
#include <array>
#include <bit>
#include <cassert>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "urabench/planners/search/indexed_heap.hpp"

namespace urabench::planners::search {

// Radix of a non-negative double key (+0.0 .. +inf): its bit pattern without the low DropBits bits.
template <unsigned DropBits = 0>
struct DoubleRadix {
  std::uint64_t operator()(double key) const noexcept { return std::bit_cast<std::uint64_t>(key) >> DropBits; }
};

template <class Key, class Radix = DoubleRadix<>>
class RadixHeap {
 public:
  struct Entry {
    Key key;
    std::uint32_t id;
  };

  explicit RadixHeap(PositionArray* positions = nullptr) : pos_(positions) {}
  void bind(PositionArray* positions) { pos_ = positions; }

  bool empty() const noexcept { return size_ == 0; }
  std::size_t size() const noexcept { return size_; }
  bool contains(std::uint32_t id) const noexcept { return (*pos_)[id] >= 0; }
  const Key& key_of(std::uint32_t id) const noexcept { return entry_of(id).key; }
  // The radix of the last key popped: every key pushed from now on must have at least this radix.
  std::uint64_t floor() const noexcept { return last_; }
  std::size_t capacity_bytes() const noexcept {
    std::size_t n = 0;
    for (const auto& b : buckets_) n += b.capacity();
    return n * sizeof(Entry);
  }

  // Not const: finding the minimum may redistribute the lowest non-empty bucket.
  const Key& top_key() {
    assert(!empty());
    if (buckets_[0].empty()) refill();
    return buckets_[0].back().key;
  }

  // A radix below floor() breaks the contract; it is queued as equal to floor() (bucket 0) so
  // that a rounding error of one ulp cannot corrupt the buckets.
  [[gnu::always_inline]] void push(std::uint32_t id, const Key& key) {
    assert((*pos_)[id] < 0);
    append(bucket_of(radix_(key)), {key, id});
    ++size_;
  }

  // Inserts id, or moves it to `key` (either direction, never below floor()) when it is queued.
  [[gnu::always_inline]] void push_or_update(std::uint32_t id, const Key& key) {
    const std::int32_t p = (*pos_)[id];
    if (p < 0) {
      push(id, key);
      return;
    }
    const unsigned from = bucket_in(p);
    const std::size_t i = index_in(p);
    const unsigned to = bucket_of(radix_(key));
    if (from == to) {
      buckets_[from][i].key = key;
      return;
    }
    erase_at(from, i);
    append(to, {key, id});
  }

  std::uint32_t pop() {
    assert(!empty());
    if (buckets_[0].empty()) refill();
    const std::uint32_t id = buckets_[0].back().id;
    buckets_[0].pop_back();
    (*pos_)[id] = kNotQueued;
    --size_;
    return id;
  }

  void remove(std::uint32_t id) {
    const std::int32_t p = (*pos_)[id];
    if (p < 0) return;
    erase_at(bucket_in(p), index_in(p));
    (*pos_)[id] = kNotQueued;
    --size_;
  }

  // Empties the heap, marking every queued id as not queued; the floor goes back to radix 0.
  void clear() noexcept {
    for (auto& b : buckets_) {
      for (const Entry& e : b) (*pos_)[e.id] = kNotQueued;
      b.clear();
    }
    occupied_ = 0;
    last_ = 0;
    size_ = 0;
  }

  // Debug check: every entry sits in the bucket its radix names, at the position the index says.
  bool valid() const {
    std::size_t n = 0;
    for (unsigned b = 0; b < kBuckets; ++b) {
      if (b > 0 && buckets_[b].empty() == ((occupied_ >> (b - 1)) & 1u)) return false;
      for (std::size_t i = 0; i < buckets_[b].size(); ++i) {
        const Entry& e = buckets_[b][i];
        if ((*pos_)[e.id] != slot(b, i) || bucket_of(radix_(e.key)) != b) return false;
      }
      n += buckets_[b].size();
    }
    return n == size_;
  }

 private:
  static constexpr unsigned kBuckets = 65;

  unsigned bucket_of(std::uint64_t r) const noexcept {
    return r <= last_ ? 0u : static_cast<unsigned>(std::bit_width(r ^ last_));
  }
  // A bucket is an array that only grows: std::vector::push_back stays out of line in GCC's
  // inliner, and the push path has to inline into the search loop.
  class Bucket {
   public:
    std::size_t size() const noexcept { return size_; }
    bool empty() const noexcept { return size_ == 0; }
    std::size_t capacity() const noexcept { return data_.size(); }
    Entry& operator[](std::size_t i) noexcept { return data_[i]; }
    const Entry& operator[](std::size_t i) const noexcept { return data_[i]; }
    const Entry& front() const noexcept { return data_[0]; }
    const Entry& back() const noexcept { return data_[size_ - 1]; }
    const Entry* begin() const noexcept { return data_.data(); }
    const Entry* end() const noexcept { return data_.data() + size_; }
    void pop_back() noexcept { --size_; }
    void clear() noexcept { size_ = 0; }
    [[gnu::always_inline]] void push_back(const Entry& e) {
      if (size_ == data_.size()) [[unlikely]] grow();
      data_[size_++] = e;
    }

   private:
    [[gnu::noinline]] void grow() {
      if (size_ >= kMaxBucketSize) throw std::length_error("RadixHeap: a bucket holds over 2^24 entries");
      data_.resize(2 * size_ + 64);
    }
    std::vector<Entry> data_;
    std::size_t size_ = 0;
  };

  // A queued id's slot holds (index in its bucket) << kBucketBits | bucket.
  static constexpr unsigned kBucketBits = 7;
  static constexpr std::size_t kMaxBucketSize = std::size_t{1} << (31 - kBucketBits);
  static unsigned bucket_in(std::int32_t slot) noexcept { return static_cast<unsigned>(slot) & ((1u << kBucketBits) - 1); }
  static std::size_t index_in(std::int32_t slot) noexcept { return static_cast<std::size_t>(slot) >> kBucketBits; }
  static std::int32_t slot(unsigned b, std::size_t i) noexcept {
    return static_cast<std::int32_t>((i << kBucketBits) | b);
  }
  const Entry& entry_of(std::uint32_t id) const noexcept {
    const std::int32_t s = (*pos_)[id];
    return buckets_[bucket_in(s)][index_in(s)];
  }
  [[gnu::always_inline]] void append(unsigned b, const Entry& e) {
    Bucket& bucket = buckets_[b];
    (*pos_)[e.id] = slot(b, bucket.size());
    bucket.push_back(e);
    if (b > 0) occupied_ |= std::uint64_t{1} << (b - 1);
  }
  [[gnu::always_inline]] void erase_at(unsigned b, std::size_t i) {
    Bucket& bucket = buckets_[b];
    if (i + 1 != bucket.size()) {
      bucket[i] = bucket.back();
      (*pos_)[bucket[i].id] = slot(b, i);
    }
    bucket.pop_back();
    if (b > 0 && bucket.empty()) occupied_ &= ~(std::uint64_t{1} << (b - 1));
  }
  // Bucket 0 is empty: the minimum of the lowest non-empty bucket becomes the floor, and that
  // bucket's entries move to lower buckets relative to it (the minimum itself to bucket 0).
  [[gnu::noinline]] void refill() {
    assert(occupied_ != 0);
    const unsigned b = static_cast<unsigned>(std::countr_zero(occupied_)) + 1;
    Bucket& from = buckets_[b];
    std::uint64_t least = radix_(from.front().key);
    for (const Entry& e : from) least = radix_(e.key) < least ? radix_(e.key) : least;
    last_ = least;
    // append() inlined on locals: the entry and size stores may alias the members (last_ is a
    // size_t's type), which the compiler would otherwise reload for every entry moved (refills are
    // much of A*'s time where f spreads widely).
    std::int32_t* const pos = pos_->data();
    std::uint64_t occupied = occupied_ & ~(std::uint64_t{1} << (b - 1));
    for (const Entry& e : from) {
      const std::uint64_t r = radix_(e.key);
      const unsigned to = r <= least ? 0u : static_cast<unsigned>(std::bit_width(r ^ least));
      Bucket& bucket = buckets_[to];
      pos[e.id] = slot(to, bucket.size());
      bucket.push_back(e);
      occupied |= std::uint64_t{to > 0} << ((to - 1) & 63u);  // bucket 0 has no bit
    }
    from.clear();
    occupied_ = occupied;
  }

  PositionArray* pos_;
  std::array<Bucket, kBuckets> buckets_;
  std::uint64_t occupied_ = 0;  // bit b - 1 set iff bucket b > 0 is non-empty
  std::uint64_t last_ = 0;
  std::size_t size_ = 0;
  [[no_unique_address]] Radix radix_{};
};

}  // namespace urabench::planners::search
