// One interface for every grid planner. A planner is exact: the returned
// path's cost is the optimum of the CostModel on the map it was given.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "alphanav/planner_core/cost_model.hpp"
#include "alphanav/planner_core/costmap.hpp"
#include "alphanav/planner_core/errors.hpp"

namespace alphanav::planner_core {

struct GridPath {
  std::vector<Cell> cells;  ///< start first, goal last
  double cost = 0.0;        ///< in CostModel units (neutral_cost per free cell length)
  /// Length [cells] (1 per cardinal, √2 per diagonal step).
  double length_cells() const;
};

struct SearchStats {
  std::size_t expanded = 0;  ///< vertices popped and expanded
  std::size_t updated = 0;   ///< vertex (key/value) updates
};

/// Whether to stop a search now (SearchLimits::cancel).
using CancelCheck = std::function<bool()>;

struct SearchLimits {
  std::size_t max_expansions = 0;  ///< 0: no cap
  double max_seconds = 0.0;        ///< [s] 0: no deadline
  /// When set, asked at each clock check (the search's start, then once per
  /// 1024 expansions); true stops the search with Cancelled: how a node that
  /// is stopping, or a goal canceled mid-plan, ends a search instead of
  /// waiting for it. The caller owns it for the search's duration.
  const CancelCheck* cancel = nullptr;
};

/// One search's limits while it runs, the deadline fixed at construction.
class SearchBudget {
 public:
  explicit SearchBudget(const SearchLimits& limits)
      : limits_(limits),
        deadline_(std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                         std::chrono::duration<double>(limits.max_seconds))) {}
  /// Throws Timeout past either limit, given this search's expansions so
  /// far. The clock is read once per 1024 of them: a call per expansion.
  void check(std::size_t expanded) const {
    if (limits_.max_expansions != 0 && expanded > limits_.max_expansions) over_expansions();
    if ((expanded & 1023) == 0) check_time();
  }
  /// Throws Cancelled once the cancel check says so, Timeout past the deadline
  /// (reads the clock). Out of line: the searches' loops inline check() only.
  void check_time() const;

 private:
  [[noreturn]] void over_expansions() const;
  [[noreturn]] void over_time() const;
  [[noreturn]] void cancelled() const;
  SearchLimits limits_;
  std::chrono::steady_clock::time_point deadline_;
};

enum class Algorithm { kDStarLite, kAStar, kDijkstra };
const char* algorithm_name(Algorithm a);
/// Parses "dstar_lite" | "astar" | "dijkstra"; throws std::invalid_argument naming the value.
Algorithm parse_algorithm(const std::string& text);

class Planner {
 public:
  virtual ~Planner() = default;
  virtual Algorithm algorithm() const = 0;
  /// Plans from scratch on `map`, within `limits` (this search's only: a
  /// planner keeps no limits between calls). Throws StartOutsideMap,
  /// GoalOutsideMap, StartOccupied (start in an obstacle with no free
  /// neighbour to leave by), GoalOccupied (goal cell not traversable), NoPath,
  /// Timeout (past `limits`).
  GridPath plan(const Costmap& map, Cell start, Cell goal, const SearchLimits& limits = {}) {
    return plan_from_scratch(map, start, goal, limits);
  }
  /// The last search's counts.
  const SearchStats& stats() const { return stats_; }
  const CostModel& model() const { return model_; }

 protected:
  explicit Planner(CostModel model) : model_(model), weights_(model.weights()) {}
  /// plan(), as each planner implements it.
  virtual GridPath plan_from_scratch(const Costmap& map, Cell start, Cell goal, const SearchLimits& limits) = 0;
  /// Common argument checks; the start may be in an obstacle (it can be left).
  void check_request(const Costmap& map, Cell start, Cell goal) const;
  CostModel model_;
  std::array<double, 256> weights_;
  SearchStats stats_;
};

/// Sum of step costs of `path` on `map` (infinity if a step is illegal:
/// not a neighbour, into a blocked cell, or cutting a corner).
double path_cost(const Costmap& map, const CostModel& model, const std::vector<Cell>& path);

/// Nearest traversable cell to `goal` within `tolerance_cells` (Euclidean,
/// centre to centre), preferring `goal` itself; throws GoalOccupied if none.
/// The scan goes outward ring by ring, stops at the first ring that cannot
/// hold a nearer cell and never leaves the map, so any tolerance costs at most
/// one pass over the map; `limits`' deadline and cancel flag are checked per
/// ring (Timeout). A tie goes to the first cell in row-major order.
Cell resolve_goal(const Costmap& map, const CostModel& model, Cell goal, double tolerance_cells,
                  const SearchLimits& limits = {});

}  // namespace alphanav::planner_core
