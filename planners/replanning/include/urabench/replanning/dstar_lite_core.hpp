#pragma once
// D* Lite, the optimised version (Koenig & Likhachev 2002, "D* Lite", Fig. 4): a backward
// incremental search from the goal on the 8-connected grid, with the key modifier k_m so that the
// queue need not be reordered when the robot moves. g and rhs live in flat per-cell arrays; the
// queue is an indexed heap with decrease-key and removal. Shared by `dstarlite` and `urdstar`
// (which seeds g from its URA* tree and uses its own heuristic).
//
// Edge cost c(u, v) is the cost of entering v (EdgeCosts), so a change in the belief of cell v
// changes the eight edges into v; `cost_changed` updates rhs of the eight neighbours from the old
// and new costs, and an rhs that depended on a now more expensive edge is recomputed as the best
// successor (c + g) - not set to infinity, which was a defect of the authors' code.
//
// With an inconsistent heuristic (URD*'s) plain D* Lite may expand a state many times per search,
// each time a neighbour popped later with a larger key lowers its rhs (docs/benchmarks.md has
// the count on URD*'s first search). `set_bounded_reexpansion` switches on AD*'s rule
// (Likhachev et al. 2005, "Anytime Dynamic A*", ComputeOrImprovePath): in one search a state is
// expanded as overconsistent at most once (CLOSED); a closed state that becomes overconsistent
// again goes to INCONS instead of OPEN. Underconsistent states are always queued, so cost
// increases still propagate, and the robot's state is never deferred, so every search ends with
// it consistent; a state is then expanded at most three times per search. INCONS joins OPEN at
// the next search after the heuristic changed (URD*'s gamma schedule, the analogue of ARA*'s
// decrease of epsilon), and at once, with a new CLOSED, when OPEN runs dry with no plan for the
// robot (deferred improvements may be what connects it); not at every repair, which costs more
// expansions for the same plans (docs/deviations.md). With a consistent heuristic a closed
// state never becomes overconsistent again within a search, so the rule changes nothing.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "urabench/core/cell.hpp"
#include "urabench/planners/search/open_list.hpp"
#include "urabench/replanning/edge_costs.hpp"
#include "urabench/replanning/replan_heuristic.hpp"

namespace urabench::replanning {

// k2 = min(g, rhs) only breaks ties between equal k1, so it is kept as a float: a queue entry is
// 16 bytes instead of 24 (URD*'s queue holds up to a quarter of the grid). Rounding is monotone,
// so the order of two keys is kept or becomes a tie, and only for k2 within float precision of
// each other, never for a cell and its successor (they differ by a move's cost).
// The key is URA*'s (ordered_key.hpp): (k1, k2, cell id) in one 128-bit integer, a total order,
// in the 4-ary OpenList. Measurements behind both choices: docs/benchmarks.md, "Design notes of
// the search headers".
using DStarKey = planners::search::TotalFKey;  // f_value() is k1, h_value() is k2

class DStarLiteCore {
 public:
  // Initialize() of the paper: g = rhs = infinity everywhere, rhs(goal) = 0, queue = {goal}.
  // `costs` must outlive the search and be refreshed by the caller before cost_changed().
  void initialise(int width, int height, core::Cell start, core::Cell goal, const EdgeCosts* costs,
                  const ReplanHeuristic& heuristic);
  // URD*'s seeding, in place, so that URD* holds one set of per-cell arrays rather than a tree's
  // and D* Lite's: right after initialise(), a tree search borrows the core's own arrays as its
  // workspace and leaves its cost-to-goal in g; then seed_from_tree() takes that g as the seed.
  struct TreeWorkspace {
    std::vector<double>& g;                // infinity everywhere on loan; on return, the seed g
    planners::search::PositionArray& positions;  // kNotQueued everywhere on loan; anything on return
    std::vector<std::uint8_t>& marks;      // 0 everywhere on loan; anything on return
  };
  TreeWorkspace lend_tree_workspace();
  // Takes g as the seed (infinity: not in the tree), recomputes every rhs from it and queues
  // exactly the locally inconsistent cells; k_m restarts at 0 from the current start. With
  // as_built (the authors' URD.py, whose tree search writes rhs = g for every cell it reaches
  // and leaves D* Lite's queue empty) rhs is set to g instead and nothing is queued: the tree
  // stays as the tree search left it until the first cost change.
  void seed_from_tree(bool as_built = false);

  void compute_shortest_path();
  // AD*'s CLOSED / INCONS bookkeeping (see the header comment); off by default (plain D* Lite).
  void set_bounded_reexpansion(bool on) noexcept { bounded_ = on; }
  // The authors' D* Lite (DLITE.py, the cost-change loop of DLITERUN) and URD* recompute the rhs of
  // a cell whose best edge got dearer with a minimum that starts at infinity and is never lowered
  // (the comparison is the wrong way round), so that rhs becomes infinity. On: do the same (a
  // defect, offered to reproduce their numbers; rhs then is no longer min over successors).
  void set_rhs_infinite_after_increase(bool on) noexcept { rhs_infinite_after_increase_ = on; }
  // Ties between equally cheap moves of the robot (next_step, path): off, the first in
  // kEightNeighbours order; on, the first in the authors' order (DLITE.py get_neighbors: left,
  // right, up, down, then the diagonals (-1, 1), (1, 1), (-1, -1), (1, -1)).
  void set_authors_move_order(bool on) noexcept { authors_move_order_ = on; }
  // The authors' queue arithmetic (DLITE.py CalculateKey, ComputeShortestPath): k1 summed as
  // (min(g, rhs) + k_m) + h rather than (min(g, rhs) + h) + k_m, and the search stops as soon as
  // the top key is not below the start's, with no allowance for rounding (before_start). Equal
  // keys then tie as they do in their run more often; not the exact heap order (theirs breaks
  // ties by (x, y), ours by the cell index y * width + x).
  void set_authors_keys(bool on) noexcept { authors_keys_ = on; }
  // The authors' heap order of equal keys (DLITE.py, URD.py: heapq of ((k1, k2), (x, y))): the
  // smaller x, then the smaller y, where urabench's queue breaks ties by the cell index
  // y * width + x. The queue then numbers cells x * height + y. Set before initialise.
  void set_authors_queue_order(bool on) noexcept { authors_queue_ = on; }
  // The authors' link costs (DLITE.py linkCostGrabber): a move costs infinity when either of its
  // two cells is a known obstacle, not only the cell entered. In exact D* Lite this changes no g
  // of a free cell (nothing enters an obstacle either way), only the bookkeeping of obstacle
  // cells; with rhs_infinite_after_increase it decides the run (docs/deviations.md, "Why the
  // D* Lite match is exact"): an obstacle cell expanded as underconsistent then recomputes the
  // rhs of each neighbour whose rhs is infinity (rhs(s) == c(s, u) + g_old holds as
  // inf == inf + g_old), which repairs the cells that defect left at infinity. Implemented as
  // their ComputeShortestPath does it (expand_authors): every neighbour of an expanded cell gets
  // UpdateVertex, u itself is tested as a predecessor with c(u, u) = its straight cost. The
  // caller must refresh the costs of a whole batch of sensed cells before the first
  // cost_changed (their scan writes the whole belief first). Set before initialise.
  void set_authors_link_costs(bool on) noexcept { authors_links_ = on; }
  // The authors' URD* (URD.py CalculateHeuristic, ComputeKey, the kM update): the heuristic is
  // measured from the start cell given to initialise (their original start, or the robot's cell
  // at the last tree reset), not from the robot; the start's own key then carries h(origin,
  // robot), and each batch of cost changes adds h(origin, robot) to k_m. Set before initialise.
  void set_fixed_origin(bool on) noexcept { fixed_origin_ = on; }
  // k_m, to carry it over a rebuild as the authors' URD.py does (their kM is never reset).
  double km() const noexcept { return km_; }
  void set_km(double km) noexcept { km_ = km; }
  void move_start(core::Cell robot) {
    start_ = robot;
    if (!fixed_origin_) start_goal_distance_ = h_.goal_distance(robot);
  }
  // Once before each batch of cost changes: k_m += h(s_last, s_start); s_last = s_start.
  void begin_cost_changes();
  // The entering costs of v changed from {old_straight, old_diagonal} to what `costs` holds now.
  void cost_changed(std::uint32_t v, double old_straight, double old_diagonal);
  // Swaps the heuristic (URD*'s gamma schedule): recomputes every queued key unless the new
  // heuristic dominates the old one, and schedules INCONS to join OPEN at the next search.
  void set_heuristic(const ReplanHeuristic& heuristic);
  const ReplanHeuristic& heuristic() const noexcept { return h_; }

  core::Cell start() const noexcept { return start_; }
  core::Cell goal() const noexcept { return goal_; }
  double g(std::uint32_t i) const noexcept { return g_[i]; }
  double rhs(std::uint32_t i) const noexcept { return rhs_[i]; }
  // Cost of the best move from the robot plus g there (0 at the goal): the plan's cost to go.
  double start_cost() const;
  // argmin over successors s' of c(s_start, s') + g(s'); nullopt when that is infinite.
  std::optional<core::Cell> next_step() const { return best_move(start_); }
  // The greedy path robot..goal of next_step moves; empty when it does not reach the goal within
  // width*height moves (no path, or a loop that an inconsistent heuristic can leave).
  std::vector<core::Cell> path() const;

  std::uint64_t expanded() const noexcept { return expanded_; }
  std::size_t queue_size() const noexcept { return open_.size(); }
  std::size_t incons_size() const noexcept { return incons_.size(); }
  std::size_t bytes() const noexcept;

  // Debug check of D* Lite's invariants; returns a description of the first violation, or an
  // empty string: heap order and positions; rhs(s) = min over successors of c + g (0 at the goal)
  // for every cell; a cell is queued iff g != rhs (with bounded re-expansion: an inconsistent cell
  // is queued or in INCONS, and INCONS holds only overconsistent cells); with check_keys, every
  // queued key is a lower bound of the key the cell would get now (holds for consistent heuristics).
  std::string check_invariants(bool check_keys = true) const;

 private:
  // The per-expansion helpers are forced inline (docs/benchmarks.md: out of line they cost time).
  [[gnu::always_inline]] inline DStarKey key(std::uint32_t s) const;
  // key(start): h(s_start, s_start) = 0 for every heuristic, so no heuristic evaluation.
  [[gnu::always_inline]] inline DStarKey start_key() const;
  [[gnu::always_inline]] inline double best_successor(std::uint32_t s) const;
  std::optional<core::Cell> best_move(core::Cell from) const;
  [[gnu::always_inline]] inline void update_vertex(std::uint32_t s);
  // Calls f(neighbour index, diagonal move) for the in-bounds 8-neighbours of s, in
  // kEightNeighbours order; interior cells (almost all) skip the bounds tests.
  template <class F>
  [[gnu::always_inline]] inline void for_each_neighbour(std::uint32_t s, F&& f) const;
  bool closed(std::uint32_t s) const noexcept { return (marks_[s] & kStampMask) == search_; }
  bool in_incons(std::uint32_t s) const noexcept { return (marks_[s] & kInIncons) != 0; }
  void merge_incons();
  void next_closed();  // a new, empty CLOSED (none between searches)
  void expand_until_start_consistent();
  // One expansion of the top cell u under set_authors_link_costs (after the k_old < k_new test).
  void expand_authors(std::uint32_t u);
  std::uint32_t index(core::Cell c) const { return static_cast<std::uint32_t>(c.y * width_ + c.x); }
  // The queue's id of cell index s, and back: s itself, or x * height + y with the authors' order.
  std::uint32_t qid(std::uint32_t s) const noexcept {
    if (!authors_queue_) return s;
    const auto w = static_cast<std::uint32_t>(width_);
    return (s % w) * static_cast<std::uint32_t>(height_) + s / w;
  }
  std::uint32_t cell_of(std::uint32_t q) const noexcept {
    if (!authors_queue_) return q;
    const auto h = static_cast<std::uint32_t>(height_);
    return (q % h) * static_cast<std::uint32_t>(width_) + q / h;
  }

  int width_ = 0, height_ = 0;
  core::Cell start_{}, goal_{}, last_{};
  std::uint32_t goal_i_ = 0;
  double km_ = 0.0;
  const EdgeCosts* costs_ = nullptr;
  ReplanHeuristic h_{};
  double start_goal_distance_ = 0.0;  // h_.goal_distance(h_from()), kept with start_ and h_
  bool fixed_origin_ = false;
  core::Cell origin_{};  // with fixed_origin_: where h is measured from
  core::Cell h_from() const noexcept { return fixed_origin_ ? origin_ : start_; }
  std::vector<double> g_, rhs_;
  planners::search::PositionArray heap_pos_;
  planners::search::OpenList open_;  // keyed by DStarKey
  bool bounded_ = false;
  bool rhs_infinite_after_increase_ = false;
  bool authors_move_order_ = false;
  bool authors_keys_ = false;
  bool authors_queue_ = false;
  bool authors_links_ = false;
  bool merge_pending_ = false;  // INCONS joins OPEN at the next search
  // One byte a cell: CLOSED of the current search as a 7-bit stamp (no clearing between searches,
  // a sweep every 127), and the INCONS membership flag of the list incons_.
  static constexpr std::uint8_t kStampMask = 0x7f, kInIncons = 0x80;
  std::vector<std::uint8_t> marks_;
  std::uint8_t search_ = 1;
  std::vector<std::uint32_t> incons_;
  std::uint64_t expanded_ = 0;
};

}  // namespace urabench::replanning
