#include "alphanav/costmap_2d/camera_model.hpp"

#include <cmath>

namespace alphanav::costmap_2d {

std::string intrinsics_problem(const PinholeIntrinsics& k) {
  constexpr int kMaxSide = 1 << 15;  // [px] far beyond any depth camera; bounds what a message can make us allocate
  if (k.width <= 0 || k.height <= 0 || k.width > kMaxSide || k.height > kMaxSide)
    return "size " + std::to_string(k.width) + " x " + std::to_string(k.height) + " px is not 1 to 32768 each way";
  if (!(k.fx > 0) || !(k.fy > 0) || !std::isfinite(k.fx) || !std::isfinite(k.fy))
    return "K has no usable focal length (fx " + std::to_string(k.fx) + ", fy " + std::to_string(k.fy) + ")";
  if (!std::isfinite(k.cx) || !std::isfinite(k.cy))
    return "K's principal point is not finite (cx " + std::to_string(k.cx) + ", cy " + std::to_string(k.cy) + ")";
  return {};
}

Eigen::Matrix3d optical_in_camera_link() {
  Eigen::Matrix3d r;
  // optical x (right) = -y of camera_link, optical y (down) = -z, optical z (forward) = x.
  r << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return r;
}

Eigen::Isometry3d optical_in_base(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(xyz);
  t.rotate(Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()));
  t.rotate(Eigen::Quaterniond(optical_in_camera_link()));
  return t;
}

Eigen::Isometry3d optical_in_map(double x, double y, double yaw, const Eigen::Isometry3d& base_T_optical) {
  Eigen::Isometry3d map_T_base = Eigen::Isometry3d::Identity();
  map_T_base.translate(Eigen::Vector3d(x, y, 0)).rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return map_T_base * base_T_optical;
}

}  // namespace alphanav::costmap_2d
