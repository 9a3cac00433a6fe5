#include "alphanav/planner_core/dstar_lite.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "alphanav/planner_core/grid_moves.hpp"

namespace alphanav::planner_core {

DStarLite::DStarLite(CostModel model) : Planner(model) {}

Key DStarLite::key(std::uint32_t s) const {
  const double m = std::min(g(s), rhs(s));
  const auto W = static_cast<std::uint32_t>(map_.width);
  const Cell c{static_cast<int>(s % W), static_cast<int>(s / W)};
  return {m + model_.heuristic(start_, c) + km_, m};
}

void DStarLite::touch(std::uint32_t s) {
  if (stamp_[s] != search_id_) {
    stamp_[s] = search_id_;
    g_[s] = INFINITY;
    rhs_[s] = INFINITY;
  }
}

void DStarLite::update_vertex(std::uint32_t s) {
  ++stats_.updated;
  const bool inconsistent = g(s) != rhs(s);
  if (inconsistent)
    open_.push_or_update(s, key(s));
  else if (open_.contains(s))
    open_.remove(s);
}

double DStarLite::min_successor(std::uint32_t s) const {
  const detail::GridView view{map_.cells.data(), weights_.data(), map_.width, map_.height};
  double best = INFINITY;
  detail::for_each_successor(view, s, [&](std::uint32_t v, double c) { best = std::min(best, c + g(v)); });
  return best;
}

void DStarLite::compute_shortest_path() {
  const detail::GridView view{map_.cells.data(), weights_.data(), map_.width, map_.height};
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                             std::chrono::duration<double>(limits_.max_seconds));
  const std::size_t first = stats_.expanded;
  // Keys are sums of irrational step costs, so a vertex on an optimal path
  // can round to a first key a few ulps above the start's. Processing every
  // vertex up to key(start) + a relative slack (and until the start itself is
  // consistent, not only "not overconsistent") keeps all of them exact, so
  // the argmin(c + g) walk of path() only ever meets consistent vertices.
  auto must_continue = [&] {
    if (open_.empty()) return false;
    if (rhs(s_start_) != g(s_start_)) return true;
    const Key ks = key(s_start_);
    const double slack = 1e-9 * std::max(1.0, std::abs(ks.k1));
    return open_.top_key().k1 <= ks.k1 + slack;
  };
  while (must_continue()) {
    const std::uint32_t u = open_.top();
    const Key k_old = open_.top_key();
    const Key k_new = key(u);
    if (k_old < k_new) {
      open_.update(u, k_new);
      continue;
    }
    ++stats_.expanded;
    if (limits_.max_expansions != 0 && stats_.expanded - first > limits_.max_expansions)
      throw Timeout("search stopped after " + std::to_string(limits_.max_expansions) + " expansions");
    if (limits_.max_seconds > 0.0 && (stats_.expanded & 1023) == 0 && std::chrono::steady_clock::now() > deadline)
      throw Timeout("search exceeded " + std::to_string(limits_.max_seconds) + " s");
    if (g(u) > rhs(u)) {
      g_[u] = rhs_[u];
      open_.remove(u);
      const double gu = g_[u];
      detail::for_each_predecessor(view, u, [&](std::uint32_t p, double c) {
        if (p == s_goal_) return;
        touch(p);
        const double via = c + gu;
        if (via < rhs_[p]) {
          rhs_[p] = via;
          update_vertex(p);
        }
      });
    } else {
      const double g_old = g_[u];
      g_[u] = INFINITY;
      detail::for_each_predecessor(view, u, [&](std::uint32_t p, double c) {
        if (p == s_goal_) return;
        touch(p);
        if (rhs_[p] == c + g_old) rhs_[p] = min_successor(p);
        update_vertex(p);
      });
      if (u != s_goal_) rhs_[u] = min_successor(u);
      update_vertex(u);
    }
  }
}

GridPath DStarLite::plan(const Costmap& map, Cell start, Cell goal) {
  check_request(map, start, goal);
  stats_ = {};
  if (map_.size() != map.size()) {
    open_.clear();
    g_.assign(map.size(), INFINITY);
    rhs_.assign(map.size(), INFINITY);
    stamp_.assign(map.size(), 0);
    pos_.assign(map.size(), IndexedHeap::kNotInHeap);
    mark_.assign(map.size(), 0);
    search_id_ = 0;
    mark_id_ = 0;
  }
  open_.clear();
  map_ = map;
  if (++search_id_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    search_id_ = 1;
  }
  start_ = last_ = start;
  goal_ = goal;
  s_start_ = static_cast<std::uint32_t>(map_.index(start));
  s_goal_ = static_cast<std::uint32_t>(map_.index(goal));
  km_ = 0.0;
  planned_ = true;
  touch(s_goal_);
  rhs_[s_goal_] = 0.0;
  open_.push(s_goal_, key(s_goal_));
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
  if (!map_.contains(new_start))
    throw StartOutsideMap("start cell (" + std::to_string(new_start.x) + ", " + std::to_string(new_start.y) +
                          ") is outside the map");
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
  for (const std::uint32_t u : affected_) {
    if (u == s_goal_) continue;
    touch(u);
    rhs_[u] = min_successor(u);
    update_vertex(u);
  }
  if (weights_[map_.cells[s_goal_]] == INFINITY)
    throw GoalOccupied("the goal cell became blocked (cost " + std::to_string(map_.cells[s_goal_]) + ")");
}

GridPath DStarLite::path() const {
  if (g(s_start_) == INFINITY && rhs(s_start_) == INFINITY)
    throw NoPath("no path from (" + std::to_string(start_.x) + ", " + std::to_string(start_.y) + ") to (" +
                 std::to_string(goal_.x) + ", " + std::to_string(goal_.y) + ")");
  const detail::GridView view{map_.cells.data(), weights_.data(), map_.width, map_.height};
  GridPath out;
  std::uint32_t s = s_start_;
  out.cells.push_back(start_);
  const std::size_t max_steps = map_.size();
  for (std::size_t step = 0; s != s_goal_; ++step) {
    if (step >= max_steps) throw NoPath("path extraction did not reach the goal (inconsistent search)");
    double best = INFINITY, best_c = 0.0;
    std::uint32_t next = s;
    detail::for_each_successor(view, s, [&](std::uint32_t v, double c) {
      const double total = c + g(v);
      if (total < best) {
        best = total;
        best_c = c;
        next = v;
      }
    });
    if (best == INFINITY)
      throw NoPath("no path from (" + std::to_string(start_.x) + ", " + std::to_string(start_.y) + ") to (" +
                   std::to_string(goal_.x) + ", " + std::to_string(goal_.y) + ")");
    out.cost += best_c;
    s = next;
    out.cells.push_back(map_.cell_of(s));
  }
  return out;
}

}  // namespace alphanav::planner_core
