// A 2.5D world for the simulated depth camera: on the costmap grid, each
// cell has an obstacle height [m] above the floor (0 = free floor, the floor
// is z = 0 in `map`). render() ray-casts it as a pinhole camera sees it.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "alphanav/costmap_2d/depth_image.hpp"
#include "alphanav/planner_core/costmap.hpp"

namespace alphanav::sim_world {

using costmap_2d::PinholeIntrinsics;
using planner_core::Cell;
using planner_core::Costmap;
using planner_core::GridGeometry;
namespace cost = planner_core::cost;

/// The world's geometry is a costmap's (GridGeometry) with a height per cell.
struct HeightMap : GridGeometry {
  std::vector<float> heights;  ///< [m] per cell, row-major

  HeightMap() = default;
  /// The map's lethal cells become obstacles `wall_height` high.
  HeightMap(const Costmap& map, double wall_height);
  float at(int x, int y) const { return heights[index({x, y})]; }
  /// Raises the cells under the box [x0, x1] × [y0, y1] [m] to at least `h`.
  void add_box(double x0, double y0, double x1, double y1, double h);
};

/// Depth along the optical axis [m] for each pixel (0: nothing within
/// max_range), row-major, by a 2D DDA through the grid per ray.
void render(const HeightMap& world, const PinholeIntrinsics& k, const Eigen::Isometry3d& map_T_camera, double max_range,
            std::vector<float>& depth);

}  // namespace alphanav::sim_world
