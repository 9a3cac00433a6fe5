// D* Lite (Koenig & Likhachev 2002, the optimized version of Fig. 4): a
// backward search from the goal that, when cell costs change or the robot
// moves, repairs only the vertices whose cost-to-goal the change can affect.
//
//   plan(map, start, goal, limits)       from scratch (takes a copy of the costs)
//   update(changes, new_start, limits)   apply changed cells, move the start, repair
//   path()                               argmin(c + g) from the start, ≤ cells steps
//
// Limits are given to each search; none is kept from one call to the next.
//
// Keys are [min(g, rhs) + h(start, s) + km; min(g, rhs)], km accumulating the
// heuristic distance the start moved.
//
// Two departures from the paper, both for speed without giving up exactness:
// - Exact costs. Every step weight is an integer number of 1/scale units
//   (scale 5 for NavFn's 50 + 0.8·c), so a cost is a + b·√2 with integers a
//   (cardinal steps) and b (diagonal steps), packed in one uint64. Two paths
//   of equal cost then have bit-equal values: no rounding noise for the
//   search to re-expand on, or for a repair to mistake for a cost increase
//   and propagate. Values are ordered by double(a) + double(b)·√2, which
//   orders distinct values correctly while a, b < 2^24 (their gap,
//   ≥ 1/(2√2·b), dwarfs one rounding) and to within a rounding beyond.
// - Eager raises. When a vertex's cost-to-goal goes up (underconsistent),
//   its dependent subtree is invalidated at once (g = ∞) before any lowering.
//   The paper raises one vertex per heap pop, interleaved with lowering in
//   key order; with a focusing heuristic a vertex near the robot is then
//   re-lowered from a neighbour whose own raise has not been queued yet, and
//   raised again: measured on the warehouse events, up to 25 raise/lower
//   rounds per vertex. Invalidating is a stack walk without heap operations;
//   then one lowering wave settles each vertex once. LPA*'s invariants (rhs
//   is the one-step lookahead, the heap holds exactly the inconsistent
//   vertices) hold from any g-values, so this stays exact. Dependents keyed
//   beyond the start's key before the change are queued underconsistent as in
//   the paper instead (out of focus: raised, eagerly, only if popped).
//
// And one addition (guided repair, on by default): a change that only raises
// costs leaves the field's cost-to-goal a lower bound on the new one, and a
// consistent one (Adaptive A*'s observation, Koenig & Likhachev 2005). Such a
// change is not fed to the field at all: a forward A* from the robot on the
// current costs, with the field as its heuristic, finds the optimal path, and
// stops at the first vertex whose field path to the goal no change touched.
// Its heuristic is the field's g where the field is provably exact (consistent,
// keyed below the open list's top) and, elsewhere, the bound that the open
// list's top key gives every vertex not yet exact (see dstar_lite_guided.cpp).
// The deferred cells are fed to the field, with D* Lite's own repair, on the
// first change that lowers any cost below what the field holds.
#pragma once

#include <array>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "alphanav/planner_core/grid_search.hpp"
#include "alphanav/planner_core/incremental_planner.hpp"
#include "alphanav/planner_core/indexed_heap.hpp"
#include "alphanav/planner_core/planner.hpp"

namespace alphanav::planner_core {

class DStarLite : public IncrementalPlanner {
 public:
  /// Throws std::invalid_argument if the model's neutral_cost and cost_factor
  /// are not both multiples of 1/1000 (exact costs need integer weights).
  explicit DStarLite(CostModel model = {});
  Algorithm algorithm() const override { return Algorithm::kDStarLite; }

  // IncrementalPlanner. apply() also invalidates what the increases undermined
  // (unless deferred for the guided search); a repair's stats count an
  // invalidated vertex as an update, a settled one as an expansion.
  void apply(const std::vector<CellChange>& changes, Cell new_start) override;
  bool next_repair_guided() const override { return guided_next_; }
  void repair(const SearchLimits& limits) override;
  bool last_repair_guided() const override { return guided_answer_; }
  GridPath path() const override;

  /// Guided repair of cost increases (see above); on by default. Off, every
  /// change goes through D* Lite's own repair.
  void set_guided_repair(bool on) { guided_enabled_ = on; }
  bool guided_repair() const { return guided_enabled_; }
  /// plan() goes on past the start until its field covers every vertex with
  /// g + h(start, ·) < (1 + margin) · g(start): the cells a path up to that
  /// much dearer (by the heuristic) could cross. A change then finds more of
  /// the field exact, and the guided search's bound elsewhere higher; measured
  /// on the shared events, 0.02 about halves the p90 event replan and costs
  /// the first plan 30–100 % more. 0 (the default): stop at the start.
  /// Throws std::invalid_argument outside [0, 10].
  void set_field_margin(double margin);
  double field_margin() const { return field_margin_; }
  bool has_plan() const { return planned_; }
  Cell goal() const { return goal_; }
  Cell start() const { return request_start_; }
  /// The field's cost-to-goal [CostModel units] for cell c: exact where the
  /// last D* Lite search settled it, ∞ where it did not (NavFn's point
  /// potential). While increases are deferred it is of field_costs(), a lower
  /// bound on the current costs'. Throws std::out_of_range outside the map.
  double potential(Cell c) const;
  /// The current costs: every change applied; paths are optimal on these.
  const Costmap& costs() const { return current_; }
  /// The costs the field is consistent with (costs() but for deferred increases).
  const Costmap& field_costs() const { return map_; }

 private:
  GridPath plan_from_scratch(const Costmap& map, Cell start, Cell goal, const SearchLimits& limits) override;
  /// a + b·√2 in 1/scale units: a in the low, b in the high 32 bits.
  using Value = std::uint64_t;

  // One record per cell: what an expansion reads and writes sits together.
  struct Node {
    Value g;
    Value rhs;
    std::uint32_t stamp;  // == search_id_: g/rhs valid, else both infinity
  };
  static_assert(sizeof(Node) == 24, "Node must pack to 24 bytes");
  // Heap positions live apart from the nodes: every sift step writes some,
  // and a compact array keeps those writes in cache.
  std::vector<std::int32_t> pos_;

  Key key(const Node& n, int x, int y) const;
  Node& touch(std::uint32_t s);
  void update_vertex(std::uint32_t s, const Node& n, int x, int y);
  Value min_successor(std::uint32_t s, int x, int y) const;
  /// u's g is no longer supported: sets it, and every g that leaned on it, to
  /// ∞; dependents keyed beyond `bound` are queued underconsistent instead.
  void invalidate(std::uint32_t u, double bound);
  /// The start's key (k1) now: where a raise stops being eager.
  double raise_bound() const;
  /// Re-derives rhs of everything invalidate() reached and queues it.
  void requeue_invalidated();
  /// D* Lite's main loop, within `limits`; past the start too while the top
  /// key's k1 is below `settle_below_k1` (plan()'s field margin).
  void compute_shortest_path(const SearchLimits& limits, double settle_below_k1 = 0.0);
  // The guided search (dstar_lite_guided.cpp): best_first_search in this space.
  struct GuidedSpace;
  friend struct GuidedSpace;
  bool exact(std::uint32_t s, int x, int y, const Key& top) const;
  /// Walks (once per field state) the field's path from the start to the
  /// goal; with the guided repair on only (nothing else looks it up).
  void keep_field_path();
  /// Finds how much of the kept path's end is intact on current_, step by step.
  void scan_field_path();
  /// apply(), once its changes are recorded: the kept path's steps they broke.
  void note_field_path_changes();
  /// Appends the field's path from s (at c) to the goal; returns its cost on map_.
  Value walk_field(std::uint32_t s, Cell c, std::vector<Cell>& out) const;
  /// The field's next step from s: argmin over successors of step + g on map_.
  bool field_next(std::uint32_t s, int x, int y, std::uint32_t& v, int& vx, int& vy) const;
  /// Whether the field's path from the exact vertex s reaches the goal over
  /// cells no deferred change touched (then it is optimal on current_ too).
  bool intact(std::uint32_t s, int x, int y);
  /// Whether the field's step from (ux, uy) into v costs the same on current_:
  /// v not deferred, and a diagonal's corner cells free now.
  bool step_intact(int ux, int uy, std::uint32_t v, int vx, int vy) const;
  void guided_search(const SearchLimits& limits);
  Value g(std::uint32_t s) const { return nodes_[s].stamp == search_id_ ? nodes_[s].g : kInf; }
  Value rhs(std::uint32_t s) const { return nodes_[s].stamp == search_id_ ? nodes_[s].rhs : kInf; }
  Value step(std::uint32_t into, bool diagonal) const;      // on map_
  Value step_now(std::uint32_t into, bool diagonal) const;  // on current_
  Value add(Value a, Value b) const;
  static double value(Value v);
  Value heuristic(Cell a, Cell b) const;

  static constexpr Value kInf = ~Value{0};

  std::array<std::uint32_t, 256> units_{};  // entry weight in 1/scale units by cost value
  double scale_ = 1.0;
  std::uint32_t neutral_units_ = 0;

  Costmap map_;                          // the field's costs: what g and rhs are consistent with
  Costmap current_;                      // map_ plus the deferred increases
  std::vector<std::uint32_t> deferred_;  // cells where current_ may differ from map_
  // Per cell: kDeferred (listed in deferred_), kFieldPathCell (on the kept
  // field path), kFieldPathCorner (a corner of one of its diagonal steps).
  static constexpr std::uint8_t kDeferred = 1, kFieldPathCell = 2, kFieldPathCorner = 4;
  static constexpr std::uint8_t kOnFieldPath = kFieldPathCell | kFieldPathCorner;
  std::vector<std::uint8_t> cell_flags_;
  std::vector<std::uint32_t> flush_;
  bool guided_enabled_ = true, guided_next_ = false, guided_answer_ = false;
  double field_margin_ = 0.0;
  Cell request_start_;
  GridPath guided_path_;
  GridSearchState<Value> guided_;  // g from the request's start, on current_
  std::vector<std::uint32_t> chain_;
  // The field's path from s_start_, kept while the field stays as it was
  // (field_version_ counts its changes): walking it costs a guided search
  // that expands nothing 100–300 µs on the warehouse map, twice (the intact
  // test and the path's tail); a lookup is a hash probe per step.
  struct FieldPath {
    std::uint64_t version = ~std::uint64_t{0};
    std::vector<std::uint32_t> cells;                        // s_start_ … s_goal_
    std::vector<Value> rest;                                 // cost on map_ from cells[i] to the goal
    std::unordered_map<std::uint32_t, std::uint32_t> index;  // vertex → i
    // The walk from cells[i] is intact iff i >= intact_from: kept up to date
    // by each deferring apply() from the changes on cells it flagged.
    std::size_t intact_from = 0;
    std::vector<std::uint32_t> marked;  // cells flagged kOnFieldPath
    std::vector<Cell> coords;           // cells' coordinates (built by the walk, so no division per cell)
  };
  FieldPath field_path_;
  std::vector<std::uint32_t> field_path_hits_;  // apply()'s changes on flagged cells
  std::uint64_t field_version_ = 0;
  Cell start_, goal_;  // start_: where the field's keys are measured from
  std::uint32_t s_start_ = 0, s_goal_ = 0;
  Cell last_;
  std::int64_t km_a_ = 0, km_b_ = 0;  // km, exact, as the a and b of a + b·√2
  bool planned_ = false;
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> mark_;  // dedup of affected vertices per update
  std::uint32_t search_id_ = 0, mark_id_ = 0;
  IndexedHeap open_;
  std::vector<std::uint32_t> affected_;
  std::vector<std::pair<std::uint32_t, Value>> raise_stack_;  // (vertex, its g before the raise)
  std::vector<std::uint32_t> invalidated_;
};

}  // namespace alphanav::planner_core
