// The planner_server's parameters: one struct per concern, each declared in
// one function beside it with its defaults, ranges and description, as
// Nav2's ParameterHandler does. PolicyConfig and CostModel are planner_core's
// (they know nothing of the runtime); declaring them is the adapter's job.
//
// Keys are flat (README lists them): the policy's and the cost model's at the
// top level beside the server's own.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "alphanav/planner_core/replanning_policy.hpp"
#include "alphanav/runtime/parameters.hpp"

namespace alphanav::components {

/// How a path's cost is counted (planner_core::CostModel).
inline planner_core::CostModel declare_cost_model_params(const runtime::ParameterScope& p) {
  using runtime::describe;
  planner_core::CostModel out;
  out.neutral_cost = p.declare("neutral_cost", out.neutral_cost,
                               describe("[cost units] cost of one cell length through free space").range(1e-3, 1e6));
  out.cost_factor = p.declare("cost_factor", out.cost_factor,
                              describe("[cost units] extra cost per unit of the costmap value").range(0.0, 1e4));
  out.allow_unknown =
      p.declare("allow_unknown", out.allow_unknown, describe("plan through unknown space (as cost 253)"));
  return out;
}

/// When a request is answered by a new plan, a repair or the last path
/// (planner_core::ReplanningPolicy), and with which planner.
inline planner_core::PolicyConfig declare_policy_params(const runtime::ParameterScope& p) {
  using runtime::describe;
  planner_core::PolicyConfig out;
  out.algorithm = planner_core::parse_algorithm(
      p.declare<std::string>("algorithm", planner_core::algorithm_name(out.algorithm),
                             describe("planner").choices({"dstar_lite", "astar", "dijkstra"})));
  out.always_plan =
      p.declare<std::string>(
          "policy", out.always_plan ? "always" : "diff",
          describe("diff: the paper's method; always: plan every request").choices({"diff", "always"})) == "always";
  out.diff_threshold = static_cast<int>(
      p.declare<std::int64_t>("diff_threshold", out.diff_threshold,
                              describe("[cost units] a cell changed when its cost moved by more (settable while "
                                       "running: each planner's next request then plans anew)")
                                  .range(0, 253)
                                  .dynamic()));
  out.path_deviation_tolerance =
      p.declare("path_deviation_tolerance", out.path_deviation_tolerance,
                describe("[m] a robot farther from the path gets a new plan").range(0.0, 100.0));
  out.catch_up_below_threshold =
      p.declare("catch_up_below_threshold", out.catch_up_below_threshold,
                describe("a replan also feeds the cells that changed by less than diff_threshold"));
  out.catch_up_radius =
      p.declare("catch_up_radius", out.catch_up_radius,
                describe("[m] the catch-up reaches this far from a cell past diff_threshold (the costmap's "
                         "inflation_radius; negative: the whole map)")
                    .range(-1.0, 1000.0));
  out.guided_repair =
      p.declare("guided_repair", out.guided_repair,
                describe("D* Lite answers raised costs with a forward search on its cost-to-goal field"));
  out.repair_budget =
      p.declare("repair_budget", out.repair_budget,
                describe("[x the last new plan's expansions] a repair over this is replaced by a new plan (0: never)")
                    .range(0.0, 1e6));
  out.guided_budget = p.declare("guided_budget", out.guided_budget,
                                describe("[x the last new plan's expansions] repair_budget for D* Lite's guided "
                                         "search (0: never)")
                                    .range(0.0, 1e6));
  out.field_margin = p.declare(
      "field_margin", out.field_margin,
      describe("[fraction] D* Lite's first plan covers paths this much dearer (faster repairs)").range(0.0, 10.0));
  out.model = declare_cost_model_params(p);
  // The core's default is no deadline; a server answers within one.
  out.limits.max_seconds = p.declare("max_planning_time", 1.0, describe("[s] per request (0: none)").range(0.0, 600.0));
  return out;
}

/// The ComputePathToPose action, as Nav2's planner_server serves it.
struct ActionParams {
  std::string action_name = "compute_path_to_pose";
  std::string through_poses_action_name = "compute_path_through_poses";
  std::size_t max_through_poses = 32;  ///< legs of one ComputePathThroughPoses goal, at most
  /// [s] a finished goal's result is kept this long: Nav2 Jazzy's planner_server
  /// default (Humble's rcl default is 900 s, counted from acceptance). bt_navigator
  /// asks for the result as soon as a goal is accepted; a long timeout only holds
  /// every replanned goal's path (one a second) and lengthens each status array.
  double result_timeout = 10.0;
  double tolerance = 0.5;                      ///< [m] goal tolerance (NavFn's GridBased.tolerance)
  std::string robot_base_frame = "base_link";  ///< the start when a goal's use_start is false
  double transform_tolerance = 0.5;            ///< [s] max age of that transform
};

inline ActionParams declare_action_params(const runtime::ParameterScope& p) {
  using runtime::describe;
  ActionParams out;
  out.action_name = p.declare("action_name", out.action_name,
                              describe("nav2_msgs/action/ComputePathToPose served here (bt_navigator's name)"));
  out.through_poses_action_name =
      p.declare("through_poses_action_name", out.through_poses_action_name,
                describe("nav2_msgs/action/ComputePathThroughPoses served here (bt_navigator's name)"));
  out.max_through_poses = static_cast<std::size_t>(p.declare<std::int64_t>(
      "max_through_poses", static_cast<std::int64_t>(out.max_through_poses),
      describe("poses one ComputePathThroughPoses goal may give (each leg keeps its own planner state)")
          .range(1.0, 1024.0)));
  out.result_timeout =
      p.declare("action_server_result_timeout", out.result_timeout,
                describe("[s] how long a finished goal's result is kept for get_result").range(0.0, 1e7));
  out.tolerance = p.declare("tolerance", out.tolerance, describe("[m] the action's goal tolerance").range(0.0, 1e3));
  out.robot_base_frame = p.declare("robot_base_frame", out.robot_base_frame,
                                   describe("a goal without use_start starts at this frame's pose (/tf)"));
  out.transform_tolerance =
      p.declare("transform_tolerance", out.transform_tolerance,
                describe("[s] max age of the costmap frame -> robot_base_frame transform").range(0.0, 1e3));
  return out;
}

/// Nav2's planner_plugins: the planner_ids a goal may name, in order, each
/// with `<id>.algorithm` (default: the top-level `algorithm`) and the
/// top-level policy otherwise. The first also answers GetPlan.
struct PlannerPlugin {
  std::string id;
  planner_core::PolicyConfig policy;
};

inline std::vector<PlannerPlugin> declare_planner_plugins(const runtime::ParameterScope& p,
                                                          const planner_core::PolicyConfig& base) {
  using runtime::describe;
  const auto ids = p.declare<std::vector<std::string>>(
      "planner_plugins", {"GridBased"}, describe("the planner_ids goals may name; each has <id>.algorithm"));
  if (ids.empty()) throw p.invalid("planner_plugins", "at least one planner is needed");
  std::vector<PlannerPlugin> out;
  for (const std::string& id : ids) {
    if (id.empty() || id.find_first_of(". /") != std::string::npos)
      throw p.invalid("planner_plugins", "'" + id + "' is not a planner_id (no '.', '/' or spaces, not empty)");
    for (const auto& o : out)
      if (o.id == id) throw p.invalid("planner_plugins", "'" + id + "' is listed twice");
    PlannerPlugin plugin{id, base};
    plugin.policy.algorithm = planner_core::parse_algorithm(p.scope(id).declare<std::string>(
        "algorithm", planner_core::algorithm_name(base.algorithm),
        describe("planner of this planner_id").choices({"dstar_lite", "astar", "dijkstra"})));
    out.push_back(std::move(plugin));
  }
  return out;
}

/// Every parameter of the planner_server node.
struct PlannerServerParams {
  planner_core::PolicyConfig policy;
  std::size_t max_map_cells = 25000000;           ///< [cells] bigger costmaps are refused
  double costmap_timeout = 5.0;                   ///< [s] older costmaps are stale (0: never)
  std::string costmap_encoding = "nav2_costmap";  ///< "nav2_costmap" or "map" (ros_conversions::OccupancyEncoding)
  std::string costmap_topic = "costmap";
  /// What costmap_topic carries: "occupancy_grid" (nav_msgs/OccupancyGrid, each one whole),
  /// "occupancy_grid_updates" (the same, patched by map_msgs/OccupancyGridUpdate on
  /// <costmap_topic>_updates), "costmap_raw" (nav2_msgs/Costmap, patched by nav2_msgs/CostmapUpdate
  /// on <costmap_topic>_updates: Nav2's global_costmap/costmap_raw).
  std::string costmap_type = "occupancy_grid";
  std::string service_name = "plan";
  std::string path_topic = "plan";
  std::string stats_topic = "planner/stats";
  ActionParams action;
  std::vector<PlannerPlugin> planners;  ///< from planner_plugins: at least one
};

inline PlannerServerParams declare_planner_server_params(const runtime::ParameterScope& p) {
  using runtime::describe;
  PlannerServerParams out;
  out.policy = declare_policy_params(p);
  out.max_map_cells =
      static_cast<std::size_t>(p.declare<std::int64_t>("max_map_cells", static_cast<std::int64_t>(out.max_map_cells),
                                                       describe("[cells] refuse bigger costmaps").range(1.0, 4e9)));
  out.costmap_timeout = p.declare("costmap_timeout", out.costmap_timeout,
                                  describe("[s] older costmaps are stale (0: never)").range(0.0, 1e6));
  out.costmap_encoding = p.declare("costmap_encoding", out.costmap_encoding,
                                   describe("how occupancy values map back to costs").choices({"nav2_costmap", "map"}));
  out.costmap_topic = p.declare("costmap_topic", out.costmap_topic, describe("the costmap to plan on, latched"));
  out.costmap_type =
      p.declare("costmap_type", out.costmap_type,
                describe("what costmap_topic carries, and whether update windows come on <costmap_topic>_updates")
                    .choices({"occupancy_grid", "occupancy_grid_updates", "costmap_raw"}));
  out.service_name = p.declare("service_name", out.service_name, describe("nav_msgs/srv/GetPlan served here"));
  out.path_topic = p.declare("path_topic", out.path_topic, describe("nav_msgs/Path, every answer"));
  out.stats_topic = p.declare("stats_topic", out.stats_topic, describe("alphanav_msgs/PlannerStats, one per request"));
  out.action = declare_action_params(p);
  out.planners = declare_planner_plugins(p, out.policy);
  return out;
}

}  // namespace alphanav::components
