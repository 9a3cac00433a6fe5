#include "alphanav/planner_core/dstar_lite/guided_search.hpp"

#include <algorithm>
#include <cmath>

namespace alphanav::planner_core::dstar {

namespace {
// The search's own flag is GridSearchState's kClosed; these two cache intact()'s answer per vertex.
constexpr std::uint32_t kChecked = 2, kIntact = 4;
static_assert(GridSearchState<Value>::kFlagBits >= 3, "the guided search needs two flags of its own");
}  // namespace

bool GuidedSearch::intact(const Field& field, const DeferredChanges& deferred, const FieldPathCache& path_cache,
                          std::uint32_t s, int x, int y) {
  chain_.clear();
  bool ok = true;
  for (;;) {
    if (bool kept_intact = false; path_cache.find(s, kept_intact)) {
      ok = kept_intact;
      break;
    }
    SearchNode<Value>& n = state_.touch(s);
    if ((n.stamp & kChecked) != 0) {
      ok = (n.stamp & kIntact) != 0;
      break;
    }
    chain_.push_back(s);
    if (s == field.goal_index()) break;
    std::uint32_t v = s;
    int vx = x, vy = y;
    if (!field.next(s, x, y, v, vx, vy) || !deferred.step_intact(field.costs(), x, y, v, vx, vy)) {
      ok = false;
      break;
    }
    s = v;
    x = vx;
    y = vy;
  }
  const std::uint32_t flags = kChecked | (ok ? kIntact : 0u);
  for (const std::uint32_t c : chain_) state_.node(c).stamp |= flags;
  return ok;
}

// The forward search on the current costs from the request's start, f = g +
// the field's bound on the cost-to-goal (see the header).
struct GuidedSearch::Space {
  using Cost = Value;
  static constexpr Value kInfinity = kInf;
  GuidedSearch& search;
  const Field& field;
  const DeferredChanges& deferred;
  const FieldPathCache& path_cache;
  const ExactCosts& exact;
  detail::GridView view;  // on the current costs
  Key top;                // the field's open list's top key
  double km;
  int width() const { return view.width; }
  template <class F>
  ALPHANAV_HOT void for_each_move(std::uint32_t u, int ux, int uy, F&& f) const {
    detail::for_each_successor(view, u, ux, uy, [&](std::uint32_t v, double, int vx, int vy) {
      f(v, exact.step(deferred.costs(), v, vx != ux && vy != uy), vx, vy);
    });
  }
  ALPHANAV_HOT Value add(Value a, Value b) const { return exact.add(a, b); }
  ALPHANAV_HOT bool better(Value a, Value b) const { return value(a) < value(b); }
  // f of v reached at cost gv; ∞ when v cannot reach the goal even on the
  // field. Ties in f go to the larger g (deeper): along an unchanged stretch
  // of the field's path every f is equal.
  ALPHANAV_HOT Key key(Value gv, std::uint32_t v, int x, int y) const {
    if (field.exact(v, x, y, top))
      return {value(exact.add(gv, field.g(v))), -value(gv)};  // one rounding: ties stay ties
    const double bound = top.k1 - value(exact.heuristic(field.start(), {x, y})) - km;
    return {value(gv) + std::max(bound, value(exact.heuristic({x, y}, field.goal()))), -value(gv)};
  }
  // The first exact vertex whose field path no change touched: that path
  // costs g*(u) on the current costs too, so g(u) + g*(u) = f(u) ≤ every
  // other f, the optimum.
  bool is_goal(std::uint32_t u, int ux, int uy) const {
    return u == field.goal_index() ||
           (field.exact(u, ux, uy, top) && search.intact(field, deferred, path_cache, u, ux, uy));
  }
};

void GuidedSearch::search(const Field& field, const DeferredChanges& deferred, const FieldPathCache& path_cache,
                          Cell start, const SearchLimits& limits, SearchStats& stats) {
  path_.cells.clear();  // path() is empty unless the search completes
  GridPath& found = found_;
  found.cells.clear();
  const Costmap& now = deferred.costs();
  state_.prepare(now.size(), kInf);
  Space space{*this, field, deferred, path_cache, exact_, exact_.view(now), field.top(), field.km()};
  const SearchBudget budget(limits);
  const auto s = static_cast<std::uint32_t>(now.index(start));
  const std::uint32_t meet = best_first_search(space, state_, s, start.x, start.y, budget, stats);
  if (meet == kNoGoal) throw NoPath("no path from " + cell_text(start) + " to " + cell_text(field.goal()));

  state_.append_path(s, meet, now.width, found.cells);
  // The rest is the field's path, intact: it costs the same on the current
  // costs. intact(meet) walked its start already (chain_, up to a vertex it knew).
  std::uint32_t from = meet;
  Cell at = now.cell_of(meet);
  Value walked = 0;
  if (!chain_.empty() && chain_.front() == meet) {
    for (std::size_t i = 1; i < chain_.size(); ++i) {
      const Cell c = now.cell_of(chain_[i]);
      walked = exact_.add(walked, exact_.step(field.costs(), chain_[i], c.x != at.x && c.y != at.y));
      found.cells.push_back(c);
      at = c;
    }
    from = chain_.back();
  }
  const Value rest = exact_.add(walked, path_cache.walk(field, from, at, found.cells));
  found.cost = value(exact_.add(state_.node(meet).g, rest)) / exact_.scale();
  std::swap(path_, found);  // only a complete answer becomes path()
}

}  // namespace alphanav::planner_core::dstar
