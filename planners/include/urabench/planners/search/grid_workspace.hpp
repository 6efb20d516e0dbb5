#pragma once
// Per-cell search state reused across searches: g-values, parents and heap positions live in
// flat arrays sized to the grid. A generation stamp marks which cells the current search has
// touched, so starting a new search costs O(1) instead of clearing every array.
#include <cstdint>
#include <limits>
#include <vector>

#include "urabench/core/cell.hpp"
#include "urabench/planners/search/indexed_heap.hpp"

namespace urabench::planners::search {

inline constexpr std::int32_t kClosed = -2;  // heap position of an expanded state
inline constexpr std::int32_t kNoParent = -1;

// What a search keeps per cell besides its queue slot, in one 16-byte record: a relaxation reads
// the stamp and g of a neighbour and writes g and the parent together, so one cache line serves all
// three (separate arrays cost three lines per neighbour and left A* cache-bound).
struct SearchCell {
  double g;
  std::int32_t parent;
  std::uint32_t stamp;
};
static_assert(sizeof(SearchCell) == 16);

// Both per-cell arrays live in zero-page storage (zero_page_allocator.hpp): sizing them to a new grid
// writes nothing, a zero stamp reads as "untouched", and a cell's heap slot is set by touch() before
// any read. A first search therefore costs what it touches, not O(cells).
using SearchCellArray = std::vector<SearchCell, ZeroPageAllocator<SearchCell>>;

// A cell's stamp says what this search knows of it: below `generation` untouched (g, parent and
// heap slot are stale), == generation touched and not expanded, == generation + 1 expanded (CLOSED).
// CLOSED lives in the stamp because a relaxation reads the stamp anyway: a neighbour already
// expanded is then rejected without reading its heap slot, another cache line. Each search takes
// two stamp values.
struct GridWorkspace {
  SearchCellArray cell;
  PositionArray heap_pos;  // >= 0 queued, kNotQueued, kInLifo (best_first.hpp); stale once CLOSED
  std::uint32_t generation = 0;
  std::vector<std::uint32_t> lifo;  // scratch stack of the A* core's immediate expansion

  // Makes room for n cells and starts a new search. A grid larger than the arrays gets fresh zeroed
  // ones; a grid that fits is planned in the arrays as they are: every stamp in them is from an
  // earlier search, so below the generation started here (untouched), and a slot is written before
  // it is read. Keeping them keeps the release of a large grid's pages (an munmap of every touched
  // page) out of the first query on the next, smaller one (docs/benchmarks.md); the arrays stay
  // at the largest grid planned until the workspace goes.
  void begin(std::size_t n) {
    if (n > cell.size()) {
      resize_untouched(n);
      generation = 0;
    }
    if (generation >= kLastGeneration) {  // the counter ran out: invalidate everything once every 2^31 searches
      for (SearchCell& c : cell) c.stamp = 0;
      generation = 0;
    }
    generation += 2;  // every stamp of earlier searches (at most the last generation + 1) is below it
  }
  static constexpr std::uint32_t kLastGeneration = std::numeric_limits<std::uint32_t>::max() - 1;  // even
  // Initialises cell i for this search if it has not been touched yet (untouched: not open, not closed).
  void touch(std::uint32_t i) { touch(cell.data(), heap_pos.data(), generation, i); }
  // The same on the arrays' pointers and the generation, which a search loop keeps in locals (its
  // stores through them would otherwise make the compiler reload the members after each one).
  [[gnu::always_inline]] static void touch(SearchCell* cells, std::int32_t* positions, std::uint32_t gen,
                                           std::uint32_t i) {
    SearchCell& c = cells[i];
    if (c.stamp - gen > 1u) {
      c.stamp = gen;
      c.g = std::numeric_limits<double>::infinity();
      c.parent = kNoParent;
      positions[i] = kNotQueued;
    }
  }
  bool touched(std::uint32_t i) const { return cell[i].stamp - generation <= 1u; }
  bool closed(std::uint32_t i) const { return cell[i].stamp == generation + 1; }
  void close(std::uint32_t i) { cell[i].stamp = generation + 1; }
  // For tests: sets the counter as if that many searches had run since the stamps were written
  // (they are left as they are), so that the sweep at the end of the 32-bit range can be exercised.
  void set_generation_for_testing(std::uint32_t g) { generation = g; }
  // Fresh zeroed arrays of n cells (every stamp 0), the old ones released first.
  void resize_untouched(std::size_t n) {
    cell = SearchCellArray();
    heap_pos = PositionArray();
    cell = SearchCellArray(n);
    heap_pos = PositionArray(n);
  }
  double g_of(std::uint32_t i) const {
    return touched(i) ? cell[i].g : std::numeric_limits<double>::infinity();
  }
  std::size_t bytes() const {
    return cell.capacity() * sizeof(SearchCell) + heap_pos.capacity() * sizeof(std::int32_t);
  }
};

// Key of the open list of A*-family searches: f, with ties going to the smaller h (the state
// closer to the goal), which keeps expansions low on open terrain. h is a float and the struct is
// packed, so a heap entry (key + 32-bit id) takes 16 bytes instead of 24: ties only need to be
// broken consistently, not exactly. (f stays 8-byte aligned inside 16-byte entries.)
struct [[gnu::packed]] FKey {
  double f;
  float h;
  // Short-circuit on purpose: f alone decides almost every comparison (docs/benchmarks.md).
  friend bool operator<(const FKey& a, const FKey& b) { return a.f < b.f || (a.f == b.f && a.h < b.h); }
};
static_assert(sizeof(FKey) == 12);

// This machine's level-2 cache per core in bytes (sysconf; 512 KiB where it does not say), read
// once. A search whose per-cell arrays fit in it gains nothing from prefetching them.
std::size_t level2_cache_bytes();

// Walks parents from goal back to the start and returns the cells start..goal.
std::vector<core::Cell> trace_path(const GridWorkspace& ws, std::uint32_t goal, int width);

}  // namespace urabench::planners::search
