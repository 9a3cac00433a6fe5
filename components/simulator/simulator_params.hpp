// The simulator's parameters: one struct per concern, each declared in one
// function beside it (as Nav2's ParameterHandler), nested keys for nested
// structs: camera.*, camera_mount.* (shared with the costmap_builder),
// obstacles.*, odometry.*, and sim.robot (the motor_step_controller's key for
// the same simulated robot).
//
// Every number is range-checked, so none is NaN or infinite: a non-finite
// pose, box or principal point would never leave the ray caster.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "alphanav/runtime/parameters.hpp"
#include "odometry_drift.hpp"
#include "shared/camera_mount_params.hpp"

namespace alphanav::components {

/// The simulated D435 depth stream (realsense-ros' rectified depth: an ideal pinhole).
struct SimCameraParams {
  double rate = 15.0;             ///< [Hz] node time
  int width = 640, height = 480;  ///< [px]
  double fx = 382.6, fy = 382.6;  ///< [px] focal lengths
  double cx = 319.0, cy = 246.3;  ///< [px] principal point
  double min_range = 0.2;         ///< [m] nearer depth reads 0 (no data), as the D435's
  double max_range = 6.0;         ///< [m] the rays stop here
  bool noise = true;              ///< depth noise ~ z² (D435 stereo model)
  double dropout = 0.01;          ///< share of pixels without data
  double stop_after = 0.0;        ///< [s] node time; failure injection: silent after this long (0: never)
};

inline SimCameraParams declare_sim_camera_params(const runtime::ParameterScope& p) {
  using runtime::describe;
  SimCameraParams out;
  out.rate = p.declare("rate", out.rate, describe("frame rate [Hz]").range(0.1, 90.0));
  out.width = p.declare("width", out.width, describe("image width [px]").range(16, 4096));
  out.height = p.declare("height", out.height, describe("image height [px]").range(16, 4096));
  out.fx = p.declare("fx", out.fx, describe("focal length x [px]").range(1.0, 1e5));
  out.fy = p.declare("fy", out.fy, describe("focal length y [px]").range(1.0, 1e5));
  out.cx = p.declare("cx", out.cx, describe("principal point x [px]").range(-1e5, 1e5));
  out.cy = p.declare("cy", out.cy, describe("principal point y [px]").range(-1e5, 1e5));
  out.min_range = p.declare("min_range", out.min_range, describe("nearer depth reads 0 [m]").range(0.0, 10.0));
  out.max_range = p.declare("max_range", out.max_range, describe("the rays stop here [m]").range(0.1, 50.0));
  out.noise = p.declare("noise", out.noise, describe("depth noise ~ z^2 (D435 stereo model)"));
  out.dropout = p.declare("dropout", out.dropout, describe("share of pixels without data").range(0.0, 0.9));
  out.stop_after =
      p.declare("stop_after", out.stop_after,
                describe("failure injection: the camera goes silent after this long [s] (0: never)").range(0.0, 1e6));
  return out;
}

/// Boxes on the floor, each present from a time or a distance until a time,
/// moving at a constant velocity while there (obstacle_schedule.hpp). Every
/// per-box list is empty or has one entry (velocity: two) per box.
struct SimObstaclesParams {
  std::vector<double> boxes;             ///< x0 y0 x1 y1 height per box [m] in map
  std::vector<double> appear_after;      ///< [s] per box (< 0: never)
  std::vector<double> trigger_distance;  ///< [m] per box: appear when the robot is this close (0: off)
  std::vector<double> disappear_after;   ///< [s] per box (< 0: never)
  std::vector<double> velocity;          ///< vx vy [m/s] per box
  std::size_t count() const { return boxes.size() / 5; }
};

inline SimObstaclesParams declare_sim_obstacles_params(const runtime::ParameterScope& p) {
  using runtime::describe;
  SimObstaclesParams out;
  out.boxes = p.declare("boxes", out.boxes, describe("x0 y0 x1 y1 height per box [m] in map").range(-1e6, 1e6));
  out.appear_after =
      p.declare("appear_after", out.appear_after, describe("per box [s] node time (< 0: never)").range(-1e9, 1e9));
  out.trigger_distance =
      p.declare("trigger_distance", out.trigger_distance,
                describe("per box [m]: appear when the robot is this close (0: off)").range(-1e6, 1e6));
  out.disappear_after = p.declare("disappear_after", out.disappear_after,
                                  describe("per box [s] node time (< 0: never)").range(-1e9, 1e9));
  out.velocity =
      p.declare("velocity", out.velocity,
                describe("vx vy per box [m/s]: moves while present (empty: all still)").range(-100.0, 100.0));
  if (out.boxes.size() % 5 != 0) throw p.invalid("boxes", "needs 5 numbers per box (x0 y0 x1 y1 height)");
  auto check_per_box = [&](const char* key, const std::vector<double>& v, std::size_t per) {
    if (!v.empty() && v.size() != per * out.count())
      throw p.invalid(key, "needs " + std::to_string(per) + " number(s) per box of " + p.key("boxes") + " (" +
                               std::to_string(out.count()) + " boxes) or none");
  };
  check_per_box("appear_after", out.appear_after, 1);
  check_per_box("trigger_distance", out.trigger_distance, 1);
  check_per_box("disappear_after", out.disappear_after, 1);
  check_per_box("velocity", out.velocity, 2);
  return out;
}

/// Odometry drift (odometry_drift.hpp) and whether a perfect localizer cancels it.
struct SimOdometryParams {
  OdometryErrors errors;
  bool localization = true;  ///< publish map → odom that cancels the drift; false: dead reckoning only
};

inline SimOdometryParams declare_sim_odometry_params(const runtime::ParameterScope& p) {
  using runtime::describe;
  SimOdometryParams out;
  out.errors.linear_scale = p.declare("linear_scale_error", out.errors.linear_scale,
                                      describe("odom distance = (1 + e) x true distance").range(-0.5, 0.5));
  out.errors.angular_scale = p.declare("angular_scale_error", out.errors.angular_scale,
                                       describe("odom rotation = (1 + e) x true rotation").range(-0.5, 0.5));
  out.errors.yaw_per_metre = p.declare("yaw_drift", out.errors.yaw_per_metre,
                                       describe("heading creep per metre driven [rad/m]").range(-1.0, 1.0));
  out.localization = p.declare(
      "localization", out.localization,
      describe("publish map -> odom that cancels the drift (a perfect localizer); false: dead reckoning only"));
  return out;
}

/// Every parameter of the simulator node.
struct SimulatorParams {
  std::string world_yaml;                              ///< map_server .yaml of the world (required)
  double wall_height = 0.5;                            ///< [m] lethal cells become walls this high
  std::vector<double> initial_pose = {0.0, 0.0, 0.0};  ///< x, y [m], yaw [rad] in map
  double wheel_separation = 0.088;                     ///< [m] the true track width
  double robot_radius = 0.1;                           ///< [m] collision radius
  std::string robot = "alphabot2";  ///< sim.robot: the simulated robot (hardware::sim_robot) whose motors it moves
  double physics_rate = 200.0;      ///< [Hz] node time
  SimCameraParams camera;
  CameraMountParams camera_mount;
  SimObstaclesParams obstacles;
  SimOdometryParams odometry;
};

inline SimulatorParams declare_simulator_params(const runtime::ParameterScope& p) {
  using runtime::describe;
  p.renamed("sim_robot", "sim.robot");
  p.renamed("camera.mount_xyz", "camera_mount.xyz");
  SimulatorParams out;
  out.world_yaml =
      p.declare("world_yaml", out.world_yaml, describe("map_server .yaml of the world (required)").input_file());
  out.wall_height = p.declare("wall_height", out.wall_height, describe("height of the walls [m]").range(0.01, 10.0));
  out.initial_pose = p.declare("initial_pose", out.initial_pose,
                               describe("x [m], y [m], yaw [rad] in map").array_length(3).range(-1e6, 1e6));
  out.wheel_separation =
      p.declare("wheel_separation", out.wheel_separation, describe("the true track width [m]").range(0.01, 2.0));
  out.robot_radius = p.declare("robot_radius", out.robot_radius, describe("collision radius [m]").range(0.01, 2.0));
  out.robot = p.scope("sim").declare(
      "robot", out.robot,
      describe("the simulated robot whose motors it moves (the motor_step_controller's sim.robot; its motor model: "
               "the controller's sim.*)"));
  out.physics_rate =
      p.declare("physics_rate", out.physics_rate, describe("physics rate [Hz] node time").range(10.0, 2000.0));
  out.camera = declare_sim_camera_params(p.scope("camera"));
  out.camera_mount = declare_camera_mount_params(p.scope("camera_mount"));
  out.obstacles = declare_sim_obstacles_params(p.scope("obstacles"));
  out.odometry = declare_sim_odometry_params(p.scope("odometry"));
  if (out.world_yaml.empty()) throw p.invalid("world_yaml", "is required");
  return out;
}

}  // namespace alphanav::components
