// The pinhole depth camera and its frames, written once for every user (the
// costmap builder, the simulated D435, the tests).
//
// Frames (REP-103): base_link and camera_link are x forward, y left, z up; the
// optical frame (camera_depth_optical_frame) is x right, y down, z forward, and
// depth images measure z in it. Its origin is camera_link's: only the axes turn.
#pragma once

#include <Eigen/Geometry>
#include <string>

namespace alphanav::costmap_2d {

/// sensor_msgs/CameraInfo's K of a rectified image.
struct PinholeIntrinsics {
  int width = 0, height = 0;  ///< [px]
  double fx = 0, fy = 0;      ///< [px]
  double cx = 0, cy = 0;      ///< [px]
};

/// Why `k` cannot project depth, or "": the size must be 1 to 32768 px each
/// way, fx and fy finite and > 0, cx and cy finite.
std::string intrinsics_problem(const PinholeIntrinsics& k);

/// The optical frame's axes in camera_link: columns are optical x, y, z.
Eigen::Matrix3d optical_in_camera_link();

/// The optical frame's pose in base_link for camera_link mounted at `xyz` [m]
/// turned by `rpy` [rad] (roll about x, then pitch about y, then yaw about z, all
/// fixed axes, as URDF and tf2's setRPY).
Eigen::Isometry3d optical_in_base(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy);

/// The optical frame's pose in `map` for a robot at (x, y) [m], heading `yaw` [rad]
/// on the floor (z = 0), with the camera mounted as `base_T_optical`.
Eigen::Isometry3d optical_in_map(double x, double y, double yaw, const Eigen::Isometry3d& base_T_optical);

/// optical_in_map for camera_link at `mount` [m] pitched down by `pitch` [rad].
inline Eigen::Isometry3d camera_pose(double x, double y, double yaw, const Eigen::Vector3d& mount = {0.1, 0, 0.1},
                                     double pitch = 0.0) {
  return optical_in_map(x, y, yaw, optical_in_base(mount, {0.0, pitch, 0.0}));
}

}  // namespace alphanav::costmap_2d
