#include "alphanav/planner_core/dstar_lite.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "alphanav/planner_core/grid_moves.hpp"

namespace alphanav::planner_core {

namespace {
std::string cell_text(Cell c) {
  return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
}
}  // namespace

DStarLite::DStarLite(CostModel model) : Planner(model) {}

Key DStarLite::key(const Node& n, int x, int y) const {
  const double m = n.stamp == search_id_ ? std::min(n.g, n.rhs) : INFINITY;
  return {m + model_.heuristic(start_, {x, y}) + km_, m};
}

DStarLite::Node& DStarLite::touch(std::uint32_t s) {
  Node& n = nodes_[s];
  if (n.stamp != search_id_) {
    n.stamp = search_id_;
    n.g = INFINITY;
    n.rhs = INFINITY;
  }
  return n;
}

void DStarLite::update_vertex(std::uint32_t s, const Node& n, int x, int y) {
  ++stats_.updated;
  if (n.g != n.rhs)
    open_.push_or_update(s, key(n, x, y));
  else if (pos_[s] != IndexedHeap::kNotInHeap)
    open_.remove(s);
}

double DStarLite::min_successor(std::uint32_t s, int x, int y) const {
  const detail::GridView view{map_.cells.data(), weights_.data(), map_.width, map_.height};
  double best = INFINITY;
  detail::for_each_successor(view, s, x, y,
                             [&](std::uint32_t v, double c, int, int) { best = std::min(best, c + g(v)); });
  return best;
}

void DStarLite::compute_shortest_path() {
  const detail::GridView view{map_.cells.data(), weights_.data(), map_.width, map_.height};
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                             std::chrono::duration<double>(limits_.max_seconds));
  const std::size_t first = stats_.expanded;
  const auto W = static_cast<std::uint32_t>(map_.width);
  // Keys are sums of irrational step costs, so a vertex on an optimal path
  // can round to a first key a few ulps above the start's. Processing every
  // vertex up to key(start) + a relative slack (and until the start itself is
  // consistent, not only "not overconsistent") keeps all of them exact, so
  // the argmin(c + g) walk of path() only ever meets consistent vertices.
  auto must_continue = [&] {
    if (open_.empty()) return false;
    const Node& s = nodes_[s_start_];
    if (rhs(s_start_) != g(s_start_)) return true;
    const Key ks = key(s, start_.x, start_.y);
    const double slack = 1e-9 * std::max(1.0, std::abs(ks.k1));
    return open_.top_key().k1 <= ks.k1 + slack;
  };
  while (must_continue()) {
    const std::uint32_t u = open_.top();
    const int ux = static_cast<int>(u % W), uy = static_cast<int>(u / W);
    Node& nu = nodes_[u];
    const Key k_old = open_.top_key();
    const Key k_new = key(nu, ux, uy);
    if (k_old < k_new) {
      open_.update(u, k_new);
      continue;
    }
    ++stats_.expanded;
    if (limits_.max_expansions != 0 && stats_.expanded - first > limits_.max_expansions)
      throw Timeout("search stopped after " + std::to_string(limits_.max_expansions) + " expansions");
    if (limits_.max_seconds > 0.0 && (stats_.expanded & 1023) == 0 && std::chrono::steady_clock::now() > deadline)
      throw Timeout("search exceeded " + std::to_string(limits_.max_seconds) + " s");
    if (nu.g > nu.rhs) {  // overconsistent: settle it, as Dijkstra would
      nu.g = nu.rhs;
      open_.remove(u);
      const double gu = nu.g;
      detail::for_each_predecessor(view, u, ux, uy, [&](std::uint32_t p, double c, int px, int py) {
        if (p == s_goal_) return;
        Node& np = touch(p);
        const double via = c + gu;
        if (via < np.rhs) {
          np.rhs = via;
          update_vertex(p, np, px, py);
        }
      });
    } else {  // underconsistent: its cost went up; re-derive what leaned on it
      const double g_old = nu.g;
      nu.g = INFINITY;
      detail::for_each_predecessor(view, u, ux, uy, [&](std::uint32_t p, double c, int px, int py) {
        if (p == s_goal_) return;
        Node& np = touch(p);
        if (np.rhs == c + g_old) {
          np.rhs = min_successor(p, px, py);
          update_vertex(p, np, px, py);
        }
      });
      if (u != s_goal_) nu.rhs = min_successor(u, ux, uy);
      update_vertex(u, nu, ux, uy);
    }
  }
}

GridPath DStarLite::plan(const Costmap& map, Cell start, Cell goal) {
  check_request(map, start, goal);
  stats_ = {};
  if (nodes_.size() != map.size()) {
    open_.clear();
    nodes_.assign(map.size(), Node{INFINITY, INFINITY, 0});
    pos_.assign(map.size(), IndexedHeap::kNotInHeap);
    open_.rebind({pos_.data(), 1});
    mark_.assign(map.size(), 0);
    search_id_ = 0;
    mark_id_ = 0;
  }
  open_.clear();
  map_ = map;
  if (++search_id_ == 0) {
    for (auto& n : nodes_) n.stamp = 0;
    search_id_ = 1;
  }
  start_ = last_ = start;
  goal_ = goal;
  s_start_ = static_cast<std::uint32_t>(map_.index(start));
  s_goal_ = static_cast<std::uint32_t>(map_.index(goal));
  km_ = 0.0;
  planned_ = true;
  Node& ng = touch(s_goal_);
  ng.rhs = 0.0;
  open_.push(s_goal_, key(ng, goal.x, goal.y));
  compute_shortest_path();
  return path();
}

GridPath DStarLite::update(const std::vector<CellChange>& changes, Cell new_start) {
  apply(changes, new_start);
  compute_shortest_path();
  return path();
}

void DStarLite::apply(const std::vector<CellChange>& changes, Cell new_start) {
  if (!planned_) throw NoPath("D* Lite update() before plan()");
  if (!map_.contains(new_start)) throw StartOutsideMap("start cell " + cell_text(new_start) + " is outside the map");
  stats_ = {};
  km_ += model_.heuristic(last_, new_start);
  last_ = new_start;
  start_ = new_start;
  s_start_ = static_cast<std::uint32_t>(map_.index(new_start));

  // A cell's cost enters every edge into it and, through the corner rule,
  // every diagonal past it: all of those start at one of its 8 neighbours.
  if (++mark_id_ == 0) {
    std::fill(mark_.begin(), mark_.end(), 0);
    mark_id_ = 1;
  }
  affected_.clear();
  for (const auto& ch : changes) map_.cells[ch.index] = ch.cost;
  for (const auto& ch : changes)
    detail::for_each_neighbour(map_.width, map_.height, ch.index, [&](std::uint32_t n) {
      if (mark_[n] != mark_id_) {
        mark_[n] = mark_id_;
        affected_.push_back(n);
      }
    });
  const auto W = static_cast<std::uint32_t>(map_.width);
  for (const std::uint32_t u : affected_) {
    if (u == s_goal_) continue;
    const int ux = static_cast<int>(u % W), uy = static_cast<int>(u / W);
    Node& n = touch(u);
    n.rhs = min_successor(u, ux, uy);
    update_vertex(u, n, ux, uy);
  }
  if (weights_[map_.cells[s_goal_]] == INFINITY)
    throw GoalOccupied("the goal cell became blocked (cost " + std::to_string(map_.cells[s_goal_]) + ")");
}

GridPath DStarLite::path() const {
  if (g(s_start_) == INFINITY) throw NoPath("no path from " + cell_text(start_) + " to " + cell_text(goal_));
  const detail::GridView view{map_.cells.data(), weights_.data(), map_.width, map_.height};
  GridPath out;
  std::uint32_t s = s_start_;
  int x = start_.x, y = start_.y;
  out.cells.push_back(start_);
  const std::size_t max_steps = map_.size();
  for (std::size_t step = 0; s != s_goal_; ++step) {
    if (step >= max_steps) throw NoPath("path extraction did not reach the goal (inconsistent search)");
    double best = INFINITY, best_c = 0.0;
    std::uint32_t next = s;
    int nx = x, ny = y;
    detail::for_each_successor(view, s, x, y, [&](std::uint32_t v, double c, int vx, int vy) {
      const double total = c + g(v);
      if (total < best) {
        best = total;
        best_c = c;
        next = v;
        nx = vx;
        ny = vy;
      }
    });
    if (best == INFINITY) throw NoPath("no path from " + cell_text(start_) + " to " + cell_text(goal_));
    out.cost += best_c;
    s = next;
    x = nx;
    y = ny;
    out.cells.push_back({x, y});
  }
  return out;
}

}  // namespace alphanav::planner_core
