#include "alphanav/planner_core/dstar_lite.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "alphanav/planner_core/grid_moves.hpp"
#include "dstar_lite_inline.hpp"

namespace alphanav::planner_core {

using dstar_detail::cell_text;

namespace {
// Largest step weight [1/scale units]: leaves room for ≥ 2048 steps of it.
constexpr std::uint32_t kMaxUnits = 1u << 20;

bool is_integer(double v) {
  return std::abs(v - std::round(v)) <= 1e-9 * std::max(1.0, std::abs(v));
}
}  // namespace

void DStarLite::set_field_margin(double margin) {
  if (!(margin >= 0.0 && margin <= 10.0))
    throw std::invalid_argument("D* Lite field_margin must be in [0, 10] (got " + std::to_string(margin) + ")");
  field_margin_ = margin;
}

DStarLite::DStarLite(CostModel model) : IncrementalPlanner(model) {
  int scale = 0;
  for (int s = 1; s <= 1000 && scale == 0; ++s)
    if (is_integer(s * model.neutral_cost) && is_integer(s * model.cost_factor)) scale = s;
  if (scale == 0)
    throw std::invalid_argument("D* Lite needs neutral_cost and cost_factor that are multiples of 1/1000 (got " +
                                std::to_string(model.neutral_cost) + " and " + std::to_string(model.cost_factor) + ")");
  scale_ = scale;
  const double neutral = std::round(scale * model.neutral_cost);
  const double factor = std::round(scale * model.cost_factor);
  if (neutral < 1.0) throw std::invalid_argument("D* Lite needs neutral_cost > 0");
  for (int c = 0; c < 256; ++c) {
    const double w = weights_[static_cast<std::size_t>(c)];
    double units = 0.0;
    if (w != INFINITY) {
      const int eff = c == cost::kUnknown ? cost::kInscribed : c;
      units = neutral + factor * eff;
      if (units > kMaxUnits)
        throw std::invalid_argument("D* Lite: step weight " + std::to_string(w) +
                                    " is too large for exact costs (neutral_cost + cost_factor·253 must be ≤ " +
                                    std::to_string(kMaxUnits / static_cast<std::uint32_t>(scale)) + ")");
    }
    units_[static_cast<std::size_t>(c)] = static_cast<std::uint32_t>(units);
  }
  neutral_units_ = static_cast<std::uint32_t>(neutral);
}

ALPHANAV_HOT DStarLite::Node& DStarLite::touch(std::uint32_t s) {
  Node& n = nodes_[s];
  if (n.stamp != search_id_) {
    n.stamp = search_id_;
    n.g = kInf;
    n.rhs = kInf;
  }
  return n;
}

ALPHANAV_HOT void DStarLite::update_vertex(std::uint32_t s, const Node& n, int x, int y) {
  ++stats_.updated;
  if (n.g != n.rhs)
    open_.push_or_update(s, key(n, x, y));
  else if (pos_[s] != IndexedHeap::kNotInHeap)
    open_.remove(s);
}

ALPHANAV_HOT DStarLite::Value DStarLite::min_successor(std::uint32_t s, int x, int y) const {
  const detail::GridView view{map_.cells.data(), weights_.data(), map_.width, map_.height};
  Value best = kInf;
  double best_v = INFINITY;
  detail::for_each_successor(view, s, x, y, [&](std::uint32_t v, double, int vx, int vy) {
    const Value gv = g(v);
    if (gv == kInf) return;
    const Value total = add(step(v, vx != x && vy != y), gv);
    const double tv = value(total);
    if (tv < best_v) {
      best_v = tv;
      best = total;
    }
  });
  return best;
}

double DStarLite::raise_bound() const {
  const Node& n = nodes_[s_start_];
  return n.stamp == search_id_ ? key(n, start_.x, start_.y).k1 : INFINITY;
}

void DStarLite::invalidate(std::uint32_t u, double bound) {
  const detail::GridView view{map_.cells.data(), weights_.data(), map_.width, map_.height};
  const auto W = static_cast<std::uint32_t>(map_.width);
  Node& nu = nodes_[u];
  raise_stack_.push_back({u, nu.g});
  invalidated_.push_back(u);
  nu.g = kInf;
  ++stats_.updated;
  while (!raise_stack_.empty()) {
    const auto [x, gx] = raise_stack_.back();
    raise_stack_.pop_back();
    const int xx = static_cast<int>(x % W), xy = static_cast<int>(x / W);
    detail::for_each_predecessor(view, x, xx, xy, [&](std::uint32_t p, double, int px, int py) {
      if (p == s_goal_) return;
      Node& np = touch(p);
      // Only a predecessor whose rhs came through x lost its support.
      const Value via_x = add(step(x, px != xx && py != xy), gx);
      if (np.rhs != via_x) return;
      np.rhs = min_successor(p, px, py);
      if (np.g != kInf && value(np.g) < value(np.rhs)) {
        if (key(np, px, py).k1 > bound) {  // out of focus: raised lazily, if ever
          update_vertex(p, np, px, py);
          return;
        }
        raise_stack_.push_back({p, np.g});
        invalidated_.push_back(p);
        np.g = kInf;
        ++stats_.updated;
      } else {
        update_vertex(p, np, px, py);
      }
    });
  }
}

void DStarLite::requeue_invalidated() {
  const auto W = static_cast<std::uint32_t>(map_.width);
  for (const std::uint32_t x : invalidated_) {
    Node& n = nodes_[x];
    const int xx = static_cast<int>(x % W), xy = static_cast<int>(x / W);
    if (x != s_goal_) n.rhs = min_successor(x, xx, xy);
    update_vertex(x, n, xx, xy);
  }
  invalidated_.clear();
}

void DStarLite::compute_shortest_path(const SearchLimits& limits, double settle_below_k1) {
  ++field_version_;
  const detail::GridView view{map_.cells.data(), weights_.data(), map_.width, map_.height};
  const SearchBudget budget(limits);
  const std::size_t first = stats_.expanded;
  const auto W = static_cast<std::uint32_t>(map_.width);
  auto must_continue = [&] {
    if (open_.empty()) return false;
    if (rhs(s_start_) != g(s_start_)) return true;
    if (open_.top_key().k1 < settle_below_k1) return true;
    return open_.top_key() < key(nodes_[s_start_], start_.x, start_.y);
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
    if (value(nu.g) > value(nu.rhs)) {  // overconsistent: settle it, as Dijkstra would
      ++stats_.expanded;
      // Checked once per settle (the clock once per 1024): stale-key pops and
      // lazy raises do not advance the count, so checking them would read the
      // clock on every such pop while the count sits on a multiple of 1024.
      budget.check(stats_.expanded - first);
      nu.g = nu.rhs;
      open_.remove(u);
      const Value gu = nu.g;
      detail::for_each_predecessor(view, u, ux, uy, [&](std::uint32_t p, double, int px, int py) {
        if (p == s_goal_) return;
        Node& np = touch(p);
        const Value via = add(step(u, px != ux && py != uy), gu);
        if (value(via) < value(np.rhs)) {
          np.rhs = via;
          update_vertex(p, np, px, py);
        }
      });
    } else {
      // Underconsistent: one apply() left for later, as its key was beyond the
      // start's then. Its subtree goes now, up to the start's key now.
      invalidate(u, raise_bound());
      requeue_invalidated();
    }
  }
}

GridPath DStarLite::plan_from_scratch(const Costmap& map, Cell start, Cell goal, const SearchLimits& limits) {
  check_request(map, start, goal);
  stats_ = {};
  ++field_version_;
  // Nothing of an earlier search that failed half-way is carried over: the
  // field, its queue and the raise's scratch lists start empty.
  planned_ = false;
  raise_stack_.clear();
  invalidated_.clear();
  if (nodes_.size() != map.size()) {
    open_.clear();
    nodes_.assign(map.size(), Node{kInf, kInf, 0});
    pos_.assign(map.size(), IndexedHeap::kNotInHeap);
    open_.rebind({pos_.data(), 1});
    mark_.assign(map.size(), 0);
    deferred_.clear();
    cell_flags_.assign(map.size(), 0);
    field_path_.marked.clear();
    field_path_.version = ~std::uint64_t{0};
    search_id_ = 0;
    mark_id_ = 0;
  }
  open_.clear();
  map_ = map;
  current_ = map;
  for (const std::uint32_t i : deferred_) cell_flags_[i] &= static_cast<std::uint8_t>(~kDeferred);
  deferred_.clear();
  guided_next_ = guided_answer_ = false;
  if (guided_enabled_) guided_.prepare(map.size(), kInf);  // allocated with the plan, not in the first repair
  if (++search_id_ == 0) {
    for (auto& n : nodes_) n.stamp = 0;
    search_id_ = 1;
  }
  start_ = last_ = request_start_ = start;
  goal_ = goal;
  s_start_ = static_cast<std::uint32_t>(map_.index(start));
  s_goal_ = static_cast<std::uint32_t>(map_.index(goal));
  km_a_ = km_b_ = 0;
  Node& ng = touch(s_goal_);
  ng.rhs = 0;
  open_.push(s_goal_, key(ng, goal.x, goal.y));
  compute_shortest_path(limits);
  const double start_k1 = key(nodes_[s_start_], start_.x, start_.y).k1;
  if (field_margin_ > 0.0 && start_k1 != INFINITY) {
    // On past the start, in key order: the ellipse of paths within the margin.
    compute_shortest_path(limits, (1.0 + field_margin_) * start_k1);
  }
  planned_ = true;    // a field to repair: a plan() that threw left none
  keep_field_path();  // the path, and what a guided search looks up later
  return path();
}

void DStarLite::repair(const SearchLimits& limits) {
  if (guided_next_) {
    guided_answer_ = true;
    guided_path_.cells.clear();  // path() says NoPath unless the search completes
    guided_search(limits);
  } else {
    compute_shortest_path(limits);
    keep_field_path();
  }
}

void DStarLite::apply(const std::vector<CellChange>& changes, Cell new_start) {
  if (!planned_) throw NoPath("D* Lite update() before plan()");
  if (!map_.contains(new_start)) throw StartOutsideMap("start cell " + cell_text(new_start) + " is outside the map");
  stats_ = {};
  guided_next_ = guided_answer_ = false;
  request_start_ = new_start;
  // Recorded before anything can throw: current_ and deferred_ stay in step.
  field_path_hits_.clear();
  // An event's changes are a box of rows: each row's lines in three arrays
  // are cold misses, which a prefetch some changes ahead overlaps.
  constexpr std::size_t kAhead = 48;
  for (std::size_t k = 0; k < changes.size(); ++k) {
    const CellChange& ch = changes[k];
    if (k + kAhead < changes.size()) {
      const std::uint32_t ahead = changes[k + kAhead].index;
      __builtin_prefetch(&current_.cells[ahead], 1);
      __builtin_prefetch(&map_.cells[ahead], 0);
      __builtin_prefetch(&cell_flags_[ahead], 1);
    }
    current_.cells[ch.index] = ch.cost;
    std::uint8_t& flags = cell_flags_[ch.index];
    if ((flags & kOnFieldPath) != 0) field_path_hits_.push_back(ch.index);
    if (ch.cost != map_.cells[ch.index] && (flags & kDeferred) == 0) {
      flags |= kDeferred;  // once: a cell that keeps changing is listed once
      deferred_.push_back(ch.index);
    }
  }
  // Before anything can throw too: a refused request's changes stay deferred,
  // and the kept path must know the steps they broke.
  note_field_path_changes();
  if (weights_[current_.cells[s_goal_]] == INFINITY)
    throw GoalOccupied("the goal cell became blocked (cost " + std::to_string(current_.cells[s_goal_]) + ")");
  if (guided_enabled_) {
    // Nothing cheaper than the field has it: the field stays a lower bound.
    guided_next_ = std::all_of(changes.begin(), changes.end(), [&](const CellChange& ch) {
      return weights_[current_.cells[ch.index]] >= weights_[map_.cells[ch.index]];
    });
    if (guided_next_) return;
  }
  // The field catches up with every deferred cell.
  ++field_version_;
  flush_.clear();
  for (const std::uint32_t i : deferred_) {
    cell_flags_[i] &= static_cast<std::uint8_t>(~kDeferred);
    if (map_.cells[i] == current_.cells[i]) continue;
    map_.cells[i] = current_.cells[i];
    flush_.push_back(i);
  }
  deferred_.clear();

  const Value moved = heuristic(last_, new_start);
  km_a_ += static_cast<std::int64_t>(moved & 0xffffffffu);
  km_b_ += static_cast<std::int64_t>(moved >> 32);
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
  for (const std::uint32_t c : flush_)
    detail::for_each_neighbour(map_.width, map_.height, c, [&](std::uint32_t n) {
      if (mark_[n] != mark_id_) {
        mark_[n] = mark_id_;
        affected_.push_back(n);
      }
    });
  const auto W = static_cast<std::uint32_t>(map_.width);
  // Vertices keyed beyond the start's key before the change are raised lazily
  // (queued underconsistent): the repair reaches them only if the start's cost
  // rises past them, and invalidating them now would be work out of focus.
  const double bound = raise_bound();
  for (const std::uint32_t u : affected_) {
    if (u == s_goal_) continue;
    const int ux = static_cast<int>(u % W), uy = static_cast<int>(u / W);
    Node& n = touch(u);
    n.rhs = min_successor(u, ux, uy);
    if (n.g != kInf && value(n.g) < value(n.rhs) && key(n, ux, uy).k1 <= bound)
      invalidate(u, bound);
    else
      update_vertex(u, n, ux, uy);
  }
  requeue_invalidated();
}

double DStarLite::potential(Cell c) const {
  if (!map_.contains(c)) throw std::out_of_range("cell " + cell_text(c) + " is outside the map");
  return value(g(static_cast<std::uint32_t>(map_.index(c)))) / scale_;
}

bool DStarLite::field_next(std::uint32_t s, int x, int y, std::uint32_t& v, int& vx, int& vy) const {
  const detail::GridView view{map_.cells.data(), weights_.data(), map_.width, map_.height};
  double best = INFINITY;
  detail::for_each_successor(view, s, x, y, [&](std::uint32_t n, double, int nx, int ny) {
    const double total = value(add(step(n, nx != x && ny != y), g(n)));
    if (total < best) {
      best = total;
      v = n;
      vx = nx;
      vy = ny;
    }
  });
  return best != INFINITY;
}

DStarLite::Value DStarLite::walk_field(std::uint32_t s, Cell c, std::vector<Cell>& out) const {
  const FieldPath& fp = field_path_;
  const bool cached = fp.version == field_version_ && !fp.cells.empty();
  Value walked = 0;
  for (std::size_t n = 0; s != s_goal_; ++n) {
    if (cached) {
      // The field's path from a vertex is a function of the field: from one
      // on the kept path on, it is the kept path.
      if (const auto it = fp.index.find(s); it != fp.index.end()) {
        out.insert(out.end(), fp.coords.begin() + it->second + 1, fp.coords.end());
        return add(walked, fp.rest[it->second]);
      }
    }
    std::uint32_t next = s;
    int nx = c.x, ny = c.y;
    if (n >= map_.size() || !field_next(s, c.x, c.y, next, nx, ny))
      throw NoPath("path extraction from " + cell_text(c) + " did not reach the goal (inconsistent search)");
    walked = add(walked, step(next, nx != c.x && ny != c.y));
    s = next;
    c = {nx, ny};
    out.push_back(c);
  }
  return walked;
}

GridPath DStarLite::path() const {
  if (guided_answer_) {
    if (guided_path_.cells.empty())
      throw NoPath("no path from " + cell_text(request_start_) + " to " + cell_text(goal_));
    return guided_path_;
  }
  if (g(s_start_) == kInf) throw NoPath("no path from " + cell_text(start_) + " to " + cell_text(goal_));
  GridPath out;
  out.cells.push_back(start_);
  out.cost = value(walk_field(s_start_, start_, out.cells)) / scale_;
  return out;
}

}  // namespace alphanav::planner_core
