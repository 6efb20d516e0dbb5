#pragma once
// The search tree of RRT* (Karaman & Frazzoli 2011): vertices on grid cells, each with a parent,
// a cost-to-come and an intrusive doubly linked list of children, all in flat arrays reserved
// once per plan. Rewiring moves a subtree under a new parent and recomputes the cost of every
// descendant from its parent, so cost(v) = cost(parent) + |v - parent| holds exactly after
// every operation, not only up to accumulated deltas.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "urabench/core/cell.hpp"

namespace urabench::planners::sampling {

class RrtTree {
 public:
  static constexpr std::int32_t kNone = -1;

  void reset(core::Cell root, std::size_t capacity) {
    for (auto* v : {&parent_, &first_child_, &next_sibling_, &prev_sibling_}) {
      v->clear();
      v->reserve(capacity);
    }
    cell_.clear();
    cell_.reserve(capacity);
    cost_.clear();
    cost_.reserve(capacity);
    stack_.reserve(capacity);
    push_vertex(root, kNone, 0.0);
  }

  std::size_t size() const { return cell_.size(); }
  core::Cell cell(std::int32_t v) const { return cell_[at(v)]; }
  double cost(std::int32_t v) const { return cost_[at(v)]; }
  std::int32_t parent(std::int32_t v) const { return parent_[at(v)]; }

  static double distance(core::Cell a, core::Cell b) {
    const double dx = a.x - b.x, dy = a.y - b.y;
    return std::sqrt(dx * dx + dy * dy);
  }

  // Adds c as a child of parent; returns its id.
  std::int32_t add(core::Cell c, std::int32_t parent) {
    const std::int32_t v = push_vertex(c, parent, cost(parent) + distance(cell(parent), c));
    link(v, parent);
    return v;
  }

  // Moves v (with its subtree) under new_parent and updates the cost of every descendant.
  // The caller guarantees that new_parent is not in v's subtree (a strictly cheaper cost-to-come
  // through new_parent rules that out, since costs only grow along tree edges).
  void reparent(std::int32_t v, std::int32_t new_parent) {
    unlink(v);
    link(v, new_parent);
    parent_[at(v)] = new_parent;
    cost_[at(v)] = cost(new_parent) + distance(cell(new_parent), cell(v));
    stack_.clear();
    stack_.push_back(v);
    while (!stack_.empty()) {
      const std::int32_t u = stack_.back();
      stack_.pop_back();
      for (std::int32_t ch = first_child_[at(u)]; ch != kNone; ch = next_sibling_[at(ch)]) {
        cost_[at(ch)] = cost(u) + distance(cell(u), cell(ch));
        stack_.push_back(ch);
      }
    }
  }

  // Debug check: empty when every vertex's cost equals its parent's plus the edge length (within
  // 1e-9), child lists match parent links and every vertex reaches the root; else what is wrong.
  std::string check() const {
    if (size() == 0) return "empty tree";
    if (parent_[0] != kNone || cost_[0] != 0.0) return "root has a parent or a non-zero cost";
    std::size_t children = 0;
    for (std::size_t v = 0; v < size(); ++v) {
      for (std::int32_t ch = first_child_[v]; ch != kNone; ch = next_sibling_[at(ch)]) {
        if (parent_[at(ch)] != static_cast<std::int32_t>(v)) return "child list disagrees with parent links";
        if (++children > size()) return "child lists contain a cycle";
      }
      if (v == 0) continue;
      const std::int32_t p = parent_[v];
      if (p < 0 || static_cast<std::size_t>(p) >= size()) return "vertex without a valid parent";
      const double expected = cost(p) + distance(cell(p), cell_[v]);
      if (std::abs(cost_[v] - expected) > 1e-9) return "vertex cost differs from parent cost + edge length";
      std::size_t hops = 0;
      for (std::int32_t u = static_cast<std::int32_t>(v); u != 0; u = parent_[at(u)]) {
        if (++hops > size()) return "parent links contain a cycle";
      }
    }
    if (children != size() - 1) return "a vertex is missing from its parent's child list";
    return {};
  }

  std::size_t bytes() const {
    return cell_.capacity() * sizeof(core::Cell) + cost_.capacity() * sizeof(double) +
           (parent_.capacity() + first_child_.capacity() + next_sibling_.capacity() + prev_sibling_.capacity() +
            stack_.capacity()) * sizeof(std::int32_t);
  }

 private:
  static std::size_t at(std::int32_t v) { return static_cast<std::size_t>(v); }
  std::int32_t push_vertex(core::Cell c, std::int32_t parent, double cost) {
    cell_.push_back(c);
    cost_.push_back(cost);
    parent_.push_back(parent);
    first_child_.push_back(kNone);
    next_sibling_.push_back(kNone);
    prev_sibling_.push_back(kNone);
    return static_cast<std::int32_t>(cell_.size() - 1);
  }
  void link(std::int32_t v, std::int32_t parent) {
    const std::int32_t head = first_child_[at(parent)];
    next_sibling_[at(v)] = head;
    prev_sibling_[at(v)] = kNone;
    if (head != kNone) prev_sibling_[at(head)] = v;
    first_child_[at(parent)] = v;
  }
  void unlink(std::int32_t v) {
    const std::int32_t prev = prev_sibling_[at(v)], next = next_sibling_[at(v)];
    if (prev != kNone) next_sibling_[at(prev)] = next;
    else first_child_[at(parent_[at(v)])] = next;
    if (next != kNone) prev_sibling_[at(next)] = prev;
  }

  std::vector<core::Cell> cell_;
  std::vector<double> cost_;
  std::vector<std::int32_t> parent_, first_child_, next_sibling_, prev_sibling_;
  std::vector<std::int32_t> stack_;  // reparent's traversal, reused
};

}  // namespace urabench::planners::sampling
