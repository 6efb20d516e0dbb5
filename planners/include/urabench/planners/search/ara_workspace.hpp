#pragma once
// Per-cell state of an ARA* search (Likhachev, Gordon & Thrun 2003) reused across passes and
// plans: g, parent and heap position per cell (GridWorkspace's storage), and the INCONS list.
// CLOSED and INCONS membership live in the cell's stamp, which is read with g anyway (no separate
// pass-mark array: docs/benchmarks.md, "Design notes of the search headers"):
//   stamp <  base               not touched by this search (g, parent and heap slot are stale)
//   stamp == base .. closed_mark - 1   touched, not CLOSED in this pass
//   stamp == closed_mark        CLOSED in this pass
//   stamp == closed_mark + 1    CLOSED and queued in INCONS (improved after its expansion)
// closed_mark grows by 2 per pass and base jumps past it per search, so emptying CLOSED and
// starting a search are both O(1); the stamps are swept only when the 32-bit counter runs out.
// 20 bytes per cell.
#include <cstdint>
#include <limits>
#include <vector>

#include "urabench/planners/search/grid_workspace.hpp"

namespace urabench::planners::search {

class AraWorkspace {
 public:
  GridWorkspace cells;  // storage only: its own touch stamp scheme is replaced by the one above
  std::vector<std::uint32_t> incons;

  // Makes room for n cells and starts a new search (OPEN is the caller's heap).
  void begin(std::size_t n) {
    if (cells.cell.size() != n) {
      cells.resize_untouched(n);  // every stamp 0, below any base_: untouched
      closed_mark_ = 0;
    }
    if (closed_mark_ >= kStampLimit) {
      for (SearchCell& c : cells.cell) c.stamp = 0;
      closed_mark_ = 0;
    }
    base_ = closed_mark_ + 2;  // every stamp of earlier searches is below it
    closed_mark_ = base_;
    incons.clear();
  }
  // Empties CLOSED (and marks INCONS empty; the caller has drained the list into OPEN).
  void begin_pass() {
    if (closed_mark_ >= kStampLimit) renumber();
    closed_mark_ += 2;
    incons.clear();
  }

  // Initialises cell i for this search if it has not been touched yet; returns whether it had not.
  bool touch(std::uint32_t i) {
    SearchCell& c = cells.cell[i];
    if (c.stamp >= base_) return false;
    c.stamp = base_;
    c.g = std::numeric_limits<double>::infinity();
    c.parent = kNoParent;
    cells.heap_pos[i] = kNotQueued;
    return true;
  }
  bool touched(std::uint32_t i) const { return cells.cell[i].stamp >= base_; }
  double g_of(std::uint32_t i) const { return touched(i) ? cells.cell[i].g : std::numeric_limits<double>::infinity(); }

  bool closed(std::uint32_t i) const { return (cells.cell[i].stamp & ~1u) == closed_mark_; }
  void close(std::uint32_t i) { cells.cell[i].stamp = closed_mark_; }
  // Records a CLOSED state whose g improved; each state enters the list once per pass.
  void add_incons(std::uint32_t i) {
    std::uint32_t& stamp = cells.cell[i].stamp;
    if (stamp == closed_mark_ + 1) return;
    stamp = closed_mark_ + 1;
    incons.push_back(i);
  }

  std::size_t bytes() const { return cells.bytes() + incons.capacity() * sizeof(std::uint32_t); }

  // For tests: moves the counter to `mark` (rounded down to even) as if that many passes had run,
  // so that the sweeps at the end of the 32-bit range can be exercised.
  void advance_stamps_for_testing(std::uint32_t mark) {
    mark &= ~1u;
    for (SearchCell& c : cells.cell) c.stamp = c.stamp >= base_ ? mark : 0;
    base_ = mark;
    closed_mark_ = mark;
  }
  static constexpr std::uint32_t kStampLimit = std::numeric_limits<std::uint32_t>::max() - 9;  // even
  static_assert(kStampLimit % 2 == 0);

 private:
  // Between passes with the counter exhausted: nothing is CLOSED, so every touched cell can take
  // the lowest stamp and the counter start again.
  void renumber() {
    for (SearchCell& c : cells.cell) c.stamp = c.stamp >= base_ ? 2 : 0;
    base_ = 2;
    closed_mark_ = 2;
  }

  std::uint32_t base_ = 2;
  std::uint32_t closed_mark_ = 0;  // even
};

}  // namespace urabench::planners::search
