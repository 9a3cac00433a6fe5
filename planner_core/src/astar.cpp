#include "alphanav/planner_core/astar.hpp"

#include <cmath>

#include "alphanav/planner_core/grid_moves.hpp"

namespace alphanav::planner_core {

namespace {

// The grid as best_first_search sees it, in CostModel units: forward moves
// from the start to `goal`, f = g + h_scale · octile (h_scale 0: Dijkstra).
struct ForwardSpace {
  using Cost = double;
  static constexpr double kInfinity = INFINITY;
  detail::GridView view;
  Cell goal;
  std::uint32_t goal_index;
  double h_scale;
  int width() const { return view.width; }
  template <class F>
  void for_each_move(std::uint32_t u, int x, int y, F&& f) const {
    detail::for_each_successor(view, u, x, y, f);
  }
  double add(double g, double step) const { return g + step; }
  bool better(double a, double b) const { return a < b; }
  // Ties in f go to the larger g (deeper), which expands fewer cells.
  Key key(double g, std::uint32_t, int x, int y) const { return {g + h_scale * octile_length({x, y}, goal), -g}; }
  bool is_goal(std::uint32_t u, int, int) const { return u == goal_index; }
};

// Backward from the goal, every vertex (no goal, no heuristic): Dijkstra.
struct BackwardSpace {
  using Cost = double;
  static constexpr double kInfinity = INFINITY;
  detail::GridView view;
  int width() const { return view.width; }
  template <class F>
  void for_each_move(std::uint32_t u, int x, int y, F&& f) const {
    detail::for_each_predecessor(view, u, x, y, f);
  }
  double add(double g, double step) const { return g + step; }
  bool better(double a, double b) const { return a < b; }
  Key key(double g, std::uint32_t, int, int) const { return {g, 0.0}; }
  bool is_goal(std::uint32_t, int, int) const { return false; }
};

}  // namespace

AStarPlanner::AStarPlanner(CostModel model, bool use_heuristic) : Planner(model), use_heuristic_(use_heuristic) {}

GridPath AStarPlanner::plan_from_scratch(const Costmap& map, Cell start, Cell goal, const SearchLimits& limits) {
  check_request(map, start, goal);
  stats_ = {};
  search_.prepare(map.size(), INFINITY);
  const auto s = static_cast<std::uint32_t>(map.index(start));
  const auto t = static_cast<std::uint32_t>(map.index(goal));
  ForwardSpace space{
      {map.cells.data(), weights_.data(), map.width, map.height}, goal, t, use_heuristic_ ? model_.neutral_cost : 0.0};
  const SearchBudget budget(limits);
  if (best_first_search(space, search_, s, start.x, start.y, budget, stats_) == kNoGoal)
    throw NoPath("no path from (" + std::to_string(start.x) + ", " + std::to_string(start.y) + ") to (" +
                 std::to_string(goal.x) + ", " + std::to_string(goal.y) + ")");
  GridPath path;
  path.cost = search_.node(t).g;
  search_.append_path(s, t, map.width, path.cells);
  return path;
}

std::vector<double> cost_to_goal(const Costmap& map, const CostModel& model, Cell goal) {
  const auto weights = model.weights();
  BackwardSpace space{{map.cells.data(), weights.data(), map.width, map.height}};
  GridSearchState<double> search;
  search.prepare(map.size(), INFINITY);
  SearchStats stats;
  best_first_search(space, search, static_cast<std::uint32_t>(map.index(goal)), goal.x, goal.y,
                    SearchBudget(SearchLimits{}), stats);
  std::vector<double> g(map.size(), INFINITY);
  for (std::uint32_t i = 0; i < g.size(); ++i)
    if (search.reached(i)) g[i] = search.node(i).g;
  return g;
}

}  // namespace alphanav::planner_core
