#include "alphanav/planner_core/astar.hpp"

#include <algorithm>
#include <cmath>

#include "alphanav/planner_core/grid_moves.hpp"

namespace alphanav::planner_core {

AStarPlanner::AStarPlanner(CostModel model, bool use_heuristic) : Planner(model), use_heuristic_(use_heuristic) {}

void AStarPlanner::prepare(std::size_t cells) {
  if (g_.size() != cells) {
    open_.clear();
    g_.assign(cells, INFINITY);
    parent_.assign(cells, 0);
    stamp_.assign(cells, 0);
    pos_.assign(cells, IndexedHeap::kNotInHeap);
    open_.rebind({pos_.data(), 1});
    closed_.assign(cells, 0);
    search_id_ = 0;
  }
  open_.clear();
  if (++search_id_ == 0) {  // wrapped: stamps are ambiguous, clear once
    std::fill(stamp_.begin(), stamp_.end(), 0);
    search_id_ = 1;
  }
}

GridPath AStarPlanner::plan_from_scratch(const Costmap& map, Cell start, Cell goal, const SearchLimits& limits) {
  check_request(map, start, goal);
  stats_ = {};
  prepare(map.size());
  const detail::GridView view{map.cells.data(), weights_.data(), map.width, map.height};
  const auto W = static_cast<std::uint32_t>(map.width);
  const std::uint32_t s = static_cast<std::uint32_t>(map.index(start));
  const std::uint32_t t = static_cast<std::uint32_t>(map.index(goal));
  const double hn = use_heuristic_ ? model_.neutral_cost : 0.0;
  auto h = [&](std::uint32_t i) {
    const int dx = std::abs(static_cast<int>(i % W) - goal.x), dy = std::abs(static_cast<int>(i / W) - goal.y);
    const int mn = std::min(dx, dy), mx = std::max(dx, dy);
    return hn * ((mx - mn) + kSqrt2 * mn);
  };
  auto touch = [&](std::uint32_t i) {
    if (stamp_[i] != search_id_) {
      stamp_[i] = search_id_;
      g_[i] = INFINITY;
      closed_[i] = 0;
    }
  };
  const SearchBudget budget(limits);
  touch(s);
  g_[s] = 0.0;
  open_.push(s, {h(s), 0.0});
  while (!open_.empty()) {
    const std::uint32_t u = open_.pop();
    if (u == t) break;
    closed_[u] = 1;
    ++stats_.expanded;
    budget.check(stats_.expanded);
    const double gu = g_[u];
    detail::for_each_successor(view, u, [&](std::uint32_t v, double c) {
      touch(v);
      if (closed_[v]) return;
      const double gv = gu + c;
      if (gv < g_[v]) {
        g_[v] = gv;
        parent_[v] = u;
        ++stats_.updated;
        // Ties in f go to the larger g (deeper), which expands fewer cells.
        open_.push_or_update(v, {gv + h(v), -gv});
      }
    });
  }
  if (stamp_[t] != search_id_ || g_[t] == INFINITY)
    throw NoPath("no path from (" + std::to_string(start.x) + ", " + std::to_string(start.y) + ") to (" +
                 std::to_string(goal.x) + ", " + std::to_string(goal.y) + ")");
  GridPath path;
  path.cost = g_[t];
  for (std::uint32_t i = t;; i = parent_[i]) {
    path.cells.push_back(map.cell_of(i));
    if (i == s) break;
  }
  std::reverse(path.cells.begin(), path.cells.end());
  return path;
}

std::vector<double> cost_to_goal(const Costmap& map, const CostModel& model, Cell goal) {
  const auto weights = model.weights();
  const detail::GridView view{map.cells.data(), weights.data(), map.width, map.height};
  std::vector<double> g(map.size(), INFINITY);
  std::vector<std::int32_t> pos(map.size(), IndexedHeap::kNotInHeap);
  std::vector<std::uint8_t> done(map.size(), 0);
  IndexedHeap heap({pos.data(), 1});
  const auto t = static_cast<std::uint32_t>(map.index(goal));
  g[t] = 0.0;
  heap.push(t, {0.0, 0.0});
  while (!heap.empty()) {
    const std::uint32_t u = heap.pop();
    done[u] = 1;
    detail::for_each_predecessor(view, u, [&](std::uint32_t p, double c) {
      if (done[p]) return;
      const double gp = g[u] + c;
      if (gp < g[p]) {
        g[p] = gp;
        heap.push_or_update(p, {gp, 0.0});
      }
    });
  }
  return g;
}

}  // namespace alphanav::planner_core
