#include "alphanav/planner_core/planner.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace alphanav::planner_core {

const char* error_code_name(ErrorCode code) {
  switch (code) {
    case ErrorCode::kNone:
      return "none";
    case ErrorCode::kStartOutsideMap:
      return "start_outside_map";
    case ErrorCode::kGoalOutsideMap:
      return "goal_outside_map";
    case ErrorCode::kStartOccupied:
      return "start_occupied";
    case ErrorCode::kGoalOccupied:
      return "goal_occupied";
    case ErrorCode::kNoPath:
      return "no_path";
    case ErrorCode::kTimeout:
      return "timeout";
    case ErrorCode::kInvalidMap:
      return "invalid_map";
    case ErrorCode::kCancelled:
      return "cancelled";
  }
  return "unknown";
}

const char* algorithm_name(Algorithm a) {
  switch (a) {
    case Algorithm::kDStarLite:
      return "dstar_lite";
    case Algorithm::kAStar:
      return "astar";
    case Algorithm::kDijkstra:
      return "dijkstra";
  }
  return "unknown";
}

Algorithm parse_algorithm(const std::string& text) {
  if (text == "dstar_lite") return Algorithm::kDStarLite;
  if (text == "astar") return Algorithm::kAStar;
  if (text == "dijkstra") return Algorithm::kDijkstra;
  throw std::invalid_argument("unknown algorithm '" + text + "' (expected dstar_lite, astar or dijkstra)");
}

double GridPath::length_cells() const {
  double len = 0.0;
  for (std::size_t i = 1; i < cells.size(); ++i)
    len += (cells[i].x != cells[i - 1].x && cells[i].y != cells[i - 1].y) ? kSqrt2 : 1.0;
  return len;
}

namespace {
std::string cell_text(Cell c) {
  return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
}
}  // namespace

void Planner::check_request(const Costmap& map, Cell start, Cell goal) const {
  if (map.width <= 0 || map.height <= 0 || map.size() != static_cast<std::size_t>(map.width) * map.height)
    throw InvalidMap("costmap is empty or its data does not match " + std::to_string(map.width) + "x" +
                     std::to_string(map.height));
  if (map.size() >= (std::size_t{1} << 31)) throw InvalidMap("costmap too large (more than 2^31 cells)");
  if (!map.contains(start))
    throw StartOutsideMap("start cell " + cell_text(start) + " is outside the " + std::to_string(map.width) + "x" +
                          std::to_string(map.height) + " map");
  if (!map.contains(goal))
    throw GoalOutsideMap("goal cell " + cell_text(goal) + " is outside the " + std::to_string(map.width) + "x" +
                         std::to_string(map.height) + " map");
  if (weights_[map.at(start)] == INFINITY) {
    // A robot in an obstacle may drive out of it, but only into a free cell.
    bool can_leave = false;
    for (int dy = -1; dy <= 1 && !can_leave; ++dy)
      for (int dx = -1; dx <= 1 && !can_leave; ++dx) {
        const Cell n{start.x + dx, start.y + dy};
        can_leave = (dx != 0 || dy != 0) && map.contains(n) && weights_[map.at(n)] != INFINITY;
      }
    if (!can_leave)
      throw StartOccupied("start cell " + cell_text(start) + " has cost " + std::to_string(map.at(start)) +
                          " and no traversable neighbour to leave it by");
  }
  if (weights_[map.at(goal)] == INFINITY)
    throw GoalOccupied("goal cell " + cell_text(goal) + " has cost " + std::to_string(map.at(goal)) +
                       " (not traversable)");
}

double path_cost(const Costmap& map, const CostModel& model, const std::vector<Cell>& path) {
  const auto w = model.weights();
  double total = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Cell a = path[i - 1], b = path[i];
    const int dx = b.x - a.x, dy = b.y - a.y;
    if (!map.contains(a) || !map.contains(b) || std::abs(dx) > 1 || std::abs(dy) > 1 || (dx == 0 && dy == 0))
      return INFINITY;
    const double wb = w[map.at(b)];
    if (wb == INFINITY) return INFINITY;
    if (dx != 0 && dy != 0) {
      if (w[map.at({a.x + dx, a.y})] == INFINITY || w[map.at({a.x, a.y + dy})] == INFINITY) return INFINITY;
      total += kSqrt2 * wb;
    } else {
      total += wb;
    }
  }
  return total;
}

Cell resolve_goal(const Costmap& map, const CostModel& model, Cell goal, double tolerance_cells,
                  const SearchLimits& limits) {
  const auto w = model.weights();
  if (map.contains(goal) && w[map.at(goal)] != INFINITY) return goal;
  if (!(tolerance_cells >= 0))
    throw std::invalid_argument("goal tolerance must be a number >= 0 cells, not " + std::to_string(tolerance_cells));
  const SearchBudget budget(limits);
  // No cell of the map is farther from the goal than this ring [cells]: a larger tolerance scans nothing more.
  const long long reach = std::max({static_cast<long long>(goal.x), static_cast<long long>(map.width) - 1 - goal.x,
                                    static_cast<long long>(goal.y), static_cast<long long>(map.height) - 1 - goal.y});
  const int r_max = static_cast<int>(std::min<double>(std::floor(tolerance_cells), static_cast<double>(reach)));
  double best = INFINITY;
  Cell found = goal;
  const auto consider = [&](int x, int y) {
    const Cell c{x, y};
    if (!map.contains(c)) return;
    const double d = std::hypot(x - goal.x, y - goal.y);
    if (d > tolerance_cells || w[map.at(c)] == INFINITY) return;
    if (d < best || (d == best && (y < found.y || (y == found.y && x < found.x)))) {
      best = d;
      found = c;
    }
  };
  // Ring r holds the cells at Chebyshev distance r, Euclidean distance in [r, r·√2]: once r passes the best
  // distance found, no later ring can hold a nearer cell.
  for (int r = 1; r <= r_max && r <= best; ++r) {
    budget.check_time();
    const int y0 = std::max(goal.y - r, 0), y1 = std::min(goal.y + r, map.height - 1);
    const int x0 = std::max(goal.x - r, 0), x1 = std::min(goal.x + r, map.width - 1);
    for (int y = y0; y <= y1; ++y) {
      if (y == goal.y - r || y == goal.y + r) {
        for (int x = x0; x <= x1; ++x) consider(x, y);
      } else {
        consider(goal.x - r, y);
        consider(goal.x + r, y);
      }
    }
  }
  if (best == INFINITY)
    throw GoalOccupied("goal cell " + cell_text(goal) + " is not traversable and no free cell lies within " +
                       std::to_string(tolerance_cells) + " cells of it");
  return found;
}

void SearchBudget::over_expansions() const {
  throw Timeout("search stopped after " + std::to_string(limits_.max_expansions) + " expansions");
}

void SearchBudget::check_time() const {
  if (limits_.cancel != nullptr && (*limits_.cancel)()) cancelled();
  if (limits_.max_seconds > 0.0 && std::chrono::steady_clock::now() > deadline_) over_time();
}

void SearchBudget::over_time() const {
  throw Timeout("search exceeded " + std::to_string(limits_.max_seconds) + " s");
}

void SearchBudget::cancelled() const {
  throw Cancelled("search cancelled");
}

}  // namespace alphanav::planner_core
