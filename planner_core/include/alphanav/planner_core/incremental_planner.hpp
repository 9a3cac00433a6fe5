// A planner that keeps its search between requests and repairs it after cost
// changes and start moves, instead of searching anew (D* Lite). What the
// replanning policy sees of one:
//
//   plan(map, start, goal, limits)       from scratch; keeps the search
//   apply(changes, new_start)            records what changed since
//   repair(limits)                       brings the answer up to date
//   path()                               the answer, from the current start
//
// apply() and repair() are separate so a caller can time them, and give the
// repair a budget that depends on which repair it will be (next_repair_guided).
#pragma once

#include <cstdint>
#include <vector>

#include "alphanav/planner_core/planner.hpp"

namespace alphanav::planner_core {

/// A cell whose cost changed: its index (y · width + x) and its new cost.
struct CellChange {
  std::uint32_t index;
  std::uint8_t cost;
};

class IncrementalPlanner : public Planner {
 public:
  /// Records `changes` (new costs, on the map of the last plan()) and the
  /// start's move; requires a previous plan(). Throws NoPath (no plan yet),
  /// StartOutsideMap, GoalOccupied (the goal cell is now blocked: the changes
  /// stay recorded, and a later apply() builds on them).
  virtual void apply(const std::vector<CellChange>& changes, Cell new_start) = 0;
  /// Whether the repair() after the last apply() will be a guided search: a
  /// forward search on the kept one, which it leaves as it was (D* Lite's
  /// answer to changes that only raised costs); else the kept search is repaired.
  virtual bool next_repair_guided() const = 0;
  /// Searches after apply(), within `limits` (this repair's only). Throws
  /// NoPath, Timeout; stats() counts this repair. After a Timeout the next
  /// apply() and repair() go on from where it stopped.
  virtual void repair(const SearchLimits& limits) = 0;
  /// Whether the last repair() was a guided search.
  virtual bool last_repair_guided() const = 0;
  /// The path from the current start that the last plan() or repair() found,
  /// optimal on the current costs (every change applied); throws NoPath.
  virtual GridPath path() const = 0;

  /// apply(), repair(limits), path().
  GridPath update(const std::vector<CellChange>& changes, Cell new_start, const SearchLimits& limits = {}) {
    apply(changes, new_start);
    repair(limits);
    return path();
  }

 protected:
  using Planner::Planner;
};

}  // namespace alphanav::planner_core
