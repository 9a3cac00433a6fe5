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

// The wire's error codes are planner_core's, then the server's own for
// requests that never reach a planner; the core keeps its numbers, and this
// is where the two are held equal.
using planner_core::ErrorCode;
static_assert(static_cast<std::uint8_t>(ErrorCode::kNone) == c::ERROR_NONE);
static_assert(static_cast<std::uint8_t>(ErrorCode::kStartOutsideMap) == c::ERROR_START_OUTSIDE_MAP);
static_assert(static_cast<std::uint8_t>(ErrorCode::kGoalOutsideMap) == c::ERROR_GOAL_OUTSIDE_MAP);
static_assert(static_cast<std::uint8_t>(ErrorCode::kStartOccupied) == c::ERROR_START_OCCUPIED);
static_assert(static_cast<std::uint8_t>(ErrorCode::kGoalOccupied) == c::ERROR_GOAL_OCCUPIED);
static_assert(static_cast<std::uint8_t>(ErrorCode::kNoPath) == c::ERROR_NO_PATH);
static_assert(static_cast<std::uint8_t>(ErrorCode::kTimeout) == c::ERROR_TIMEOUT);
static_assert(static_cast<std::uint8_t>(ErrorCode::kInvalidMap) == c::ERROR_INVALID_MAP);
static_assert(static_cast<std::uint8_t>(ErrorCode::kCancelled) == c::ERROR_CANCELLED);

// A switch, so a new core code without a wire constant is a -Wswitch warning.
std::uint8_t wire_error(ErrorCode e) {
  switch (e) {
    case ErrorCode::kNone:
    case ErrorCode::kStartOutsideMap:
    case ErrorCode::kGoalOutsideMap:
    case ErrorCode::kStartOccupied:
    case ErrorCode::kGoalOccupied:
    case ErrorCode::kNoPath:
    case ErrorCode::kTimeout:
    case ErrorCode::kInvalidMap:
    case ErrorCode::kCancelled:
      return static_cast<std::uint8_t>(e);  // equal by the static_asserts above
  }
  return c::ERROR_INVALID_MAP;  // not reached: every enumerator is listed
}

const char* error_text(std::uint8_t error_code) {
  switch (error_code) {
    case c::ERROR_NONE:
    case c::ERROR_START_OUTSIDE_MAP:
    case c::ERROR_GOAL_OUTSIDE_MAP:
    case c::ERROR_START_OCCUPIED:
    case c::ERROR_GOAL_OCCUPIED:
    case c::ERROR_NO_PATH:
    case c::ERROR_TIMEOUT:
    case c::ERROR_INVALID_MAP:
    case c::ERROR_CANCELLED:
      return planner_core::error_code_name(static_cast<ErrorCode>(error_code));  // the core's own names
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
