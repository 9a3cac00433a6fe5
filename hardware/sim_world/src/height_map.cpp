#include "alphanav/sim_world/height_map.hpp"

#include <algorithm>
#include <cmath>

namespace alphanav::sim_world {

HeightMap::HeightMap(const Costmap& map, double wall_height) : GridGeometry(map), heights(map.size(), 0.0f) {
  for (std::size_t i = 0; i < map.size(); ++i)
    if (map.cells[i] == cost::kLethal) heights[i] = static_cast<float>(wall_height);
}

void HeightMap::add_box(double x0, double y0, double x1, double y1, double h) {
  const Cell lo = cell_at(x0, y0), hi = cell_at(x1, y1);
  for (int y = std::max(0, lo.y); y <= std::min(height - 1, hi.y); ++y)
    for (int x = std::max(0, lo.x); x <= std::min(width - 1, hi.x); ++x) {
      float& c = heights[index({x, y})];
      c = std::max(c, static_cast<float>(h));
    }
}

namespace {

// Depth of the first surface along o + t·r (t is the optical depth), or 0.
double cast(const HeightMap& w, const Eigen::Vector3d& o, const Eigen::Vector3d& r, double max_range) {
  const double t_floor = r.z() < -1e-12 ? -o.z() / r.z() : INFINITY;
  const double res = w.resolution;
  double gx = w.grid_x(o.x()), gy = w.grid_y(o.y());  // grid units
  int cx = static_cast<int>(std::floor(gx)), cy = static_cast<int>(std::floor(gy));
  const double rx = r.x() / res, ry = r.y() / res;  // cells per unit t
  const int sx = rx > 0 ? 1 : -1, sy = ry > 0 ? 1 : -1;
  const double dtx = std::abs(rx) > 1e-12 ? 1.0 / std::abs(rx) : INFINITY;
  const double dty = std::abs(ry) > 1e-12 ? 1.0 / std::abs(ry) : INFINITY;
  double tx = std::abs(rx) > 1e-12 ? ((sx > 0 ? (cx + 1 - gx) : (gx - cx)) * dtx) : INFINITY;
  double ty = std::abs(ry) > 1e-12 ? ((sy > 0 ? (cy + 1 - gy) : (gy - cy)) * dty) : INFINITY;
  double t_enter = 0.0;
  while (t_enter < max_range) {
    const double t_exit = std::min({tx, ty, max_range});
    if (cx >= 0 && cy >= 0 && cx < w.width && cy < w.height) {
      const double h = w.at(cx, cy);
      if (h > 0) {
        const double z_in = o.z() + t_enter * r.z();
        if (z_in <= h && z_in >= 0) return t_enter;  // the side face
        if (z_in > h && r.z() < 0) {                 // coming down onto the top
          const double t_top = (h - o.z()) / r.z();
          if (t_top <= t_exit) return t_top;
        }
      }
    }
    if (t_floor <= t_exit) return t_floor <= max_range ? t_floor : 0.0;
    if (t_exit >= max_range) return 0.0;
    t_enter = t_exit;
    if (tx < ty) {
      cx += sx;
      tx += dtx;
    } else {
      cy += sy;
      ty += dty;
    }
  }
  return 0.0;
}

}  // namespace

void render(const HeightMap& world, const PinholeIntrinsics& k, const Eigen::Isometry3d& cam, double max_range,
            std::vector<float>& depth) {
  depth.assign(static_cast<std::size_t>(k.width) * static_cast<std::size_t>(k.height), 0.0f);
  const Eigen::Vector3d o = cam.translation();
  const Eigen::Matrix3d R = cam.linear();
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const Eigen::Vector3d r = R * Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
      depth[static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width) + static_cast<std::size_t>(u)] =
          static_cast<float>(cast(world, o, r, max_range));
    }
}

}  // namespace alphanav::sim_world
