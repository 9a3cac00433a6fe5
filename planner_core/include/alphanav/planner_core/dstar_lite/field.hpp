// D* Lite's field (Koenig & Likhachev 2002, the optimized version of Fig. 4):
// the cost-to-goal of every vertex the backward search from the goal settled,
// kept consistent with its costs as they change and the start moves, by
// repairing only the vertices a change can affect.
//
// Keys are [min(g, rhs) + h(start, s) + km; min(g, rhs)], km accumulating the
// heuristic distance the start moved.
//
// One departure from the paper, for speed without giving up exactness:
// eager raises. When a vertex's cost-to-goal goes up (underconsistent), its
// dependent subtree is invalidated at once (g = ∞) before any lowering. The
// paper raises one vertex per heap pop, interleaved with lowering in key
// order; with a focusing heuristic a vertex near the robot is then re-lowered
// from a neighbour whose own raise has not been queued yet, and raised again,
// many rounds per vertex on a large map (README: "eager raises").
// Invalidating is a stack walk without heap operations; then one lowering wave
// settles each vertex once. LPA*'s invariants (rhs is the one-step lookahead,
// the heap holds exactly the inconsistent vertices) hold from any g-values,
// so this stays exact. Dependents keyed beyond the start's key before the
// change are queued underconsistent as in the paper instead (out of focus:
// raised, eagerly, only if popped).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "alphanav/planner_core/dstar_lite/exact_costs.hpp"
#include "alphanav/planner_core/grid_search.hpp"
#include "alphanav/planner_core/incremental_planner.hpp"
#include "alphanav/planner_core/indexed_heap.hpp"
#include "alphanav/planner_core/zeroed_array.hpp"

namespace alphanav::planner_core::dstar {

class Field {
 public:
  explicit Field(const ExactCosts& exact) : exact_(exact) {}

  /// A new field on a copy of `map` for start → goal, searched: what D* Lite's
  /// own loop from the goal alone, run on past the start while keys are below
  /// (1 + margin) · g(start), leaves, up to ties, for less. Its search is a
  /// backward A* on grid_search.hpp's core in
  /// `scratch` (a first search has no rhs to scan predecessors for, and ties
  /// go to the deeper vertex, so a plateau of equal keys is not swept), which
  /// settles the start and goes on while keys are below (1 + margin) ·
  /// g(start); its closed vertices become the field's settled ones, its open
  /// list the field's (overconsistent, rhs = its g). D* Lite's invariants
  /// hold from any such state (see compute()), so repairs go on from it.
  /// Throws Timeout past `limits`, leaving no field to repair.
  void plan(const Costmap& map, Cell start, Cell goal, double margin, const SearchLimits& limits, SearchStats& stats,
            GridSearchState<Value>& scratch);
  /// D* Lite's main loop: settles vertices in key order until the start is
  /// consistent and keyed below the open list's top. Counts a settled vertex
  /// as an expansion in `stats`; throws Timeout past `limits` (the field stays
  /// valid: the next compute() goes on).
  void compute(const SearchLimits& limits, SearchStats& stats);
  /// Sets the costs of `changes`, moves the start to `new_start` (km grows by
  /// h(last start, new start)), and invalidates what the increases undermined;
  /// compute() then repairs. Counts vertex updates in `stats`.
  void change(const std::vector<CellChange>& changes, Cell new_start, SearchStats& stats);

  /// g and rhs of vertex s [1/scale units], kInf where not reached.
  Value g(std::uint32_t s) const { return nodes_[s].stamp == search_id_ ? nodes_[s].g : kInf; }
  Value rhs(std::uint32_t s) const { return nodes_[s].stamp == search_id_ ? nodes_[s].rhs : kInf; }
  /// Whether g(s) is exact: s consistent and keyed below `top` (the open
  /// list's top key; see guided_search.hpp for why), or, until the first
  /// change(), settled at all: the first search is an A* with a consistent
  /// heuristic, so each vertex it closed has its exact g, and a vertex with
  /// g* + h(start, ·) below top.k1 was closed (guided_search.hpp's two
  /// facts, for the keys tied with the start's that it left queued).
  bool exact(std::uint32_t s, int x, int y, const Key& top) const;
  /// The open list's top key; ∞ when empty.
  Key top() const { return open_.empty() ? Key{INFINITY, INFINITY} : open_.top_key(); }
  /// The start's key's k1 now; ∞ while the start is not reached.
  double start_k1() const;
  /// km [1/scale units].
  double km() const { return static_cast<double>(km_a_) + static_cast<double>(km_b_) * kSqrt2; }
  /// The field's next step from s at (x, y): argmin over successors of step +
  /// g; false if every successor's g is ∞.
  bool next(std::uint32_t s, int x, int y, std::uint32_t& v, int& vx, int& vy) const;

  Cell start() const { return start_; }  ///< where the keys are measured from
  Cell goal() const { return goal_; }
  std::uint32_t start_index() const { return s_start_; }
  std::uint32_t goal_index() const { return s_goal_; }
  /// The costs g and rhs are consistent with.
  const Costmap& costs() const { return map_; }
  /// Changes whenever any g may have: what a cache of the field's path keys on.
  std::uint64_t version() const { return version_; }

 private:
  // One record per cell: what an expansion reads and writes sits together.
  struct Node {
    Value g;
    Value rhs;
    std::uint32_t stamp;  // == search_id_: g/rhs valid, else both infinity
  };
  static_assert(sizeof(Node) == 24, "Node must pack to 24 bytes");

  struct FirstSearchSpace;
  /// A new field on a copy of `map` for start → goal: nothing queued, only
  /// the goal's rhs set (0).
  void reset(const Costmap& map, Cell start, Cell goal);
  /// k1 of a vertex at (x, y) with min(g, rhs) = m (finite): m + h(start, ·) + km,
  /// rounded once from exact integers, so equal sums give equal keys.
  double k1(Value m, int x, int y) const;
  Key key(const Node& n, int x, int y) const;
  Node& touch(std::uint32_t s);
  void update_vertex(std::uint32_t s, const Node& n, int x, int y, SearchStats& stats);
  Value min_successor(std::uint32_t s, int x, int y) const;
  /// vertex's g is no longer supported: sets it, and every g that leaned on
  /// it, to ∞; dependents keyed beyond `bound` are queued underconsistent instead.
  void invalidate(std::uint32_t vertex, double bound, SearchStats& stats);
  /// The start's key (k1) now: where a raise stops being eager.
  double raise_bound() const { return start_k1(); }
  /// Re-derives rhs of everything invalidate() reached and queues it.
  void requeue_invalidated(SearchStats& stats);

  ExactCosts exact_;
  Costmap map_;
  ZeroedArray<Node> nodes_;
  // Heap positions live apart from the nodes: every sift step writes some,
  // and a compact array keeps those writes in cache.
  ZeroedArray<std::int32_t> pos_;
  IndexedHeap open_;
  std::uint32_t search_id_ = 0;
  std::uint64_t version_ = 0;
  bool first_search_ = false;  // the field is plan()'s search, unchanged since
  Cell start_, goal_, last_;   // last_: where km was last measured to
  std::uint32_t s_start_ = 0, s_goal_ = 0;
  std::int64_t km_a_ = 0, km_b_ = 0;  // km, exact, as the a and b of a + b·√2
  ZeroedArray<std::uint32_t> mark_;   // dedup of affected vertices per change
  std::uint32_t mark_id_ = 0;
  std::vector<std::uint32_t> affected_;
  std::vector<std::pair<std::uint32_t, Value>> raise_stack_;  // (vertex, its g before the raise)
  std::vector<std::uint32_t> invalidated_;
};

// Inline: the field's loops and the guided search's call these per edge.
ALPHANAV_HOT double Field::k1(Value m, int x, int y) const {
  const Value h = exact_.heuristic(start_, {x, y});
  const std::int64_t a =
      static_cast<std::int64_t>(m & 0xffffffffu) + static_cast<std::int64_t>(h & 0xffffffffu) + km_a_;
  const std::int64_t b = static_cast<std::int64_t>(m >> 32) + static_cast<std::int64_t>(h >> 32) + km_b_;
  return static_cast<double>(a) + static_cast<double>(b) * kSqrt2;
}

ALPHANAV_HOT Key Field::key(const Node& n, int x, int y) const {
  Value m = kInf;
  if (n.stamp == search_id_) m = value(n.g) <= value(n.rhs) ? n.g : n.rhs;
  if (m == kInf) return {INFINITY, INFINITY};
  return {k1(m, x, y), value(m)};
}

ALPHANAV_HOT bool Field::exact(std::uint32_t s, int x, int y, const Key& top) const {
  const Node& n = nodes_[s];
  return n.stamp == search_id_ && n.g == n.rhs && n.g != kInf && (first_search_ || key(n, x, y) < top);
}

}  // namespace alphanav::planner_core::dstar
