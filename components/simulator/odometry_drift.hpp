// Wheel odometry with systematic errors, for the simulator's odom frame.
// REP-105: odom → base_link is what the robot's odometry integrates (smooth,
// drifting); map → odom is what a localizer (AMCL, RTAB-Map) publishes to
// correct the drift. The simulator integrates the true motion through these
// errors, so the navigator sees the same kind of transform tree as on the robot.
#pragma once

#include <cmath>

namespace alphanav::components {

struct OdometryErrors {
  double linear_scale = 0.0;   ///< odom distance = (1 + linear_scale) · true distance
  double angular_scale = 0.0;  ///< odom rotation = (1 + angular_scale) · true rotation
  double yaw_per_metre = 0.0;  ///< [rad/m] heading creep per metre driven (unequal wheel diameters)
};

struct PlanarPose {
  double x = 0, y = 0, yaw = 0;  ///< [m], [m], [rad]
};

class DriftingOdometry {
 public:
  explicit DriftingOdometry(OdometryErrors e = {}) : e_(e) {}

  /// Integrates one true motion increment in base_link: `forward` [m] and
  /// `rotation` [rad], with the midpoint heading (as the step controller does).
  void advance(double forward, double rotation) {
    const double ds = (1.0 + e_.linear_scale) * forward;
    const double dth = (1.0 + e_.angular_scale) * rotation + e_.yaw_per_metre * std::abs(forward);
    pose_.x += ds * std::cos(pose_.yaw + dth / 2);
    pose_.y += ds * std::sin(pose_.yaw + dth / 2);
    pose_.yaw = std::remainder(pose_.yaw + dth, 2 * M_PI);
  }

  /// odom → base_link; the odom frame is where the robot started.
  const PlanarPose& pose() const { return pose_; }

 private:
  OdometryErrors e_;
  PlanarPose pose_;
};

/// map → odom such that map → odom → base_link is `truth` when odom → base_link is `odom`.
inline PlanarPose map_to_odom(const PlanarPose& truth, const PlanarPose& odom) {
  PlanarPose m;
  m.yaw = std::remainder(truth.yaw - odom.yaw, 2 * M_PI);
  m.x = truth.x - (std::cos(m.yaw) * odom.x - std::sin(m.yaw) * odom.y);
  m.y = truth.y - (std::sin(m.yaw) * odom.x + std::cos(m.yaw) * odom.y);
  return m;
}

}  // namespace alphanav::components
