// The navigator's path follower without DDS: pure pursuit geometry, turning
// in place with hysteresis, the stateful goal checker, and stopping without a path.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "path_follower.hpp"

using namespace alphanav::navigation;

namespace {

// A straight path from (x0, y0) to (x1, y1), a point every `step` [m].
Path line(double x0, double y0, double x1, double y1, double step = 0.05) {
  const double length = std::hypot(x1 - x0, y1 - y0);
  const int n = static_cast<int>(std::ceil(length / step));
  Path p;
  for (int i = 0; i <= n; ++i) p.push_back({x0 + (x1 - x0) * i / n, y0 + (y1 - y0) * i / n});
  return p;
}

FollowerParams params() {
  FollowerParams p;
  p.lookahead = 0.3;
  p.rotate_threshold = 0.6;
  p.max_linear = 0.15;
  p.max_angular = 1.2;
  p.xy_tolerance = 0.15;
  p.yaw_tolerance = 0.25;
  return p;
}

}  // namespace

TEST_CASE("closest point and remaining length along a path") {
  const Path p = line(0, 0, 2, 0, 0.5);  // 0, 0.5, 1, 1.5, 2
  const auto [i, d] = closest_point(p, 1.1, 0.2);
  CHECK(i == 2);
  CHECK(d == Approx(std::hypot(0.1, 0.2)));
  CHECK(remaining_length(p, 1.1, 0.2) == Approx(std::hypot(0.1, 0.2) + 1.0));
  CHECK(std::isinf(remaining_length({}, 0, 0)));
}

TEST_CASE("pure pursuit: straight ahead drives at max_linear without turning") {
  PurePursuit pursuit(params());
  const auto cmd = pursuit.command({0, 0, 0}, line(0, 0, 2, 0));
  CHECK(cmd.linear == Approx(0.15));
  CHECK(cmd.angular == Approx(0.0).margin(1e-12));
  CHECK_FALSE(pursuit.rotating());
}

TEST_CASE("pure pursuit: the arc through the lookahead point, its curvature 2 sin(alpha) / distance") {
  PurePursuit pursuit(params());
  // The path runs along y = 0.1; the robot at the origin, facing +x. The first
  // point at least 0.3 m away is (0.3, 0.1): alpha = atan2(0.1, 0.3).
  const Path p = line(0, 0.1, 2, 0.1);
  const auto cmd = pursuit.command({0, 0, 0}, p);
  const double alpha = std::atan2(0.1, 0.3), distance = std::hypot(0.3, 0.1);
  const double v = 0.15 * std::cos(alpha);
  CHECK(cmd.linear == Approx(v));
  CHECK(cmd.angular == Approx(2 * v * std::sin(alpha) / distance));
  CHECK(cmd.angular > 0);  // left: counter-clockwise (REP-103)
  // Mirrored: the path on the right turns clockwise.
  CHECK(pursuit.command({0, 0, 0}, line(0, -0.1, 2, -0.1)).angular == Approx(-cmd.angular));
}

TEST_CASE("pure pursuit: a heading error above rotate_threshold turns in place, with hysteresis") {
  PurePursuit pursuit(params());
  const Path behind_left = line(0, 0, 0, 2);  // straight up: 90° to the left of a robot facing +x
  auto cmd = pursuit.command({0, 0, 0}, behind_left);
  CHECK(cmd.linear == 0.0);
  CHECK(cmd.angular == Approx(1.2));
  CHECK(pursuit.rotating());
  // Turned to 0.4 rad off (below the 0.6 threshold, above a third of it): keeps turning the same way.
  cmd = pursuit.command({0, 0, M_PI / 2 - 0.4}, behind_left);
  CHECK(cmd.linear == 0.0);
  CHECK(cmd.angular == Approx(1.2));
  // Within a third of the threshold: drives.
  cmd = pursuit.command({0, 0, M_PI / 2 - 0.1}, behind_left);
  CHECK(cmd.linear > 0.0);
  CHECK_FALSE(pursuit.rotating());
  // Not turning yet, 0.4 rad off: below the threshold, so it drives on the arc.
  PurePursuit fresh(params());
  CHECK(fresh.command({0, 0, M_PI / 2 - 0.4}, behind_left).linear > 0.0);
}

TEST_CASE("pure pursuit: once turning, the direction holds though the error changes sign") {
  PurePursuit pursuit(params());
  const Path ahead = line(0, 0, 2, 0);
  CHECK(pursuit.command({0, 0, -2.0}, ahead).angular > 0);  // path 2 rad to the left: counter-clockwise
  // The plan flips to a detour 0.8 rad to the right (above a third of the threshold): still counter-clockwise.
  CHECK(pursuit.command({0, 0, -2.0}, line(0, 0, 2 * std::cos(-2.8), 2 * std::sin(-2.8))).angular > 0);
  // A robot that was not turning goes the short way: clockwise.
  PurePursuit fresh(params());
  CHECK(fresh.command({0, 0, -2.0}, line(0, 0, 2 * std::cos(-2.8), 2 * std::sin(-2.8))).angular < 0);
}

TEST_CASE("pure pursuit: near the end the lookahead point is the last point") {
  PurePursuit pursuit(params());
  const Path p = line(0, 0, 1, 0);
  // 0.1 m before the end, slightly off to the right: it steers to the end point (1, 0), not beyond.
  const auto cmd = pursuit.command({0.9, -0.02, 0}, p);
  const double alpha = std::atan2(0.02, 0.1), distance = std::hypot(0.1, 0.02);
  const double v = 0.15 * std::cos(alpha);
  CHECK(cmd.linear == Approx(v));
  CHECK(cmd.angular == Approx(std::clamp(2 * v * std::sin(alpha) / distance, -1.2, 1.2)));
}

TEST_CASE("pure pursuit: fewer than two path points is a stop") {
  PurePursuit pursuit(params());
  CHECK(pursuit.command({0, 0, 0}, {}).linear == 0.0);
  const auto cmd = pursuit.command({0, 0, 0}, {{1, 0}});
  CHECK(cmd.linear == 0.0);
  CHECK(cmd.angular == 0.0);
}

TEST_CASE("goal checker: xy first, then the goal's yaw, and an xy arrival is kept") {
  GoalChecker checker(params());
  const Pose2D goal{1, 0, M_PI / 2};
  CHECK(checker.update({0.5, 0, 0}, goal) == GoalChecker::State::kApproaching);
  CHECK(checker.update({0.9, 0, 0}, goal) == GoalChecker::State::kTurningToYaw);  // 0.1 m <= 0.15
  // Turning shifted the robot out of the tolerance: still counts as there.
  CHECK(checker.update({0.8, 0, 0.5}, goal) == GoalChecker::State::kTurningToYaw);
  CHECK(checker.update({0.8, 0, M_PI / 2 - 0.2}, goal) == GoalChecker::State::kReached);  // 0.2 <= 0.25 rad
  checker.reset();
  CHECK(checker.update({0.8, 0, M_PI / 2}, goal) == GoalChecker::State::kApproaching);
}

TEST_CASE("goal checker: the turn to the goal's yaw takes the short way, slower near it, never below 0.4 max") {
  GoalChecker checker(params());
  CHECK(checker.turn_to(0, 1.0).angular == Approx(1.2));    // 2 x 1 rad, clamped to max_angular
  CHECK(checker.turn_to(0, 0.3).angular == Approx(0.6));    // 2 x 0.3 rad
  CHECK(checker.turn_to(0, 0.05).angular == Approx(0.48));  // the 0.4 x max_angular floor
  CHECK(checker.turn_to(0, -0.3).angular == Approx(-0.6));
  CHECK(checker.turn_to(3.0, -3.0).angular > 0);  // across ±pi: 0.28 rad counter-clockwise
  CHECK(checker.turn_to(0, 1.0).linear == 0.0);
}

TEST_CASE("path follower: follows, turns at the goal, reports reached, and stops without a path") {
  PathFollower follower(params());
  const Pose2D goal{1, 0, 0.5};
  const Path p = line(0, 0, 1, 0);
  auto step = follower.step({0, 0, 0}, goal, &p);
  CHECK(step.status == PathFollower::Status::kFollowing);
  CHECK(step.cmd.linear == Approx(0.15));
  CHECK(step.distance_to_goal == Approx(1.0));

  step = follower.step({0, 0, 0}, goal, nullptr);  // no plan (or a stale one): stop
  CHECK(step.status == PathFollower::Status::kNoPath);
  CHECK(step.cmd.linear == 0.0);
  CHECK(step.cmd.angular == 0.0);

  step = follower.step({0.9, 0, 0}, goal, nullptr);  // at the goal: turning needs no path
  CHECK(step.status == PathFollower::Status::kTurningToGoal);
  CHECK(step.cmd.linear == 0.0);
  CHECK(step.cmd.angular > 0);

  step = follower.step({0.9, 0, 0.4}, goal, &p);
  CHECK(step.status == PathFollower::Status::kReached);
  CHECK(step.cmd.linear == 0.0);
  CHECK(step.cmd.angular == 0.0);
  CHECK(step.distance_to_goal == Approx(0.1));

  follower.reset();  // a new goal: the xy arrival is forgotten
  CHECK(follower.step({0.5, 0, 0.4}, goal, &p).status == PathFollower::Status::kFollowing);
}
