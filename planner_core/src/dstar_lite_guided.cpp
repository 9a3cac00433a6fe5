// The guided search: D* Lite's answer to a change that only raised costs.
//
// Let g* be the exact cost-to-goal on the field's costs (map_) and s, km the
// start and km its keys are measured with. The heuristic of a vertex u is
//
//   g(u)                                   if u is consistent and keyed below
//                                          the open list's top key: then g(u) = g*(u)
//   max(octile(u, goal), top.k1 − h(s, u) − km)   otherwise
//
// Why exact: were g(u) ≠ g*(u) with key(u) < top, following either rhs's
// argmin (g too low) or an optimal path (g too high) from u reaches an
// inconsistent vertex keyed at most key(u), below every key in the open list,
// which holds every inconsistent vertex: a contradiction. The same argument
// shows that a vertex with g*(u) + h(s, u) + km < top.k1 passes that test, so
// the second line is a lower bound on g*(u) wherever it is used.
//
// Why consistent (so A* closes each vertex once): between exact vertices it
// is g*, consistent; elsewhere a max of two consistent functions (h(s, ·) is
// octile, never more than a step costs); from an exact u to a v that is not,
// g*(u) ≤ top.k1 − h(s, u) − km ≤ top.k1 − h(s, v) − km + c(u, v); from such
// a v to an exact u it never exceeds g*(v) ≤ c(v, u) + g*(u). Costs that only
// rose since keep every g* a lower bound and every step at least as dear, so
// all of this holds on current_, and the search is exact there.
//
// It stops at the first popped vertex that is exact and whose field path to
// the goal crosses no deferred change: that path costs g*(u) on current_ too,
// so g_forward(u) + g*(u) = f(u) ≤ every other f, the optimum.
#include <cmath>

#include "alphanav/planner_core/dstar_lite.hpp"
#include "alphanav/planner_core/grid_moves.hpp"
#include "dstar_lite_inline.hpp"

namespace alphanav::planner_core {

namespace {
// The search's own flag is GridSearchState's kClosed; these two cache intact()'s answer per vertex.
constexpr std::uint32_t kChecked = 2, kIntact = 4;
static_assert(GridSearchState<std::uint64_t>::kFlagBits >= 3, "the guided search needs two flags of its own");
}  // namespace

ALPHANAV_HOT bool DStarLite::exact(std::uint32_t s, int x, int y, const Key& top) const {
  const Node& n = nodes_[s];
  return n.stamp == search_id_ && n.g == n.rhs && n.g != kInf && key(n, x, y) < top;
}

ALPHANAV_HOT bool DStarLite::step_intact(int ux, int uy, std::uint32_t v, int vx, int vy) const {
  if (current_.cells[v] != map_.cells[v]) return false;
  // A diagonal also needs its two corner cells free, on the current costs.
  const detail::GridView now{current_.cells.data(), weights_.data(), current_.width, current_.height};
  const auto W = static_cast<std::int64_t>(map_.width);
  return ux == vx || uy == vy || (now.free(std::int64_t{uy} * W + vx) && now.free(std::int64_t{vy} * W + ux));
}

void DStarLite::keep_field_path() {
  FieldPath& fp = field_path_;
  if (!guided_enabled_) return;  // only the guided search looks it up
  if (fp.version == field_version_) return;
  fp.version = field_version_;
  for (const std::uint32_t c : fp.marked) cell_flags_[c] &= static_cast<std::uint8_t>(~kOnFieldPath);
  fp.marked.clear();
  fp.cells.clear();
  fp.rest.clear();
  fp.index.clear();
  fp.intact_from = 0;
  std::vector<Cell>& walked = fp.coords;
  walked.assign(1, start_);
  if (g(s_start_) != kInf) {
    try {
      walk_field(s_start_, start_, walked);
    } catch (const NoPath&) {
      walked.clear();  // an inconsistent field: nothing to keep, every walk goes step by step
    }
  }
  if (walked.size() <= 1) return;
  const std::size_t n = walked.size();
  fp.cells.resize(n);
  fp.rest.assign(n, 0);
  fp.index.reserve(n);
  auto mark = [&](std::uint32_t c, std::uint8_t as) {
    if ((cell_flags_[c] & kOnFieldPath) == 0) fp.marked.push_back(c);
    cell_flags_[c] |= as;
  };
  for (std::size_t i = 0; i < n; ++i) {
    fp.cells[i] = static_cast<std::uint32_t>(map_.index(walked[i]));
    fp.index.emplace(fp.cells[i], static_cast<std::uint32_t>(i));
    mark(fp.cells[i], kFieldPathCell);
  }
  for (std::size_t i = n - 1; i-- > 0;) {
    const Cell a = walked[i], b = walked[i + 1];
    const bool diagonal = a.x != b.x && a.y != b.y;
    fp.rest[i] = add(fp.rest[i + 1], step(fp.cells[i + 1], diagonal));
    if (diagonal) {  // the corner rule reads these two
      mark(static_cast<std::uint32_t>(map_.index({b.x, a.y})), kFieldPathCorner);
      mark(static_cast<std::uint32_t>(map_.index({a.x, b.y})), kFieldPathCorner);
    }
  }
  // Built on a field with deferred changes: no apply() saw them land on it.
  if (!deferred_.empty()) scan_field_path();
}

void DStarLite::scan_field_path() {
  FieldPath& fp = field_path_;
  // The test intact() makes step by step: a broken step breaks the walk from
  // any earlier vertex.
  fp.intact_from = 0;
  for (std::size_t k = fp.cells.size(); k-- > 1;) {
    const Cell u = map_.cell_of(fp.cells[k - 1]), v = map_.cell_of(fp.cells[k]);
    if (!step_intact(u.x, u.y, fp.cells[k], v.x, v.y)) {
      fp.intact_from = k;
      break;
    }
  }
}

void DStarLite::note_field_path_changes() {
  FieldPath& fp = field_path_;
  // Flags of another field's path: the path is rebuilt, and scanned, when next needed.
  if (fp.version != field_version_) return;
  // Only a step into a changed cell, or a diagonal past one that is now
  // blocked (whose other two cells are its 4-neighbours on the path), can
  // break: the corner rule asks only whether a corner is free. A step once broken
  // stays counted broken, even if its cell changes back: a walk then goes on
  // step by step, slower but as exact.
  auto check = [&](std::size_t k) {  // the step cells[k − 1] → cells[k]
    if (k == 0 || k >= fp.cells.size() || k <= fp.intact_from) return;
    const Cell u = map_.cell_of(fp.cells[k - 1]), v = map_.cell_of(fp.cells[k]);
    if (!step_intact(u.x, u.y, fp.cells[k], v.x, v.y)) fp.intact_from = k;
  };
  auto on_path = [&](std::int64_t c) -> std::int64_t {
    const auto it = fp.index.find(static_cast<std::uint32_t>(c));
    return it == fp.index.end() ? -1 : it->second;
  };
  const std::int64_t W = map_.width;
  for (const std::uint32_t c : field_path_hits_) {
    const std::uint8_t flags = cell_flags_[c];
    if ((flags & kFieldPathCell) != 0)
      if (const std::int64_t i = on_path(c); i >= 0) check(static_cast<std::size_t>(i));
    if ((flags & kFieldPathCorner) == 0 || weights_[current_.cells[c]] != INFINITY) continue;
    const Cell cc = map_.cell_of(c);
    const std::int64_t around[4] = {cc.x + 1 < map_.width ? c + 1 : -1, cc.x > 0 ? c - 1 : -1,
                                    cc.y + 1 < map_.height ? c + W : -1, cc.y > 0 ? c - W : -1};
    for (const std::int64_t nb : around) {
      if (nb < 0) continue;
      if (const std::int64_t i = on_path(nb); i >= 0) {
        check(static_cast<std::size_t>(i));
        check(static_cast<std::size_t>(i) + 1);
      }
    }
  }
}

bool DStarLite::intact(std::uint32_t s, int x, int y) {
  const FieldPath& fp = field_path_;
  chain_.clear();
  bool ok = true;
  for (;;) {
    if (const auto it = fp.index.find(s); it != fp.index.end()) {
      ok = it->second >= fp.intact_from;
      break;
    }
    SearchNode<Value>& n = guided_.touch(s);
    if ((n.stamp & kChecked) != 0) {
      ok = (n.stamp & kIntact) != 0;
      break;
    }
    chain_.push_back(s);
    if (s == s_goal_) break;
    std::uint32_t v = s;
    int vx = x, vy = y;
    if (!field_next(s, x, y, v, vx, vy) || !step_intact(x, y, v, vx, vy)) {
      ok = false;
      break;
    }
    s = v;
    x = vx;
    y = vy;
  }
  const std::uint32_t flags = kChecked | (ok ? kIntact : 0u);
  for (const std::uint32_t c : chain_) guided_.node(c).stamp |= flags;
  return ok;
}

// The forward search on current_ from the request's start, f = g + the field's
// bound on the cost-to-goal (see the top of this file).
struct DStarLite::GuidedSpace {
  using Cost = Value;
  static constexpr Value kInfinity = kInf;
  DStarLite& d;
  detail::GridView view;  // on current_
  Key top;                // the field's open list's top key
  double km;
  int width() const { return view.width; }
  template <class F>
  ALPHANAV_HOT void for_each_move(std::uint32_t u, int ux, int uy, F&& f) const {
    detail::for_each_successor(view, u, ux, uy, [&](std::uint32_t v, double, int vx, int vy) {
      f(v, d.step_now(v, vx != ux && vy != uy), vx, vy);
    });
  }
  ALPHANAV_HOT Value add(Value a, Value b) const { return d.add(a, b); }
  ALPHANAV_HOT bool better(Value a, Value b) const { return value(a) < value(b); }
  // f of v reached at cost gv; ∞ when v cannot reach the goal even on the
  // field. Ties in f go to the larger g (deeper): along an unchanged stretch
  // of the field's path every f is equal.
  ALPHANAV_HOT Key key(Value gv, std::uint32_t v, int x, int y) const {
    if (d.exact(v, x, y, top)) return {value(d.add(gv, d.nodes_[v].g)), -value(gv)};  // one rounding: ties stay ties
    const double bound = top.k1 - value(d.heuristic(d.start_, {x, y})) - km;
    return {value(gv) + std::max(bound, value(d.heuristic({x, y}, d.goal_))), -value(gv)};
  }
  bool is_goal(std::uint32_t u, int ux, int uy) const {
    return u == d.s_goal_ || (d.exact(u, ux, uy, top) && d.intact(u, ux, uy));
  }
};

void DStarLite::guided_search(const SearchLimits& limits) {
  guided_.prepare(map_.size(), kInf);
  keep_field_path();
  GuidedSpace space{*this,
                    {current_.cells.data(), weights_.data(), current_.width, current_.height},
                    open_.empty() ? Key{INFINITY, INFINITY} : open_.top_key(),
                    static_cast<double>(km_a_) + static_cast<double>(km_b_) * kSqrt2};
  const SearchBudget budget(limits);
  const auto s = static_cast<std::uint32_t>(current_.index(request_start_));
  const std::uint32_t meet = best_first_search(space, guided_, s, request_start_.x, request_start_.y, budget, stats_);
  if (meet == kNoGoal)
    throw NoPath("no path from " + dstar_detail::cell_text(request_start_) + " to " + dstar_detail::cell_text(goal_));

  guided_path_.cells.clear();
  guided_.append_path(s, meet, current_.width, guided_path_.cells);
  // The rest is the field's path, intact: it costs the same on current_.
  // intact(meet) walked its start already (chain_, up to a vertex it knew).
  std::uint32_t from = meet;
  Cell at = current_.cell_of(meet);
  Value walked = 0;
  if (!chain_.empty() && chain_.front() == meet) {
    for (std::size_t i = 1; i < chain_.size(); ++i) {
      const Cell c = map_.cell_of(chain_[i]);
      walked = add(walked, step(chain_[i], c.x != at.x && c.y != at.y));
      guided_path_.cells.push_back(c);
      at = c;
    }
    from = chain_.back();
  }
  const Value rest = add(walked, walk_field(from, at, guided_path_.cells));
  guided_path_.cost = value(add(guided_.node(meet).g, rest)) / scale_;
}

}  // namespace alphanav::planner_core
