// The shared Nav2 benchmark scenarios (shared/benchmarks/nav2_maps/scenarios):
// start/goal pairs and "two obstacles dropped onto the path" events. Files
// give cells with y = image row; these loaders return costmap cells
// (y = height − 1 − row) for a map of `height` rows.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "alphanav/planner_core/costmap.hpp"

namespace alphanav::map_io {

struct PlanPair {
  int id = 0;
  planner_core::Cell start, goal;
};

struct ReplanEvent {
  int id = 0;  ///< pair id
  int ev = 0;  ///< 1 or 2 (cumulative)
  planner_core::Cell start, goal, robot;
  planner_core::CellBox obstacle;  ///< inclusive, costmap cells
  std::size_t changed_cells = 0;
  double opt_cost_before = 0.0, opt_cost_after = 0.0;
  std::size_t gdiff_cells = 0, gdiff_cells_in_focus = 0, astar_exp_after = 0;
};

std::vector<PlanPair> load_plan_pairs(const std::string& path, int height);
std::vector<ReplanEvent> load_replan_events(const std::string& path, int height);

}  // namespace alphanav::map_io
