#include "alphanav/planner_core/dstar_lite/field.hpp"

#include <algorithm>
#include <cmath>

namespace alphanav::planner_core::dstar {

ALPHANAV_HOT Field::Node& Field::touch(std::uint32_t s) {
  Node& n = nodes_[s];
  if (n.stamp != search_id_) {
    n.stamp = search_id_;
    n.g = kInf;
    n.rhs = kInf;
  }
  return n;
}

ALPHANAV_HOT void Field::update_vertex(std::uint32_t s, const Node& n, int x, int y, SearchStats& stats) {
  ++stats.updated;
  if (n.g != n.rhs)
    open_.push_or_update(s, key(n, x, y));
  else if (pos_[s] != IndexedHeap::kNotInHeap)
    open_.remove(s);
}

ALPHANAV_HOT Value Field::min_successor(std::uint32_t s, int x, int y) const {
  Value best = kInf;
  double best_value = INFINITY;
  detail::for_each_successor(exact_.view(map_), s, x, y, [&](std::uint32_t v, double, int vx, int vy) {
    const Value gv = g(v);
    if (gv == kInf) return;
    const Value total = exact_.add(exact_.step(map_, v, vx != x && vy != y), gv);
    const double total_value = value(total);
    if (total_value < best_value) {
      best_value = total_value;
      best = total;
    }
  });
  return best;
}

double Field::start_k1() const {
  return key(nodes_[s_start_], start_.x, start_.y).k1;
}

void Field::invalidate(std::uint32_t vertex, double bound, SearchStats& stats) {
  const detail::GridView view = exact_.view(map_);
  const auto width = static_cast<std::uint32_t>(map_.width);
  Node& first = nodes_[vertex];
  raise_stack_.push_back({vertex, first.g});
  invalidated_.push_back(vertex);
  first.g = kInf;
  ++stats.updated;
  while (!raise_stack_.empty()) {
    // Plain locals, not a structured binding: C++17 does not let the lambda below capture one (clang refuses).
    const auto top = raise_stack_.back();
    const auto u = top.first;
    const auto g_before = top.second;
    raise_stack_.pop_back();
    const int ux = static_cast<int>(u % width), uy = static_cast<int>(u / width);
    detail::for_each_predecessor(view, u, ux, uy, [&](std::uint32_t p, double, int px, int py) {
      if (p == s_goal_) return;
      Node& np = touch(p);
      // Only a predecessor whose rhs came through u lost its support.
      const Value via_u = exact_.add(exact_.step(map_, u, px != ux && py != uy), g_before);
      if (np.rhs != via_u) return;
      np.rhs = min_successor(p, px, py);
      if (np.g != kInf && value(np.g) < value(np.rhs)) {
        if (key(np, px, py).k1 > bound) {  // out of focus: raised lazily, if ever
          update_vertex(p, np, px, py, stats);
          return;
        }
        raise_stack_.push_back({p, np.g});
        invalidated_.push_back(p);
        np.g = kInf;
        ++stats.updated;
      } else {
        update_vertex(p, np, px, py, stats);
      }
    });
  }
}

void Field::requeue_invalidated(SearchStats& stats) {
  const auto width = static_cast<std::uint32_t>(map_.width);
  for (const std::uint32_t u : invalidated_) {
    Node& n = nodes_[u];
    const int ux = static_cast<int>(u % width), uy = static_cast<int>(u / width);
    if (u != s_goal_) n.rhs = min_successor(u, ux, uy);
    update_vertex(u, n, ux, uy, stats);
  }
  invalidated_.clear();
}

void Field::compute(const SearchLimits& limits, SearchStats& stats) {
  ++version_;
  const detail::GridView view = exact_.view(map_);
  const SearchBudget budget(limits);
  const std::size_t first = stats.expanded;
  const auto width = static_cast<std::uint32_t>(map_.width);
  auto must_continue = [&] {
    if (open_.empty()) return false;
    if (rhs(s_start_) != g(s_start_)) return true;
    return open_.top_key() < key(nodes_[s_start_], start_.x, start_.y);
  };
  while (must_continue()) {
    const std::uint32_t u = open_.top();
    const int ux = static_cast<int>(u % width), uy = static_cast<int>(u / width);
    Node& nu = nodes_[u];
    const Key k_old = open_.top_key();
    const Key k_new = key(nu, ux, uy);
    if (k_old < k_new) {
      open_.update(u, k_new);
      continue;
    }
    if (value(nu.g) > value(nu.rhs)) {  // overconsistent: settle it, as Dijkstra would
      ++stats.expanded;
      // Checked once per settle (the clock once per 1024): stale-key pops and
      // lazy raises do not advance the count, so checking them would read the
      // clock on every such pop while the count sits on a multiple of 1024.
      budget.check(stats.expanded - first);
      nu.g = nu.rhs;
      open_.remove(u);
      const Value gu = nu.g;
      detail::for_each_predecessor(view, u, ux, uy, [&](std::uint32_t p, double, int px, int py) {
        if (p == s_goal_) return;
        Node& np = touch(p);
        const Value via = exact_.add(exact_.step(map_, u, px != ux && py != uy), gu);
        if (value(via) < value(np.rhs)) {
          np.rhs = via;
          update_vertex(p, np, px, py, stats);
        }
      });
    } else {
      // Underconsistent: one change() left for later, as its key was beyond
      // the start's then. Its subtree goes now, up to the start's key now.
      invalidate(u, raise_bound(), stats);
      requeue_invalidated(stats);
    }
  }
}

void Field::reset(const Costmap& map, Cell start, Cell goal) {
  ++version_;
  first_search_ = false;
  // Nothing of an earlier search that failed half-way is carried over.
  raise_stack_.clear();
  invalidated_.clear();
  if (nodes_.size() != map.size() || pos_.size() != map.size() || mark_.size() != map.size()) {
    open_.clear();
    open_.rebind({nullptr});
    // Zero pages (zeroed_array.hpp): stamp 0 is no search's, position 0 none.
    try {
      nodes_.reset(map.size());
      pos_.reset(map.size());
      mark_.reset(map.size());
    } catch (...) {
      nodes_.reset(0);  // nothing half-made: the next plan() allocates all three again
      pos_.reset(0);
      mark_.reset(0);
      throw;
    }
    open_.rebind({pos_.data()});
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
  km_a_ = km_b_ = 0;
  touch(s_goal_).rhs = 0;
}

// The first search as best_first_search sees it: backward from the goal over
// predecessors, exact costs, keyed as the field keys (Field::k1, km = 0) but
// ties in k1 to the larger g (the deeper vertex: toward the start). It settles
// the start, then stops at the first vertex popped at or past (1 + margin) · g(start).
struct Field::FirstSearchSpace {
  using Cost = Value;
  static constexpr Value kInfinity = kInf;
  const Field& field;
  const ExactCosts& exact;
  const Costmap& map;
  detail::GridView view;
  const GridSearchState<Value>& state;
  std::uint32_t start_index;
  double margin;
  double stop_k1 = INFINITY;  // set when the start is popped
  int width() const { return view.width; }
  // Every move into u costs u's entry weight (times √2 on a diagonal): looked up once.
  template <class F>
  ALPHANAV_HOT void for_each_move(std::uint32_t u, int ux, int uy, F&& f) const {
    const Value straight = exact.step(map, u, false), diagonal = exact.step(map, u, true);
    detail::for_each_predecessor(view, u, ux, uy, [&](std::uint32_t p, double, int px, int py) ALPHANAV_LAMBDA_HOT {
      f(p, px != ux && py != uy ? diagonal : straight, px, py);
    });
  }
  ALPHANAV_HOT Value add(Value a, Value b) const { return exact.add(a, b); }
  ALPHANAV_HOT bool better(Value a, Value b) const { return value(a) < value(b); }
  // The field's own k1, so the keys the open list is handed over with are the field's bit for bit.
  ALPHANAV_HOT Key key(Value g, std::uint32_t, int x, int y) const { return {field.k1(g, x, y), -value(g)}; }
  bool is_goal(std::uint32_t u, int x, int y) {
    const Value g = state.node(u).g;
    if (u == start_index) {
      stop_k1 = (1.0 + margin) * value(g);  // the start's k1 is its g (h = 0, km = 0)
      return false;                         // settled and expanded, as D* Lite does
    }
    return field.k1(g, x, y) >= stop_k1;
  }
};

void Field::plan(const Costmap& map, Cell start, Cell goal, double margin, const SearchLimits& limits,
                 SearchStats& stats, GridSearchState<Value>& scratch) {
  reset(map, start, goal);
  scratch.prepare(map_.size(), kInf, /*record_touched=*/true);
  FirstSearchSpace space{*this, exact_, map_, exact_.view(map_), scratch, s_start_, margin};
  const std::uint32_t stopped_at =
      best_first_search(space, scratch, s_goal_, goal.x, goal.y, SearchBudget(limits), stats);
  // Closed and expanded: settled (g = rhs). Reached otherwise (queued, or the
  // vertex the search stopped at, popped but not expanded): overconsistent,
  // rhs its g through an expanded successor, which is the field's one-step
  // lookahead exactly, as every expanded successor relaxed it.
  const auto width = static_cast<std::uint32_t>(map_.width);
  for (const std::uint32_t v : scratch.touched()) {
    const SearchNode<Value>& a = scratch.node(v);
    Node& n = touch(v);
    n.rhs = a.g;
    if ((a.stamp & GridSearchState<Value>::kClosed) != 0 && v != stopped_at) {
      n.g = a.g;
    } else {
      const int x = static_cast<int>(v % width), y = static_cast<int>(v / width);
      open_.push(v, key(n, x, y));
    }
  }
  first_search_ = true;
}

void Field::change(const std::vector<CellChange>& changes, Cell new_start, SearchStats& stats) {
  ++version_;
  first_search_ = false;
  for (const CellChange& c : changes) map_.cells[c.index] = c.cost;

  const Value moved = exact_.heuristic(last_, new_start);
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
  for (const CellChange& c : changes)
    detail::for_each_neighbour(map_.width, map_.height, c.index, [&](std::uint32_t n) {
      if (mark_[n] != mark_id_) {
        mark_[n] = mark_id_;
        affected_.push_back(n);
      }
    });
  const auto width = static_cast<std::uint32_t>(map_.width);
  // Vertices keyed beyond the start's key before the change are raised lazily
  // (queued underconsistent): the repair reaches them only if the start's cost
  // rises past them, and invalidating them now would be work out of focus.
  const double bound = raise_bound();
  for (const std::uint32_t u : affected_) {
    if (u == s_goal_) continue;
    const int ux = static_cast<int>(u % width), uy = static_cast<int>(u / width);
    Node& n = touch(u);
    n.rhs = min_successor(u, ux, uy);
    if (n.g != kInf && value(n.g) < value(n.rhs) && key(n, ux, uy).k1 <= bound)
      invalidate(u, bound, stats);
    else
      update_vertex(u, n, ux, uy, stats);
  }
  requeue_invalidated(stats);
}

bool Field::next(std::uint32_t s, int x, int y, std::uint32_t& v, int& vx, int& vy) const {
  double best = INFINITY;
  detail::for_each_successor(exact_.view(map_), s, x, y, [&](std::uint32_t n, double, int nx, int ny) {
    const double total = value(exact_.add(exact_.step(map_, n, nx != x && ny != y), g(n)));
    if (total < best) {
      best = total;
      v = n;
      vx = nx;
      vy = ny;
    }
  });
  return best != INFINITY;
}

}  // namespace alphanav::planner_core::dstar
