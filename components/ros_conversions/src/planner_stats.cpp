#include "alphanav/ros_conversions/planner_stats.hpp"

namespace alphanav::ros_conversions {

namespace c = stats_codes;

const char* reason_text(std::uint8_t reason_code) {
  switch (reason_code) {
    case c::REASON_INITIAL:
      return "initial";
    case c::REASON_REPLAN:
      return "replan";
    case c::REASON_REUSE:
      return "reuse";
    case c::REASON_DEVIATION:
      return "deviation";
    case c::REASON_ERROR:
      return "error";
    default:
      return "unknown";
  }
}

const char* algorithm_text(std::uint8_t algorithm_code) {
  switch (algorithm_code) {
    case c::ALGORITHM_DSTAR_LITE:
      return "dstar_lite";
    case c::ALGORITHM_ASTAR:
      return "astar";
    case c::ALGORITHM_DIJKSTRA:
      return "dijkstra";
    default:
      return "unknown";
  }
}

const char* repair_text(std::uint8_t repair_code) {
  switch (repair_code) {
    case c::REPAIR_NONE:
      return "";
    case c::REPAIR_GUIDED:
      return "guided";
    case c::REPAIR_DSTAR_LITE:
      return "dstar_lite";
    case c::REPAIR_NEW_PLAN:
      return "new_plan";
    case c::REPAIR_SEARCH:
      return "search";
    default:
      return "unknown";
  }
}

const char* error_text(std::uint8_t error_code) {
  switch (error_code) {
    case c::ERROR_NONE:
      return "none";
    case c::ERROR_START_OUTSIDE_MAP:
      return "start_outside_map";
    case c::ERROR_GOAL_OUTSIDE_MAP:
      return "goal_outside_map";
    case c::ERROR_START_OCCUPIED:
      return "start_occupied";
    case c::ERROR_GOAL_OCCUPIED:
      return "goal_occupied";
    case c::ERROR_NO_PATH:
      return "no_path";
    case c::ERROR_TIMEOUT:
      return "timeout";
    case c::ERROR_INVALID_MAP:
      return "invalid_map";
    case c::ERROR_NO_COSTMAP:
      return "no_costmap";
    case c::ERROR_STALE_COSTMAP:
      return "stale_costmap";
    case c::ERROR_BAD_REQUEST:
      return "bad_request";
    case c::ERROR_MAP_TOO_LARGE:
      return "map_too_large";
    default:
      return "unknown";
  }
}

void set_reason(alphanav_msgs::msg::PlannerStats& s, std::uint8_t reason_code) {
  s.reason_code(reason_code);
  s.reason(reason_text(reason_code));
}

void set_algorithm(alphanav_msgs::msg::PlannerStats& s, std::uint8_t algorithm_code) {
  s.algorithm_code(algorithm_code);
  s.algorithm(algorithm_text(algorithm_code));
}

void set_repair(alphanav_msgs::msg::PlannerStats& s, std::uint8_t repair_code) {
  s.repair_code(repair_code);
  s.repair(repair_text(repair_code));
}

}  // namespace alphanav::ros_conversions
