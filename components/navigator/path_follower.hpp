// Path following for a differential-drive robot: the navigator's goal checker
// and pure pursuit, without DDS. Plain structs in and out, every pose in one
// planar frame (the navigator's global_frame, REP-105 `map`): positions [m],
// angles [rad] counter-clockwise from +x (REP-103); commands are base_link
// velocities, linear [m/s] forward and angular [rad/s] counter-clockwise.
//
// One control step (PathFollower::step):
//  - goal checker (Nav2's stateful one): once within xy_tolerance of the goal
//    the position counts as reached for good (turning to the goal's yaw may
//    shift the robot a little); the goal is reached when the yaw is then
//    within yaw_tolerance. Meanwhile it turns in place toward the goal's yaw.
//  - otherwise pure pursuit on the path: the lookahead point is the first
//    path point, from the one closest to the robot on, at least `lookahead`
//    away (the last point near the end). Heading error to it above
//    rotate_threshold: turn in place, and keep turning until within a third
//    of it (hysteresis, so a plan that flips between two equal detours cannot
//    make the robot dither); else drive the pure pursuit arc.
//  - no path (none, too short, or stale: the caller decides): stop.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

namespace alphanav::navigation {

struct Pose2D {
  double x = 0, y = 0;  ///< [m]
  double yaw = 0;       ///< [rad]
};

struct Point2D {
  double x = 0, y = 0;  ///< [m]
};

/// A path from the robot toward the goal (the planner's poses, positions only).
using Path = std::vector<Point2D>;

struct Velocity2D {
  double linear = 0;   ///< [m/s] forward
  double angular = 0;  ///< [rad/s] counter-clockwise
};

struct FollowerParams {
  double lookahead = 0.3;         ///< [m] pure pursuit lookahead distance
  double rotate_threshold = 0.6;  ///< [rad] heading error to the lookahead point that turns in place
  double max_linear = 0.15;       ///< [m/s]
  double max_angular = 1.2;       ///< [rad/s]
  double xy_tolerance = 0.15;     ///< [m] position counts as reached within this
  double yaw_tolerance = 0.25;    ///< [rad] then the goal's yaw within this
};

/// The path point closest to (x, y) [m] and its distance [m]; {0, inf} for an empty path.
std::pair<std::size_t, double> closest_point(const Path& path, double x, double y);

/// The length [m] still to drive along `path` from (x, y): the distance to the
/// closest point plus the path from there to its end; inf for an empty path.
double remaining_length(const Path& path, double x, double y);

/// Pure pursuit with turning in place (see the file comment). Holds the
/// turn-in-place hysteresis between calls.
class PurePursuit {
 public:
  explicit PurePursuit(const FollowerParams& params) : p_(params) {}
  /// The command toward `path` from `robot`; zero for a path of fewer than 2 points.
  Velocity2D command(const Pose2D& robot, const Path& path);
  bool rotating() const { return rotating_; }
  void reset() { rotating_ = false; }
  /// New limits for the next commands; the turn-in-place state stays.
  void set_params(const FollowerParams& params) { p_ = params; }

 private:
  FollowerParams p_;
  bool rotating_ = false;
  double turn_sign_ = 1.0;
};

/// Nav2's stateful goal checker (see the file comment).
class GoalChecker {
 public:
  enum class State { kApproaching, kTurningToYaw, kReached };
  explicit GoalChecker(const FollowerParams& params) : p_(params) {}
  /// Where `robot` stands toward `goal`; remembers an xy arrival until reset().
  State update(const Pose2D& robot, const Pose2D& goal);
  /// The turn in place toward `goal_yaw` [rad]: slower near it, but never below
  /// 0.4 max_angular (what a step-driven robot still turns with).
  Velocity2D turn_to(double robot_yaw, double goal_yaw) const;
  bool xy_reached() const { return xy_reached_; }
  /// A new goal.
  void reset() { xy_reached_ = false; }
  /// New tolerances and limits; an xy arrival stays remembered.
  void set_params(const FollowerParams& params) { p_ = params; }

 private:
  FollowerParams p_;
  bool xy_reached_ = false;
};

class PathFollower {
 public:
  enum class Status {
    kFollowing,      ///< driving along the path
    kTurningToGoal,  ///< at the goal's position, turning to its yaw
    kReached,        ///< within both tolerances: the command is zero
    kNoPath,         ///< not at the goal and no usable path: the command is zero
  };
  struct Step {
    Velocity2D cmd;
    Status status = Status::kNoPath;
    double distance_to_goal = 0;  ///< [m] straight line
  };

  explicit PathFollower(const FollowerParams& params) : pursuit_(params), checker_(params) {}
  /// A new goal: forgets the xy arrival.
  void reset() {
    checker_.reset();
    pursuit_.reset();
  }
  /// New parameters (a running node's set_parameters) for the next steps; what
  /// the follower remembers (turning in place, the goal's xy reached) stays.
  void set_params(const FollowerParams& params) {
    pursuit_.set_params(params);
    checker_.set_params(params);
  }
  /// One control step. `path` is the plan to follow, or nullptr when there is
  /// none or it is stale: then the robot stops unless it is turning to the goal's yaw.
  Step step(const Pose2D& robot, const Pose2D& goal, const Path* path);

 private:
  PurePursuit pursuit_;
  GoalChecker checker_;
};

}  // namespace alphanav::navigation
