// A* (octile heuristic × neutral_cost) and Dijkstra (no heuristic) from start
// to goal. State is stamped per search, so a request costs O(cells touched).
#pragma once

#include <vector>

#include "alphanav/planner_core/grid_search.hpp"
#include "alphanav/planner_core/planner.hpp"

namespace alphanav::planner_core {

class AStarPlanner : public Planner {
 public:
  /// use_heuristic = false gives Dijkstra.
  explicit AStarPlanner(CostModel model = {}, bool use_heuristic = true);
  Algorithm algorithm() const override { return use_heuristic_ ? Algorithm::kAStar : Algorithm::kDijkstra; }

 private:
  GridPath plan_from_scratch(const Costmap& map, Cell start, Cell goal, const SearchLimits& limits) override;
  bool use_heuristic_;
  GridSearchState<double> search_;
};

/// Backward Dijkstra from `goal` over the whole map: cost-to-goal of every
/// cell (infinity where unreachable). The reference the tests compare against.
std::vector<double> cost_to_goal(const Costmap& map, const CostModel& model, Cell goal);

}  // namespace alphanav::planner_core
