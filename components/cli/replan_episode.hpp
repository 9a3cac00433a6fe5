// One "two obstacles dropped onto the path" episode per event pair, at 2 Hz:
// initial plan, unchanged requests while the robot advances 0.1 m per request
// (0.2 m/s), a below-threshold noise request, event 1, event 2, goal change.
// The snapshots are numbered as a producer would (base, noisy, event 1,
// event 2), each with the box where it differs from the one before.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "alphanav/costmap_2d/inflation.hpp"
#include "alphanav/map_io/scenarios.hpp"
#include "alphanav/planner_core/replanning_policy.hpp"

namespace alphanav::cli {

struct EpisodeOptions {
  int diff_threshold = 5;                                             ///< [cost units]
  int reuse_requests = 4;                                             ///< unchanged requests before the noise one
  double advance_per_request = 0.1;                                   ///< [m] 0.2 m/s at 2 Hz
  double field_margin = planner_core::PolicyConfig{}.field_margin;    ///< PolicyConfig's, for D* Lite
  double guided_budget = planner_core::PolicyConfig{}.guided_budget;  ///< PolicyConfig's, for D* Lite
  /// Each request says where its snapshot differs from the one the policy's
  /// used costs equal (planner_core::SnapshotHistory), as a costmap producer
  /// that knows what it changed does; false: every diff reads the whole map.
  bool snapshot_windows = true;
  /// Each event's snapshot also carries fresh noise below the threshold, as a
  /// costmap built from depth does; its optimum is then a from-scratch A*'s
  /// (untimed) on the costs the policy planned on, not the events file's.
  bool noisy_events = false;
  /// PolicyConfig::catch_up_below_threshold.
  bool catch_up = planner_core::PolicyConfig{}.catch_up_below_threshold;
  /// PolicyConfig::catch_up_radius [m].
  double catch_up_radius = planner_core::PolicyConfig{}.catch_up_radius;
};

struct EpisodeRequest {
  int pair = 0;
  std::string kind;    ///< initial | reuse | noise | event1 | event2 | goal_change
  std::string reason;  ///< what the policy decided
  double us = 0;       ///< wall time of the request [µs]
  std::size_t expanded = 0, updated = 0, changed_cells = 0;
  std::size_t compared_cells = 0;  ///< cells the diff read
  bool guided = false;             ///< D* Lite answered with its guided search
  bool fallback = false;           ///< the repair went over budget and a new plan replaced it
  double diff_us = 0, update_us = 0, search_us = 0, extract_us = 0;  ///< the policy's own split [µs]
  double cost = 0;
  double opt_cost = NAN;  ///< the events file's opt_cost_after for event requests (noisy: A*'s on the used costs)
  std::string error;
};

/// False when the request failed, or its cost misses the events file's
/// optimum (printed with one decimal: 0.051 absolute, or 1e-5 relative).
inline bool meets_optimum(const EpisodeRequest& r) {
  if (!r.error.empty()) return false;
  return std::isnan(r.opt_cost) || std::abs(r.cost - r.opt_cost) <= std::max(0.051, 1e-5 * r.opt_cost);
}

/// "dstar_lite" | "dstar_lite_repair" (guided repair off) | "astar_diff" | "astar_always" | "dijkstra_diff" |
/// "dijkstra_always".
planner_core::PolicyConfig policy_for_run(const std::string& run, const EpisodeOptions& o);

std::vector<EpisodeRequest> run_episodes(planner_core::ReplanningPolicy& policy, const planner_core::Costmap& source,
                                         const costmap_2d::InflationParams& params,
                                         const std::vector<map_io::ReplanEvent>& events, const EpisodeOptions& o,
                                         int max_pairs);

}  // namespace alphanav::cli
