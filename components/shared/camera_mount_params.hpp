// Where the depth camera sits on the robot, as every node that needs it
// declares it (the costmap_builder to project depth, the simulator to render
// and to publish base_link → camera on /tf_static): `camera_mount.xyz` and
// `camera_mount.rpy`, the origin of a URDF joint from robot_base_frame to
// camera_link. One declare function and one pose helper, so the nodes cannot
// disagree on names, units or the rotation convention.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "alphanav/costmap_2d/camera_model.hpp"
#include "alphanav/runtime/parameters.hpp"

namespace alphanav::components {

/// camera_link in robot_base_frame (REP-103: x forward, y left, z up).
struct CameraMountParams {
  std::vector<double> xyz = {0.1, 0.0, 0.1};  ///< [m]
  std::vector<double> rpy = {0.0, 0.0, 0.0};  ///< [rad] roll, pitch, yaw (fixed axes x, y, z)
};

/// Declares xyz and rpy under `p` (normally the scope "camera_mount"); both
/// must have 3 finite elements.
inline CameraMountParams declare_camera_mount_params(const runtime::ParameterScope& p) {
  using runtime::describe;
  CameraMountParams out;
  out.xyz =
      p.declare("xyz", out.xyz, describe("camera_link in robot_base_frame [m]").array_length(3).range(-100.0, 100.0));
  out.rpy = p.declare("rpy", out.rpy,
                      describe("camera_link roll, pitch, yaw [rad]").array_length(3).range(-2 * M_PI, 2 * M_PI));
  return out;
}

/// The optical frame (camera_depth_optical_frame) in robot_base_frame.
inline Eigen::Isometry3d optical_in_base(const CameraMountParams& m) {
  return costmap_2d::optical_in_base({m.xyz[0], m.xyz[1], m.xyz[2]}, {m.rpy[0], m.rpy[1], m.rpy[2]});
}

}  // namespace alphanav::components
