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
// Four parts, each in dstar_lite/:
// - ExactCosts (exact_costs.hpp): costs as exact integers a + b·√2, so two
//   paths of equal cost have bit-equal values (no rounding noise for a search
//   to re-expand on, or for a repair to mistake for a cost increase).
// - Field (field.hpp): D* Lite's own search and repair, with eager raises;
//   its first search a backward A* on grid_search.hpp's core, handed over.
// - GuidedSearch (guided_search.hpp), on by default: a cost that rose is not
//   fed to the field at all; a forward A* from the robot on the current
//   costs, with the field as its heuristic, finds the optimal path, and stops
//   at the first vertex whose field path to the goal no change touched.
//   DeferredChanges (deferred_changes.hpp) keeps those changes. A cost that
//   fell below what the field holds goes to the field (D* Lite's own repair,
//   a lowering wave) before the guided search, so the field's costs are
//   always a lower bound on the current ones; the raised ones stay deferred
//   until a new plan renews the field.
// - FieldPathCache (field_path.hpp): the field's path, kept while the field
//   is unchanged, so the guided search looks it up instead of walking it.
#pragma once

#include <cstdint>
#include <vector>

#include "alphanav/planner_core/dstar_lite/deferred_changes.hpp"
#include "alphanav/planner_core/dstar_lite/exact_costs.hpp"
#include "alphanav/planner_core/dstar_lite/field.hpp"
#include "alphanav/planner_core/dstar_lite/field_path.hpp"
#include "alphanav/planner_core/dstar_lite/guided_search.hpp"
#include "alphanav/planner_core/incremental_planner.hpp"
#include "alphanav/planner_core/planner.hpp"

namespace alphanav::planner_core {

class DStarLite : public IncrementalPlanner {
 public:
  /// Throws std::invalid_argument if the model's neutral_cost and cost_factor
  /// are not both multiples of 1/1000 (exact costs need integer weights).
  explicit DStarLite(CostModel model = {});
  Algorithm algorithm() const override { return Algorithm::kDStarLite; }

  // IncrementalPlanner. apply() feeds the field what the guided search cannot
  // take (every change with the guided repair off, else the lowered costs),
  // invalidating what increases undermined; a repair's stats count an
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
  /// the field exact, and the guided search's bound elsewhere higher, at the
  /// price of a slower first plan. 0 (the default): stop at the start.
  /// Throws std::invalid_argument outside [0, 10].
  void set_field_margin(double margin);
  double field_margin() const { return field_margin_; }
  bool has_plan() const { return planned_; }
  Cell goal() const { return field_.goal(); }
  Cell start() const { return request_start_; }
  /// The field's cost-to-goal [CostModel units] for cell c: exact where the
  /// last D* Lite search settled it, ∞ where it did not (NavFn's point
  /// potential). While increases are deferred it is of field_costs(), a lower
  /// bound on the current costs'. Throws std::out_of_range outside the map.
  double potential(Cell c) const;
  /// The current costs: every change applied; paths are optimal on these.
  const Costmap& costs() const { return deferred_.costs(); }
  /// The costs the field is consistent with (costs() but for deferred increases).
  const Costmap& field_costs() const { return field_.costs(); }

 private:
  GridPath plan_from_scratch(const Costmap& map, Cell start, Cell goal, const SearchLimits& limits) override;
  /// Keeps the field's path for the guided search (which alone looks it up).
  void keep_field_path();

  dstar::ExactCosts exact_;
  // The per-cell state of the searches on grid_search.hpp's core, one at a
  // time: the field's first search (handed over to the field as it ends),
  // then the guided searches.
  GridSearchState<dstar::Value> search_state_;
  dstar::Field field_;
  dstar::DeferredChanges deferred_;
  dstar::FieldPathCache field_path_;
  dstar::GuidedSearch guided_;
  dstar::CellFlags cell_flags_;                 // DeferredChanges' and FieldPathCache's flags per cell
  std::vector<std::uint32_t> field_path_hits_;  // apply()'s changes on cells of the kept path
  bool guided_enabled_ = true, guided_next_ = false, guided_answer_ = false;
  bool field_repair_next_ = false;  // apply() fed the field lowered costs: repair() repairs it first
  bool planned_ = false;
  double field_margin_ = 0.0;
  Cell request_start_;
};

}  // namespace alphanav::planner_core
