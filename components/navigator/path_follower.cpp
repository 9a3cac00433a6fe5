#include "path_follower.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace alphanav::navigation {
namespace {

double angle_diff(double to, double from) {
  return std::remainder(to - from, 2 * M_PI);
}

}  // namespace

std::pair<std::size_t, double> closest_point(const Path& path, double x, double y) {
  std::size_t closest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < path.size(); ++i) {
    const double d = std::hypot(path[i].x - x, path[i].y - y);
    if (d < best) {
      best = d;
      closest = i;
    }
  }
  return {closest, best};
}

double remaining_length(const Path& path, double x, double y) {
  const auto [closest, distance] = closest_point(path, x, y);
  double length = distance;
  for (std::size_t i = closest + 1; i < path.size(); ++i)
    length += std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
  return length;
}

Velocity2D PurePursuit::command(const Pose2D& robot, const Path& path) {
  if (path.size() < 2) return {};
  std::size_t target = closest_point(path, robot.x, robot.y).first;
  while (target + 1 < path.size() && std::hypot(path[target].x - robot.x, path[target].y - robot.y) < p_.lookahead)
    ++target;
  const double dx = path[target].x - robot.x, dy = path[target].y - robot.y;
  const double alpha = angle_diff(std::atan2(dy, dx), robot.yaw);  // heading error to the lookahead point
  if (std::abs(alpha) > p_.rotate_threshold || (rotating_ && std::abs(alpha) > p_.rotate_threshold / 3)) {
    if (!rotating_) turn_sign_ = alpha > 0 ? 1.0 : -1.0;  // keep the direction once turning
    rotating_ = true;
    return {0.0, turn_sign_ * p_.max_angular};
  }
  rotating_ = false;
  const double distance = std::max(std::hypot(dx, dy), 1e-3);
  // Slower the more the lookahead point is off the heading; the arc through it has curvature 2 sin(alpha) / distance.
  const double v = p_.max_linear * std::max(0.3, std::cos(alpha));
  const double w = std::clamp(2.0 * v * std::sin(alpha) / distance, -p_.max_angular, p_.max_angular);
  return {v, w};
}

GoalChecker::State GoalChecker::update(const Pose2D& robot, const Pose2D& goal) {
  if (std::hypot(goal.x - robot.x, goal.y - robot.y) <= p_.xy_tolerance) xy_reached_ = true;
  if (!xy_reached_) return State::kApproaching;
  return std::abs(angle_diff(goal.yaw, robot.yaw)) <= p_.yaw_tolerance ? State::kReached : State::kTurningToYaw;
}

Velocity2D GoalChecker::turn_to(double robot_yaw, double goal_yaw) const {
  const double error = angle_diff(goal_yaw, robot_yaw);
  const double w = std::clamp(2.0 * std::abs(error), 0.4 * p_.max_angular, p_.max_angular);
  return {0.0, error > 0 ? w : -w};
}

PathFollower::Step PathFollower::step(const Pose2D& robot, const Pose2D& goal, const Path* path) {
  Step out;
  out.distance_to_goal = std::hypot(goal.x - robot.x, goal.y - robot.y);
  switch (checker_.update(robot, goal)) {
    case GoalChecker::State::kReached:
      out.status = Status::kReached;
      return out;
    case GoalChecker::State::kTurningToYaw:
      out.status = Status::kTurningToGoal;
      out.cmd = checker_.turn_to(robot.yaw, goal.yaw);
      return out;
    case GoalChecker::State::kApproaching:
      break;
  }
  if (path == nullptr || path->size() < 2) {
    out.status = Status::kNoPath;
    return out;
  }
  out.status = Status::kFollowing;
  out.cmd = pursuit_.command(robot, *path);
  return out;
}

}  // namespace alphanav::navigation
