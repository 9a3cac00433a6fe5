// The navigator's parameters: one struct per concern, each declared in one
// function beside it with its defaults (the struct's), ranges and
// description, as Nav2's ParameterHandler does. FollowerParams is the pure
// path follower's (it knows nothing of the runtime); declaring it is the
// adapter's job.
//
// Keys are flat, as the navigator has always read them; the frames and the
// pose's age are Nav2's global_frame, robot_base_frame and
// transform_tolerance, as on the costmap_builder.
#pragma once

#include <string>
#include <vector>

#include "alphanav/runtime/parameters.hpp"
#include "path_follower.hpp"

namespace alphanav::components {

/// The goal checker and pure pursuit (navigation::PathFollower), at the top level.
inline navigation::FollowerParams declare_follower_params(const runtime::ParameterScope& p) {
  using runtime::describe;
  navigation::FollowerParams out;
  out.xy_tolerance = p.declare("xy_goal_tolerance", out.xy_tolerance,
                               describe("[m] the goal's position counts as reached within this").range(0.01, 5.0));
  out.yaw_tolerance =
      p.declare("yaw_goal_tolerance", out.yaw_tolerance,
                describe("[rad] at the goal, turn in place to its yaw until within this").range(0.01, 7.0));
  out.max_linear =
      p.declare("max_linear", out.max_linear, describe("[m/s] forward speed limit").range(0.01, 5.0).dynamic());
  out.max_angular =
      p.declare("max_angular", out.max_angular, describe("[rad/s] turning speed limit").range(0.05, 10.0).dynamic());
  out.lookahead = p.declare("lookahead", out.lookahead, describe("[m] pure pursuit lookahead").range(0.05, 5.0));
  out.rotate_threshold =
      p.declare("rotate_threshold", out.rotate_threshold,
                describe("[rad] heading error to the lookahead point that turns in place").range(0.05, 3.2));
  return out;
}

/// Every parameter of the navigator node.
struct NavigatorParams {
  std::vector<double> goal;         ///< x [m], y [m], yaw [rad] in global_frame; empty: from goal_pose
  double planner_frequency = 2.0;   ///< [Hz] plan requests (the paper's 2 Hz)
  double control_frequency = 10.0;  ///< [Hz] cmd_vel
  double cmd_vel_lifespan = 0.5;    ///< [s] DDS lifespan of a cmd_vel: not delivered (nor resent) later than this
  navigation::FollowerParams follower;
  double transform_tolerance = 0.5;  ///< [s] max age of the robot pose (global_frame -> robot_base_frame on /tf)
  double plan_timeout = 1.0;         ///< [s] GetPlan call timeout
  bool exit_on_goal = false;         ///< shut the process down when the goal is reached (or given up)
  double goal_timeout = 0.0;         ///< [s] give up after this long (0: never)
  std::string global_frame = "map";
  std::string robot_base_frame = "base_link";
};

inline NavigatorParams declare_navigator_params(const runtime::ParameterScope& p) {
  using runtime::describe;
  NavigatorParams out;
  out.goal = p.declare("goal", out.goal, describe("x [m], y [m], yaw [rad] in global_frame (empty: from goal_pose)"));
  if (!out.goal.empty() && out.goal.size() != 3) throw p.invalid("goal", "needs 3 numbers (x, y, yaw) or none");
  out.planner_frequency =
      p.declare("planner_frequency", out.planner_frequency, describe("[Hz] plan requests").range(0.1, 50.0));
  out.control_frequency =
      p.declare("control_frequency", out.control_frequency, describe("[Hz] cmd_vel").range(1.0, 100.0));
  out.cmd_vel_lifespan =
      p.declare("cmd_vel_lifespan", out.cmd_vel_lifespan,
                describe("[s] DDS lifespan of each cmd_vel: a command is not resent after a lost link later than this")
                    .range(0.01, 10.0));
  out.follower = declare_follower_params(p);
  // The costmap_builder's (and Nav2's) name for the same thing.
  p.renamed("pose_timeout", "transform_tolerance");
  out.transform_tolerance = p.declare("transform_tolerance", out.transform_tolerance,
                                      describe("[s] max age of the robot pose on /tf").range(0.05, 10.0));
  out.plan_timeout =
      p.declare("plan_timeout", out.plan_timeout, describe("[s] GetPlan call timeout").range(0.05, 30.0));
  out.exit_on_goal =
      p.declare("exit_on_goal", out.exit_on_goal, describe("shut the process down when the goal is reached"));
  out.goal_timeout =
      p.declare("goal_timeout", out.goal_timeout, describe("[s] give up after this long (0: never)").range(0.0, 1e6));
  out.global_frame = p.declare("global_frame", out.global_frame,
                               describe("frame of goals, plans and the robot pose (REP-105 map or odom)"));
  out.robot_base_frame =
      p.declare("robot_base_frame", out.robot_base_frame, describe("the robot's base frame (REP-105 base_link)"));
  return out;
}

}  // namespace alphanav::components
