// Renders exact depth images of a floor plane (z = 0) and axis-aligned boxes,
// as a pinhole camera with known intrinsics and pose sees them: ground truth
// for the costmap tests, the bench's synthetic frames, and the simulated
// camera.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <vector>

#include "alphanav/costmap_2d/camera_model.hpp"
#include "alphanav/costmap_2d/depth_image.hpp"

namespace alphanav::sim_world {

using costmap_2d::PinholeIntrinsics;

struct Box {
  Eigen::Vector3d min, max;  ///< [m] corners in `map`
};

/// D435 at 640x480 (shared/design/alphabot2.md).
inline PinholeIntrinsics d435() {
  return {640, 480, 382.6, 382.6, 319.0, 246.3};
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

}  // namespace alphanav::sim_world
