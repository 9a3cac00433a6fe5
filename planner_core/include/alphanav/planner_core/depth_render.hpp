// Renders exact depth images of a floor plane (z = 0) and axis-aligned boxes,
// as a pinhole camera with known intrinsics and pose sees them: ground truth
// for the costmap tests, the bench's synthetic frames, and the simulated
// camera.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <vector>

#include "alphanav/planner_core/depth_image.hpp"

namespace alphanav::planner_core {

struct Box {
  Eigen::Vector3d min, max;  ///< [m] corners in `map`
};

/// D435 at 640x480 (shared/design/alphabot2.md).
inline PinholeIntrinsics d435() {
  return {640, 480, 382.6, 382.6, 319.0, 246.3};
}

/// Optical frame (x right, y down, z forward) → base_link (x forward, y left, z up).
inline Eigen::Matrix3d optical_to_base() {
  Eigen::Matrix3d r;
  r << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return r;
}

/// The camera's optical pose in `map` for a robot at (x, y, yaw) with the
/// camera mounted at `mount` [m] in base_link, pitched down by `pitch` [rad].
inline Eigen::Isometry3d camera_pose(double x, double y, double yaw, Eigen::Vector3d mount = {0.1, 0, 0.1},
                                     double pitch = 0.0) {
  Eigen::Isometry3d map_T_base = Eigen::Isometry3d::Identity();
  map_T_base.translate(Eigen::Vector3d(x, y, 0)).rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  Eigen::Isometry3d base_T_cam = Eigen::Isometry3d::Identity();
  base_T_cam.translate(mount).rotate(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()));
  base_T_cam.rotate(Eigen::Quaterniond(optical_to_base()));
  return map_T_base * base_T_cam;
}

/// Depth in mm (16UC1), 0 where nothing is hit within max_range.
inline std::vector<std::uint16_t> render(const PinholeIntrinsics& k, const Eigen::Isometry3d& cam,
                                         const std::vector<Box>& boxes, double max_range = 8.0) {
  std::vector<std::uint16_t> out(static_cast<std::size_t>(k.width * k.height), 0);
  const Eigen::Vector3d o = cam.translation();
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const Eigen::Vector3d r = cam.linear() * Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
      double t = INFINITY;  // along a unit-z ray, t is the depth
      if (r.z() < -1e-9) t = -o.z() / r.z();
      for (const Box& b : boxes) {
        double t0 = 0, t1 = INFINITY;
        for (int a = 0; a < 3; ++a) {
          if (std::abs(r[a]) < 1e-12) {
            if (o[a] < b.min[a] || o[a] > b.max[a]) t0 = INFINITY;
            continue;
          }
          double ta = (b.min[a] - o[a]) / r[a], tb = (b.max[a] - o[a]) / r[a];
          if (ta > tb) std::swap(ta, tb);
          t0 = std::max(t0, ta);
          t1 = std::min(t1, tb);
        }
        if (t0 <= t1 && t0 > 0) t = std::min(t, t0);
      }
      if (t < max_range)
        out[static_cast<std::size_t>(v * k.width + u)] = static_cast<std::uint16_t>(std::lround(t * 1000));
    }
  return out;
}

inline DepthImage depth_view(const std::vector<std::uint16_t>& mm, int w, int h) {
  DepthImage d;
  d.width = w;
  d.height = h;
  d.step = static_cast<std::size_t>(w) * 2;
  d.encoding = DepthEncoding::k16UC1;
  d.data = reinterpret_cast<const std::uint8_t*>(mm.data());
  return d;
}

}  // namespace alphanav::planner_core
