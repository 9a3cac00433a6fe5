#include "replan_episode.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

#include "alphanav/planner_core/astar.hpp"
#include "bench_support.hpp"

namespace alphanav::cli {

using namespace planner_core;
using costmap_2d::InflationParams;
using costmap_2d::Inflator;

PolicyConfig policy_for_run(const std::string& run, const EpisodeOptions& o) {
  PolicyConfig c;
  c.diff_threshold = o.diff_threshold;
  c.catch_up_below_threshold = o.catch_up;
  c.catch_up_radius = o.catch_up_radius;
  if (run == "dstar_lite" || run == "dstar_lite_repair") {
    c.algorithm = Algorithm::kDStarLite;
    c.guided_repair = run == "dstar_lite";
    c.field_margin = o.field_margin;
    c.guided_budget = o.guided_budget;
  } else if (run == "astar_diff" || run == "astar_always") {
    c.algorithm = Algorithm::kAStar;
    c.always_plan = run == "astar_always";
  } else if (run == "dijkstra_diff" || run == "dijkstra_always") {
    c.algorithm = Algorithm::kDijkstra;
    c.always_plan = run == "dijkstra_always";
  } else {
    throw UsageError(
        "unknown run '" + run +
        "' (expected dstar_lite, dstar_lite_repair, astar_diff, astar_always, dijkstra_diff, dijkstra_always)");
  }
  return c;
}

std::vector<EpisodeRequest> run_episodes(ReplanningPolicy& policy, const Costmap& source, const InflationParams& params,
                                         const std::vector<map_io::ReplanEvent>& events, const EpisodeOptions& o,
                                         int max_pairs) {
  std::vector<EpisodeRequest> out;
  Inflator inflator(params, source.resolution);
  Costmap base;
  inflator.inflate(source, base);
  std::mt19937 rng(42);
  SnapshotHistory history;
  // The noisy events' reference (untimed): one planner, so its per-cell
  // state is allocated once, not per event.
  AStarPlanner reference(policy.config().model);
  std::uint64_t revision = 0;
  const int step = std::max(1, static_cast<int>(std::lround(o.advance_per_request / source.resolution)));
  int pairs = 0;
  for (std::size_t i = 0; i + 1 < events.size(); ++i) {
    const auto& e1 = events[i];
    const auto& e2 = events[i + 1];
    if (e1.ev != 1 || e2.ev != 2 || e1.id != e2.id) continue;
    if (max_pairs > 0 && pairs >= max_pairs) break;
    ++pairs;
    policy.reset();
    history.clear();
    const Costmap* published = nullptr;
    // A new snapshot (untimed: the producer's side): its revision, and where
    // it differs from the one before.
    auto publish = [&](const Costmap& snapshot) {
      history.add(++revision, published ? differing_box(*published, snapshot) : CellBox{});
      published = &snapshot;
    };
    auto request = [&](const Costmap& map, Cell robot, Cell goal, const char* kind, double opt) {
      const SnapshotChange change = history.since(policy.exact_revision());
      const auto t0 = BenchClock::now();
      const PolicyResult r = policy.request(map, robot, goal, 0.0, o.snapshot_windows ? &change : nullptr);
      EpisodeRequest q;
      q.us = micros(t0, BenchClock::now());
      q.pair = e1.id;
      q.kind = kind;
      q.reason = reason_name(r.stats.reason);
      q.expanded = r.stats.expanded;
      q.updated = r.stats.updated;
      q.guided = r.stats.guided;
      q.fallback = r.stats.fallback;
      q.diff_us = r.stats.diff_us;
      q.update_us = r.stats.update_us;
      q.search_us = r.stats.search_us;
      q.extract_us = r.stats.extract_us;
      q.changed_cells = r.stats.changed_cells;
      q.compared_cells = r.stats.compared_cells;
      q.cost = r.path.cost;
      q.opt_cost = opt;
      q.error = r.stats.error_message;
      out.push_back(q);
      return r;
    };
    // The episode starts where event 1's robot stands (its path is what the
    // obstacles are dropped onto).
    publish(base);
    const PolicyResult first = request(base, e1.robot, e1.goal, "initial", e1.opt_cost_before);
    Cell robot = e1.robot;
    for (int k = 1; k <= o.reuse_requests && !first.path.cells.empty(); ++k) {
      const std::size_t at = std::min(first.path.cells.size() - 1, static_cast<std::size_t>(k * step));
      robot = first.path.cells[at];
      request(base, robot, e1.goal, "reuse", NAN);
    }
    std::uniform_int_distribution<std::size_t> cell(0, base.size() - 1);
    std::uniform_int_distribution<int> delta(-o.diff_threshold, o.diff_threshold);
    // Noise on 1 % of the cells, relative to the clean map (never
    // accumulated), so no cell moves by more than the threshold.
    auto add_noise = [&](const Costmap& clean, Costmap& noisy_copy) {
      noisy_copy = clean;
      for (std::size_t n = 0; n < clean.size() / 100; ++n) {
        const std::size_t k = cell(rng);
        const int c = clean.cells[k];
        if (c < 240) noisy_copy.cells[k] = static_cast<std::uint8_t>(std::clamp(c + delta(rng), 0, 240));
      }
    };
    Costmap noisy;
    add_noise(base, noisy);
    publish(noisy);
    request(noisy, robot, e1.goal, "noise", NAN);
    // Two buffers, so the producer can compare each snapshot with the last.
    Costmap src = source, event_maps[2] = {base, base}, noisy_events[2];
    for (int k = 0; k < 2; ++k) {
      const auto* e = k == 0 ? &e1 : &e2;
      for (int y = e->obstacle.y0; y <= e->obstacle.y1; ++y)
        for (int x = e->obstacle.x0; x <= e->obstacle.x1; ++x) src.at({x, y}) = cost::kLethal;
      if (k == 1) event_maps[1] = event_maps[0];
      inflator.reinflate(src, e->obstacle, event_maps[k]);
      const Costmap* snapshot = &event_maps[k];
      if (o.noisy_events) {
        add_noise(event_maps[k], noisy_events[k]);
        snapshot = &noisy_events[k];
      }
      publish(*snapshot);
      request(*snapshot, e->robot, e->goal, k == 0 ? "event1" : "event2", o.noisy_events ? NAN : e->opt_cost_after);
      if (o.noisy_events) {
        // Without the catch-up the policy plans on costs within the threshold
        // of the snapshot: its optimum is a new A*'s on those.
        try {
          out.back().opt_cost = reference.plan(policy.used(), e->robot, e->goal).cost;
        } catch (const PlannerError&) {
          out.back().opt_cost = -1.0;  // no path on what it used: counted as a miss
        }
      }
    }
    const Costmap& costmap = o.noisy_events ? noisy_events[1] : event_maps[1];
    request(costmap, e2.robot, e1.start, "goal_change", NAN);
  }
  return out;
}

}  // namespace alphanav::cli
