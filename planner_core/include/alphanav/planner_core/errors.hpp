// Typed planning errors (as nav2_core's planner exceptions): the service maps
// each to an error code and a message naming what was wrong.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace alphanav::planner_core {

enum class ErrorCode : std::uint8_t {
  kNone = 0,
  kStartOutsideMap = 1,
  kGoalOutsideMap = 2,
  kStartOccupied = 3,
  kGoalOccupied = 4,
  kNoPath = 5,
  kTimeout = 6,
  kInvalidMap = 7,
  kCancelled = 8,
};

/// "start_outside_map", "no_path", ...
const char* error_code_name(ErrorCode code);

class PlannerError : public std::runtime_error {
 public:
  PlannerError(ErrorCode code, const std::string& what) : std::runtime_error(what), code_(code) {}
  ErrorCode code() const { return code_; }

 private:
  ErrorCode code_;
};

#define ALPHANAV_PLANNER_ERROR(Name, Code)                                          \
  class Name : public PlannerError {                                                \
   public:                                                                          \
    explicit Name(const std::string& what) : PlannerError(ErrorCode::Code, what) {} \
  }
ALPHANAV_PLANNER_ERROR(StartOutsideMap, kStartOutsideMap);
ALPHANAV_PLANNER_ERROR(GoalOutsideMap, kGoalOutsideMap);
ALPHANAV_PLANNER_ERROR(StartOccupied, kStartOccupied);
ALPHANAV_PLANNER_ERROR(GoalOccupied, kGoalOccupied);
ALPHANAV_PLANNER_ERROR(NoPath, kNoPath);
ALPHANAV_PLANNER_ERROR(Timeout, kTimeout);
ALPHANAV_PLANNER_ERROR(InvalidMap, kInvalidMap);
ALPHANAV_PLANNER_ERROR(Cancelled, kCancelled);  // SearchLimits::cancel said stop
#undef ALPHANAV_PLANNER_ERROR

}  // namespace alphanav::planner_core
