// D* Lite's guided search: its answer to a change that only raised costs.
//
// Such a change leaves the field's cost-to-goal a lower bound on the new one,
// and a consistent one (Adaptive A*'s observation, Koenig & Likhachev 2005).
// It is not fed to the field at all (DeferredChanges keeps it): a forward A*
// from the robot on the current costs, with the field as its heuristic, finds
// the optimal path, and stops at the first vertex whose field path to the
// goal no change touched.
//
// Let g* be the exact cost-to-goal on the field's costs and s, km the
// start and km its keys are measured with. The heuristic of a vertex u is
//
//   g(u)                                   if u is consistent and keyed below
//                                          the open list's top key: then g(u) = g*(u)
//   max(octile(u, goal), top.k1 − h(s, u) − km)   otherwise
//
// Why exact: were g(u) ≠ g*(u) with key(u) < top, following either rhs's
// argmin (g too low) or an optimal path (g too high) from u reaches an
// inconsistent vertex keyed at most key(u), below every key in the open list,
// which holds every inconsistent vertex: a contradiction. The same argument
// shows that a vertex with g*(u) + h(s, u) + km < top.k1 passes that test, so
// the second line is a lower bound on g*(u) wherever it is used.
//
// Why consistent (so A* closes each vertex once): between exact vertices it
// is g*, consistent; elsewhere a max of two consistent functions (h(s, ·) is
// octile, never more than a step costs); from an exact u to a v that is not,
// g*(u) ≤ top.k1 − h(s, u) − km ≤ top.k1 − h(s, v) − km + c(u, v); from such
// a v to an exact u it never exceeds g*(v) ≤ c(v, u) + g*(u). Costs that only
// rose since keep every g* a lower bound and every step at least as dear, so
// all of this holds on the current costs, and the search is exact there.
//
// It stops at the first popped vertex that is exact and whose field path to
#pragma once

#include <cstdint>
#include <vector>

#include "alphanav/planner_core/dstar_lite/deferred_changes.hpp"
#include "alphanav/planner_core/dstar_lite/exact_costs.hpp"
#include "alphanav/planner_core/dstar_lite/field.hpp"
#include "alphanav/planner_core/dstar_lite/field_path.hpp"
#include "alphanav/planner_core/grid_search.hpp"

namespace alphanav::planner_core::dstar {

class GuidedSearch {
 public:
  /// `state`: the per-cell search state, shared with other searches that
  /// never run during one of these (D* Lite's first search).
  GuidedSearch(const ExactCosts& exact, GridSearchState<Value>& state) : exact_(exact), state_(state) {}
  /// The optimal path from `start` to the field's goal on deferred.costs(),
  /// given that those only rose from field.costs(); `path_cache` kept for the
  /// field's current version. Counts in `stats`; throws NoPath, Timeout (past
  /// `limits`). path() is then the answer, or empty.
  void search(const Field& field, const DeferredChanges& deferred, const FieldPathCache& path_cache, Cell start,
              const SearchLimits& limits, SearchStats& stats);
  const GridPath& path() const { return path_; }
  void clear_path() { path_.cells.clear(); }

 private:
  struct Space;
  /// Whether the field's path from the exact vertex s reaches the goal over
  /// cells no deferred change touched (then it is optimal on the current
  /// costs too); leaves the walk it made in chain_, and caches the answer
  /// for every vertex on it.
  bool intact(const Field& field, const DeferredChanges& deferred, const FieldPathCache& path_cache, std::uint32_t s,
              int x, int y);

  ExactCosts exact_;
  GridSearchState<Value>& state_;  // g from the request's start, on the current costs
  std::vector<std::uint32_t> chain_;
  GridPath path_;
  GridPath found_;  // the answer while it is built (its storage reused)
};

}  // namespace alphanav::planner_core::dstar
