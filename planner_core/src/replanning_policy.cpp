#include "alphanav/planner_core/replanning_policy.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "alphanav/planner_core/astar.hpp"
#include "alphanav/planner_core/dstar_lite.hpp"

namespace alphanav::planner_core {
namespace {

using Clock = std::chrono::steady_clock;
double us_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

}  // namespace

const char* reason_name(Reason r) {
  switch (r) {
    case Reason::kInitial:
      return "initial";
    case Reason::kReplan:
      return "replan";
    case Reason::kReuse:
      return "reuse";
    case Reason::kDeviation:
      return "deviation";
    case Reason::kError:
      return "error";
  }
  return "unknown";
}

ReplanningPolicy::ReplanningPolicy(PolicyConfig config) : config_(config) {
  if (config_.algorithm == Algorithm::kDStarLite) {
    auto d = std::make_unique<DStarLite>(config_.model);
    d->set_guided_repair(config_.guided_repair);
    d->set_field_margin(config_.field_margin);
    incremental_ = std::move(d);
  } else {
    from_scratch_ = std::make_unique<AStarPlanner>(config_.model, config_.algorithm == Algorithm::kAStar);
  }
}

void ReplanningPolicy::reset() {
  has_previous_ = false;
  exact_revision_.reset();
  unfed_ = {};
  previous_ = {};
  progress_ = 0;
}

namespace {
// Appends to `out` the cells i of [begin, end) with above < |a[i] − b[i]| ≤
// at_most (their cost a[i]); returns how many differ by more than
// count_above. Without a branch per cell: an obstacle's window differs in
// most cells, noise in a random few, and either way a branch would mispredict.
std::size_t append_cells(const std::uint8_t* a, const std::uint8_t* b, std::size_t begin, std::size_t end, int above,
                         int at_most, int count_above, std::vector<CellChange>& out) {
  std::size_t n = out.size(), counted = 0;
  out.resize(n + (end - begin));
  CellChange* o = out.data();
  for (std::size_t i = begin; i < end; ++i) {
    const int d = std::abs(int{a[i]} - int{b[i]});
    o[n] = {static_cast<std::uint32_t>(i), a[i]};
    n += static_cast<std::size_t>(d > above && d <= at_most);
    counted += static_cast<std::size_t>(d > count_above);
  }
  out.resize(n);
  return counted;
}

// Whether any |a[i] − b[i]| of `vectors` × 16 bytes exceeds thr, 16 bytes at
// a time in GCC vector types (SSE2 on x86-64, NEON on aarch64): a per-cell
// test branches on every cell of a noisy block.
bool block_exceeds(const std::uint8_t* a, const std::uint8_t* b, std::uint8_t thr, int vectors = 4) {
  using V = std::uint8_t __attribute__((vector_size(16)));
  const V t = V{} + thr;
  V any{};
  for (int k = 0; k < vectors; ++k) {
    V x, y;
    std::memcpy(&x, a + 16 * k, 16);
    std::memcpy(&y, b + 16 * k, 16);
    const V d = x > y ? x - y : y - x;
    any |= reinterpret_cast<V>(d > t);
  }
  std::uint64_t lanes[2];
  std::memcpy(lanes, &any, 16);
  return (lanes[0] | lanes[1]) != 0;
}
}  // namespace

std::size_t ReplanningPolicy::diff(const Costmap& map, const CellBox& box, int thr, bool catch_up,
                                   std::vector<CellChange>& out) {
  out.clear();
  identical_ = true;
  const std::uint8_t* a = map.cells.data();
  const std::uint8_t* b = used_.cells.data();
  thr = std::clamp(thr, 0, 255);
  const auto t = static_cast<std::uint8_t>(thr);
  // One pass over both maps, which are memory-bound (a second pass for the
  // catch-up doubled an event's diff). Chunks of 4 KiB equal byte for byte
  // are skipped by memcmp at memory speed. A chunk with a cell past the
  // threshold gives its cells at once: past it, or with the catch-up every
  // one that differs. A chunk that differs only below it is remembered, and
  // the catch-up takes its cells only if some other chunk passed. The
  // fringe's catch-up instead takes the cells past the threshold first, and
  // remembers every chunk that differs for catch_up_fringe().
  const bool catch_up_now = catch_up && thr > 0;
  const bool fringe = catch_up_now && config_.catch_up_radius >= 0.0;
  constexpr std::size_t kChunk = 4096, kBlock = 64, kVector = 16;
  std::size_t changed = 0;
  // Cells differing by more than `above`; counts those past the threshold.
  auto push_cells = [&](std::size_t begin, std::size_t end, int above) {
    changed += append_cells(a, b, begin, end, above, 255, thr, out);
  };
  // A window's rows are often narrower than a block: 16 bytes at a time too.
  auto scan_chunk = [&](std::size_t begin, std::size_t end, int above) {
    const auto at = static_cast<std::uint8_t>(above);
    std::size_t i = begin;
    for (; i + kBlock <= end; i += kBlock)
      if (block_exceeds(a + i, b + i, at)) push_cells(i, i + kBlock, above);
    for (; i + kVector <= end; i += kVector)
      if (block_exceeds(a + i, b + i, at, 1)) push_cells(i, i + kVector, above);
    push_cells(i, end, above);  // the ragged end, cell by cell
  };
  auto passes_threshold = [&](std::size_t begin, std::size_t end) {
    std::size_t i = begin;
    for (; i + kBlock <= end; i += kBlock)
      if (block_exceeds(a + i, b + i, t)) return true;
    for (; i + kVector <= end; i += kVector)
      if (block_exceeds(a + i, b + i, t, 1)) return true;
    for (; i < end; ++i)
      if (std::abs(int{a[i]} - int{b[i]}) > thr) return true;
    return false;
  };
  auto scan_range = [&](std::size_t begin, std::size_t end) {
    for (std::size_t c = begin; c < end; c += kChunk) {
      const std::size_t c_end = std::min(c + kChunk, end);
      if (std::memcmp(a + c, b + c, c_end - c) == 0) continue;
      identical_ = false;
      if (!catch_up_now) {
        scan_chunk(c, c_end, thr);
      } else if (fringe) {
        scan_chunk(c, c_end, thr);
        pending_chunks_.emplace_back(c, c_end);
      } else if (passes_threshold(c, c_end))
        scan_chunk(c, c_end, 0);
      else
        pending_chunks_.emplace_back(c, c_end);
    }
  };
  pending_chunks_.clear();
  const auto w = static_cast<std::size_t>(map.width);
  if (!box.empty()) {
    const auto x0 = static_cast<std::size_t>(box.x0), x1 = static_cast<std::size_t>(box.x1);
    const auto y0 = static_cast<std::size_t>(box.y0), y1 = static_cast<std::size_t>(box.y1);
    if (x0 == 0 && x1 + 1 == w) {
      scan_range(y0 * w, (y1 + 1) * w);  // whole rows: one range
    } else {
      for (std::size_t y = y0; y <= y1; ++y) scan_range(y * w + x0, y * w + x1 + 1);
    }
  }
  if (changed > 0) {
    unfed_ = {};  // set anew by the fringe's catch-up: what it leaves out
    if (fringe) {
      const int radius = static_cast<int>(std::ceil(config_.catch_up_radius / map.resolution));
      catch_up_fringe(map, thr, radius, out);
    } else if (catch_up_now) {
      for (const auto& [begin, end] : pending_chunks_) scan_chunk(begin, end, 0);
    }
  }
  return changed;
}

void ReplanningPolicy::catch_up_fringe(const Costmap& map, int thr, int radius, std::vector<CellChange>& out) {
  const int w = map.width, h = map.height;
  // Each row's extent of cells past the threshold, then grown by the radius
  // both ways: a box around each cell, merged per row (cells of one row
  // between two changes are taken too: a bounded superset).
  row_lo_.assign(static_cast<std::size_t>(h), w);
  row_hi_.assign(static_cast<std::size_t>(h), -1);
  std::vector<int>& lo = change_lo_;
  std::vector<int>& hi = change_hi_;
  lo.assign(static_cast<std::size_t>(h), w);
  hi.assign(static_cast<std::size_t>(h), -1);
  for (const CellChange& c : out) {
    const int y = static_cast<int>(c.index / static_cast<std::uint32_t>(w));
    const int x = static_cast<int>(c.index % static_cast<std::uint32_t>(w));
    lo[static_cast<std::size_t>(y)] = std::min(lo[static_cast<std::size_t>(y)], x);
    hi[static_cast<std::size_t>(y)] = std::max(hi[static_cast<std::size_t>(y)], x);
  }
  for (int y = 0; y < h; ++y) {
    if (hi[static_cast<std::size_t>(y)] < 0) continue;
    const int l = std::max(0, lo[static_cast<std::size_t>(y)] - radius);
    const int r = std::min(w - 1, hi[static_cast<std::size_t>(y)] + radius);
    for (int yy = std::max(0, y - radius); yy <= std::min(h - 1, y + radius); ++yy) {
      row_lo_[static_cast<std::size_t>(yy)] = std::min(row_lo_[static_cast<std::size_t>(yy)], l);
      row_hi_[static_cast<std::size_t>(yy)] = std::max(row_hi_[static_cast<std::size_t>(yy)], r);
    }
  }
  const std::uint8_t* a = map.cells.data();
  const std::uint8_t* b = used_.cells.data();
  const auto wz = static_cast<std::size_t>(w);
  auto fringe_of_row = [&](std::size_t y, std::size_t& f_lo, std::size_t& f_hi) {
    f_lo = y * wz + static_cast<std::size_t>(std::max(row_lo_[y], 0));
    f_hi = row_hi_[y] < 0 ? 0 : y * wz + static_cast<std::size_t>(row_hi_[y]) + 1;
  };
  for (const auto& [begin, end] : pending_chunks_) {
    // A chunk (which differs) wholly outside the fringe is left out as it is:
    // on a noisy costmap that is most of them, and comparing them again would
    // read the map a second time.
    bool touches = false;
    for (std::size_t seg = begin; seg < end && !touches;) {
      const std::size_t y = seg / wz, row_end = std::min(end, (y + 1) * wz);
      std::size_t f_lo, f_hi;
      fringe_of_row(y, f_lo, f_hi);
      touches = std::max(seg, f_lo) < std::min(row_end, f_hi);
      seg = row_end;
    }
    if (!touches) {
      const int y0 = static_cast<int>(begin / wz), y1 = static_cast<int>((end - 1) / wz);
      const int x0 = y0 == y1 ? static_cast<int>(begin % wz) : 0;
      const int x1 = y0 == y1 ? static_cast<int>((end - 1) % wz) : w - 1;
      unfed_ = box_union(unfed_, CellBox{x0, y0, x1, y1});
      continue;
    }
    // The chunk's row segments, each cut to the fringe's extent in its row.
    for (std::size_t seg = begin; seg < end;) {
      const std::size_t y = seg / wz, row_end = std::min(end, (y + 1) * wz);
      std::size_t f_lo, f_hi;
      fringe_of_row(y, f_lo, f_hi);
      const std::size_t from = std::max(seg, f_lo), to = std::min(row_end, f_hi);
      // What is left out and differs goes into the unfed box: the next diff reads it again.
      auto leave_out = [&](std::size_t i0, std::size_t i1) {
        if (i0 >= i1 || std::memcmp(a + i0, b + i0, i1 - i0) == 0) return;
        const int yy = static_cast<int>(y);
        unfed_ = box_union(unfed_, CellBox{static_cast<int>(i0 - y * wz), yy, static_cast<int>(i1 - 1 - y * wz), yy});
      };
      if (from >= to) {
        leave_out(seg, row_end);
      } else {
        leave_out(seg, from);
        leave_out(to, row_end);
        append_cells(a, b, from, to, 0, thr, 255, out);
      }
      seg = row_end;
    }
  }
}

void ReplanningPolicy::remember(const GridPath& path) {
  previous_ = path;
  progress_ = 0;
  // The cost from each waypoint on, so a reuse answers in O(1) what summing
  // the rest of the path would take O(path) for.
  // The planner's path is legal on used_: each step costs the entry weight,
  // times √2 on a diagonal.
  const auto w = config_.model.weights();
  const std::size_t n = path.cells.size();
  remaining_cost_.assign(n, 0.0);
  for (std::size_t i = n; i-- > 1;) {
    const Cell a = path.cells[i - 1], b = path.cells[i];
    const double step = w[used_.at(b)] * (a.x != b.x && a.y != b.y ? kSqrt2 : 1.0);
    remaining_cost_[i - 1] = remaining_cost_[i] + step;
  }
}

void ReplanningPolicy::finish(PolicyResult& result, double resolution) {
  result.stats.path_cost = result.path.cost;
  result.stats.path_length = result.path.length_cells() * resolution;
}

PolicyResult ReplanningPolicy::plan_from_scratch(const Costmap& map, Cell start, Cell goal, Reason reason,
                                                 PolicyStats stats, const SearchLimits& limits) {
  PolicyResult result;
  auto t0 = Clock::now();
  if (&map != &used_) used_ = map;
  stats.update_us += us_since(t0);
  t0 = Clock::now();
  if (incremental_) {
    // plan() searches and extracts; time the extraction on its own.
    incremental_->plan(used_, start, goal, limits);
    const auto t1 = Clock::now();
    stats.search_us += std::chrono::duration<double, std::micro>(t1 - t0).count();
    result.path = incremental_->path();
    stats.extract_us += us_since(t1);
  } else {
    result.path = from_scratch_->plan(used_, start, goal, limits);
    stats.search_us += us_since(t0);
  }
  stats.reason = reason;
  stats.expanded += planner().stats().expanded;
  stats.updated += planner().stats().updated;
  scratch_expansions_ = planner().stats().expanded;
  result.stats = stats;
  has_previous_ = true;
  goal_ = goal;
  remember(result.path);
  finish(result, map.resolution);
  return result;
}

PolicyResult ReplanningPolicy::replan(Cell start, Reason reason, const std::vector<CellChange>& changes,
                                      PolicyStats stats, const SearchLimits& call_limits) {
  PolicyResult result;
  if (incremental_) {
    auto t0 = Clock::now();
    incremental_->apply(changes, start);
    stats.update_us = us_since(t0);
    t0 = Clock::now();
    const double mult = incremental_->next_repair_guided() ? config_.guided_budget : config_.repair_budget;
    const auto budget =
        static_cast<std::size_t>(mult * static_cast<double>(std::max<std::size_t>(scratch_expansions_, 1000)));
    // This repair's limits: the request's, the expansions capped by the
    // budget. Given to this call only, so no error can leave them behind.
    SearchLimits limits = call_limits;
    const bool budgeted = mult > 0 && (limits.max_expansions == 0 || budget < limits.max_expansions);
    if (budgeted) limits.max_expansions = budget;
    try {
      incremental_->repair(limits);
    } catch (const Timeout&) {
      if (!budgeted) throw;
      // Over budget: a new search is cheaper than finishing the repair.
      for (const auto& c : changes) used_.cells[c.index] = c.cost;
      stats.fallback = true;
      stats.expanded = incremental_->stats().expanded;
      stats.updated = incremental_->stats().updated;
      stats.search_us = us_since(t0);
      const Cell goal = goal_;
      return plan_from_scratch(used_, start, goal, reason, stats, call_limits);
    }
    stats.search_us = us_since(t0);
    stats.guided = incremental_->last_repair_guided();
    t0 = Clock::now();
    result.path = incremental_->path();
    stats.extract_us = us_since(t0);
  } else {
    auto t0 = Clock::now();
    for (const auto& c : changes) used_.cells[c.index] = c.cost;
    stats.update_us = us_since(t0);
    t0 = Clock::now();
    result.path = from_scratch_->plan(used_, start, goal_, call_limits);
    stats.search_us = us_since(t0);
  }
  stats.reason = reason;
  stats.expanded = planner().stats().expanded;
  stats.updated = planner().stats().updated;
  if (incremental_)
    for (const auto& c : changes) used_.cells[c.index] = c.cost;
  result.stats = stats;
  remember(result.path);
  finish(result, used_.resolution);
  return result;
}

PolicyResult ReplanningPolicy::request(const Costmap& map, Cell start, Cell goal_in, double goal_tolerance,
                                       const SnapshotChange* change, const CancelCheck* cancel) {
  PolicyStats stats;
  SearchLimits limits = config_.limits;
  if (cancel != nullptr) limits.cancel = cancel;
  try {
    if (!map.contains(start))
      throw StartOutsideMap("start cell (" + std::to_string(start.x) + ", " + std::to_string(start.y) +
                            ") is outside the " + std::to_string(map.width) + "x" + std::to_string(map.height) +
                            " map");
    if (!map.contains(goal_in))
      throw GoalOutsideMap("goal cell (" + std::to_string(goal_in.x) + ", " + std::to_string(goal_in.y) +
                           ") is outside the " + std::to_string(map.width) + "x" + std::to_string(map.height) + " map");
    const Cell goal = resolve_goal(map, config_.model, goal_in, goal_tolerance / map.resolution, limits);

    const std::optional<std::uint64_t> revision =
        change != nullptr ? std::optional<std::uint64_t>(change->revision) : std::nullopt;
    if (config_.always_plan || !has_previous_ || goal != goal_ || !map.same_geometry(used_)) {
      auto result = plan_from_scratch(map, start, goal, Reason::kInitial, stats, limits);
      exact_revision_ = revision;
      unfed_ = {};
      return result;
    }

    const auto t0 = Clock::now();
    CellBox box{0, 0, map.width - 1, map.height - 1};
    if (change != nullptr && exact_revision_ && *exact_revision_ == change->base_revision) {
      // Outside the window the snapshot is the base, which used_ equals.
      const CellBox& w = change->window;
      box = w.empty() ? CellBox{}
                      : CellBox{std::max(w.x0, 0), std::max(w.y0, 0), std::min(w.x1, map.width - 1),
                                std::min(w.y1, map.height - 1)};
      // And where the used costs were left unequal to that base (the fringe's catch-up).
      box = box_union(box, unfed_);
    }
    stats.compared_cells =
        box.empty() ? 0 : static_cast<std::size_t>(box.x1 - box.x0 + 1) * static_cast<std::size_t>(box.y1 - box.y0 + 1);
    stats.changed_cells = diff(map, box, config_.diff_threshold, config_.catch_up_below_threshold, changes_);
    stats.fed_cells = changes_.size();
    stats.diff_us = us_since(t0);
    if (stats.changed_cells > 0) {
      // Caught up (or threshold 0): used_ is now the snapshot, but for the
      // unfed box (the noise the fringe's catch-up left out), which the next
      // diff reads again. Otherwise it is no snapshot at all.
      const bool caught_up = config_.catch_up_below_threshold || config_.diff_threshold == 0;
      auto result = replan(start, Reason::kReplan, changes_, stats, limits);
      exact_revision_ = caught_up ? revision : std::nullopt;
      return result;
    }
    // Nothing differs at all (not merely below the threshold): used_ is this
    // snapshot too, and a later window can be relative to it.
    if (identical_ && revision) exact_revision_ = revision;

    // Unchanged costs: the rest of the previous path, if the robot is on it.
    // Walk forward from where the robot was last matched to the first waypoint
    // within tolerance, then on while it gets closer (the local minimum), so a
    // path that doubles back near itself is not short-cut.
    const auto t1 = Clock::now();
    const double tol_cells = config_.path_deviation_tolerance / map.resolution;
    auto dist = [&](std::size_t i) {
      return std::hypot(previous_.cells[i].x - start.x, previous_.cells[i].y - start.y);
    };
    std::size_t i = progress_;
    while (i < previous_.cells.size() && dist(i) > tol_cells) ++i;
    if (i == previous_.cells.size()) {
      stats.extract_us = us_since(t1);
      return replan(start, Reason::kDeviation, {}, stats, limits);
    }
    while (i + 1 < previous_.cells.size() && dist(i + 1) <= dist(i)) ++i;
    PolicyResult result;
    result.path.cells.assign(previous_.cells.begin() + static_cast<std::ptrdiff_t>(i), previous_.cells.end());
    result.path.cost = remaining_cost_[i];
    progress_ = i;
    stats.reason = Reason::kReuse;
    stats.extract_us = us_since(t1);
    result.stats = stats;
    finish(result, map.resolution);
    return result;
  } catch (const PlannerError& e) {
    reset();
    PolicyResult result;
    stats.reason = Reason::kError;
    stats.error = e.code();
    stats.error_message = e.what();
    stats.path_cost = 0.0;
    result.stats = stats;
    return result;
  }
}

}  // namespace alphanav::planner_core
