// PlannerStats' codes and texts: each code's text is the string the wire
// carried before the codes (readers of the text see no change), the setters
// keep code and text together, and the wire's error codes are planner_core's.
#include <catch2/catch.hpp>

#include <string>

#include "alphanav/planner_core/errors.hpp"
#include "alphanav/ros_conversions/planner_stats.hpp"

using namespace alphanav;
namespace codes = ros_conversions::stats_codes;

TEST_CASE("PlannerStats codes: each has the text the wire carried, and unknown values say so") {
  CHECK(std::string(ros_conversions::reason_text(codes::REASON_INITIAL)) == "initial");
  CHECK(std::string(ros_conversions::reason_text(codes::REASON_REPLAN)) == "replan");
  CHECK(std::string(ros_conversions::reason_text(codes::REASON_REUSE)) == "reuse");
  CHECK(std::string(ros_conversions::reason_text(codes::REASON_DEVIATION)) == "deviation");
  CHECK(std::string(ros_conversions::reason_text(codes::REASON_ERROR)) == "error");
  CHECK(std::string(ros_conversions::reason_text(codes::REASON_UNKNOWN)) == "unknown");
  CHECK(std::string(ros_conversions::algorithm_text(codes::ALGORITHM_DSTAR_LITE)) == "dstar_lite");
  CHECK(std::string(ros_conversions::algorithm_text(codes::ALGORITHM_ASTAR)) == "astar");
  CHECK(std::string(ros_conversions::algorithm_text(codes::ALGORITHM_DIJKSTRA)) == "dijkstra");
  CHECK(std::string(ros_conversions::algorithm_text(200)) == "unknown");
  CHECK(std::string(ros_conversions::repair_text(codes::REPAIR_NONE)).empty());
  CHECK(std::string(ros_conversions::repair_text(codes::REPAIR_GUIDED)) == "guided");
  CHECK(std::string(ros_conversions::repair_text(codes::REPAIR_DSTAR_LITE)) == "dstar_lite");
  CHECK(std::string(ros_conversions::repair_text(codes::REPAIR_NEW_PLAN)) == "new_plan");
  CHECK(std::string(ros_conversions::repair_text(codes::REPAIR_SEARCH)) == "search");
  CHECK(std::string(ros_conversions::error_text(codes::ERROR_NO_COSTMAP)) == "no_costmap");
  CHECK(std::string(ros_conversions::error_text(codes::ERROR_STALE_COSTMAP)) == "stale_costmap");
  CHECK(std::string(ros_conversions::error_text(codes::ERROR_BAD_REQUEST)) == "bad_request");
  CHECK(std::string(ros_conversions::error_text(codes::ERROR_MAP_TOO_LARGE)) == "map_too_large");
  CHECK(std::string(ros_conversions::error_text(codes::ERROR_CANCELLED)) == "cancelled");
  CHECK(std::string(ros_conversions::error_text(9)) == "unknown");
}

TEST_CASE("PlannerStats codes: planner_core's error codes are the wire's 0-7, with the same names") {
  using planner_core::ErrorCode;
  const std::pair<ErrorCode, std::uint8_t> pairs[] = {
      {ErrorCode::kNone, codes::ERROR_NONE},
      {ErrorCode::kStartOutsideMap, codes::ERROR_START_OUTSIDE_MAP},
      {ErrorCode::kGoalOutsideMap, codes::ERROR_GOAL_OUTSIDE_MAP},
      {ErrorCode::kStartOccupied, codes::ERROR_START_OCCUPIED},
      {ErrorCode::kGoalOccupied, codes::ERROR_GOAL_OCCUPIED},
      {ErrorCode::kNoPath, codes::ERROR_NO_PATH},
      {ErrorCode::kTimeout, codes::ERROR_TIMEOUT},
      {ErrorCode::kInvalidMap, codes::ERROR_INVALID_MAP},
      {ErrorCode::kCancelled, codes::ERROR_CANCELLED},
  };
  for (const auto& [core, wire] : pairs) {
    CHECK(static_cast<int>(core) == static_cast<int>(wire));
    CHECK(std::string(ros_conversions::error_text(wire)) == planner_core::error_code_name(core));
  }
  // The server's own codes stay clear of the core's.
  for (const auto server :
       {codes::ERROR_NO_COSTMAP, codes::ERROR_STALE_COSTMAP, codes::ERROR_BAD_REQUEST, codes::ERROR_MAP_TOO_LARGE})
    CHECK(server >= 20);
}

TEST_CASE("PlannerStats setters write a code and its text together") {
  alphanav_msgs::msg::PlannerStats s;
  ros_conversions::set_reason(s, codes::REASON_REPLAN);
  ros_conversions::set_algorithm(s, codes::ALGORITHM_ASTAR);
  ros_conversions::set_repair(s, codes::REPAIR_SEARCH);
  CHECK(s.reason_code() == codes::REASON_REPLAN);
  CHECK(s.reason() == "replan");
  CHECK(s.algorithm_code() == codes::ALGORITHM_ASTAR);
  CHECK(s.algorithm() == "astar");
  CHECK(s.repair_code() == codes::REPAIR_SEARCH);
  CHECK(s.repair() == "search");
  // A default message claims nothing.
  const alphanav_msgs::msg::PlannerStats blank;
  CHECK(blank.reason_code() == codes::REASON_UNKNOWN);
  CHECK(blank.algorithm_code() == codes::ALGORITHM_UNKNOWN);
  CHECK(blank.repair_code() == codes::REPAIR_NONE);
  CHECK(blank.error_code() == codes::ERROR_NONE);
}
