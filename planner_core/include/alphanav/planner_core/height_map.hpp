// A 2.5D world for the simulated depth camera: on the costmap grid, each
// cell has an obstacle height [m] above the floor (0 = free floor, the floor
// is z = 0 in `map`). render() ray-casts it as a pinhole camera sees it.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "alphanav/planner_core/costmap.hpp"
#include "alphanav/planner_core/depth_image.hpp"

namespace alphanav::planner_core {

struct HeightMap {
  int width = 0, height = 0;          ///< [cells]
  double resolution = 0.05;           ///< [m/cell]
  double origin_x = 0, origin_y = 0;  ///< [m]
  std::vector<float> heights;         ///< [m] per cell, row-major

  HeightMap() = default;
  /// The map's lethal cells become obstacles `wall_height` high.
  HeightMap(const Costmap& map, double wall_height);
  float at(int x, int y) const { return heights[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + x]; }
  /// Raises the cells under the box [x0, x1] × [y0, y1] [m] to at least `h`.
  void add_box(double x0, double y0, double x1, double y1, double h);
};

/// Depth along the optical axis [m] for each pixel (0: nothing within
/// max_range), row-major, by a 2D DDA through the grid per ray.
void render(const HeightMap& world, const PinholeIntrinsics& k, const Eigen::Isometry3d& map_T_camera, double max_range,
            std::vector<float>& depth);

}  // namespace alphanav::planner_core
