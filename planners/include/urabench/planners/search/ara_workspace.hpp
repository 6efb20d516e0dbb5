#pragma once
// Per-cell state of an ARA* search (Likhachev, Gordon & Thrun 2003) reused across passes and
// plans: the A* workspace (g, parent, heap position, touch stamp) plus one pass mark per cell that
// encodes CLOSED and INCONS membership for the current pass, and the INCONS list itself.
// A pass mark is compared against a counter that grows by 2 per pass, so "CLOSED = empty" between
// passes is O(1): mark == closed_mark means CLOSED in this pass, closed_mark + 1 CLOSED and queued
// in INCONS (an INCONS state is always CLOSED: it was improved after its expansion).
// 24 bytes per cell in all.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "urabench/planners/search/grid_workspace.hpp"

namespace urabench::planners::search {

struct AraWorkspace {
  GridWorkspace cells;
  std::vector<std::uint32_t> pass_mark;
  std::vector<std::uint32_t> incons;
  std::uint32_t closed_mark = 0;  // even; marks older than it are stale

  // Makes room for n cells and starts a new search (OPEN is the caller's heap).
  void begin(std::size_t n) {
    cells.begin(n);
    if (pass_mark.size() != n) {
      pass_mark.assign(n, 0);
      closed_mark = 0;
    }
    incons.clear();
  }
  // Empties CLOSED (and marks INCONS empty; the caller has drained the list into OPEN).
  void begin_pass() {
    if (closed_mark >= std::numeric_limits<std::uint32_t>::max() - 3) {
      std::fill(pass_mark.begin(), pass_mark.end(), 0);
      closed_mark = 0;
    }
    closed_mark += 2;
    incons.clear();
  }
  bool closed(std::uint32_t i) const { return (pass_mark[i] & ~1u) == closed_mark; }
  void close(std::uint32_t i) { pass_mark[i] = closed_mark; }
  // Records a CLOSED state whose g improved; each state enters the list once per pass.
  void add_incons(std::uint32_t i) {
    if (pass_mark[i] == closed_mark + 1) return;
    pass_mark[i] = closed_mark + 1;
    incons.push_back(i);
  }
  std::size_t bytes() const {
    return cells.bytes() + pass_mark.capacity() * sizeof(std::uint32_t) + incons.capacity() * sizeof(std::uint32_t);
  }
};

}  // namespace urabench::planners::search
