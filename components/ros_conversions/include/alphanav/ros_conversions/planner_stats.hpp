// The codes alphanav_msgs/msg/PlannerStats carries (error_code, reason_code,
// algorithm_code, repair_code: the IDL's PlannerStats_Constants) and the text
// beside each. Programs compare codes (`s.reason_code() ==
// stats_codes::REASON_REPLAN`), never the strings; the setters write a code
// and its text together, so the two fields of a message always agree.
#pragma once

#include <alphanav_msgs/msg/PlannerStats.h>

#include <cstdint>

#include "alphanav/planner_core/errors.hpp"

namespace alphanav::ros_conversions {

/// ERROR_*, REASON_*, ALGORITHM_*, REPAIR_* as the IDL defines them.
namespace stats_codes = alphanav_msgs::msg::PlannerStats_Constants;

/// "initial", "replan", "reuse", "deviation", "error"; "unknown" for any other value.
const char* reason_text(std::uint8_t reason_code);
/// "dstar_lite", "astar", "dijkstra"; "unknown" for any other value.
const char* algorithm_text(std::uint8_t algorithm_code);
/// "guided", "dstar_lite", "new_plan", "search"; "" for REPAIR_NONE; "unknown" for any other value.
const char* repair_text(std::uint8_t repair_code);
/// The wire code of a planner_core error: the wire's first ERROR_* are
/// planner_core's codes, held equal in planner_stats.cpp.
std::uint8_t wire_error(planner_core::ErrorCode e);

/// "none", planner_core's error names ("no_path", ...), then "no_costmap",
/// "stale_costmap", "bad_request", "map_too_large"; "unknown" for any other value.
const char* error_text(std::uint8_t error_code);

/// [µs] the planner's own time for the request: its diff, update, search and
/// extraction phases (what PlannerStats times), the wire's transfer not included.
inline double planning_us(const alphanav_msgs::msg::PlannerStats& s) {
  return s.diff_us() + s.update_us() + s.search_us() + s.extract_us();
}

/// Each sets the code and its text field.
void set_reason(alphanav_msgs::msg::PlannerStats& s, std::uint8_t reason_code);
void set_algorithm(alphanav_msgs::msg::PlannerStats& s, std::uint8_t algorithm_code);
void set_repair(alphanav_msgs::msg::PlannerStats& s, std::uint8_t repair_code);

}  // namespace alphanav::ros_conversions
