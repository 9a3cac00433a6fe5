// The one grid geometry every layer shares: the costmap, the obstacle layer's
// grid and the simulated world's height map are each a GridGeometry plus
// their per-cell values, and world <-> cell math is written here only.
//
//        y (map frame, REP-105)
//        ^
//        |  +-----+-----+        cell (x, y): column x, row y [cells]
//        |  | 0,1 | 1,1 |        index = y * width + x (row-major)
//        |  +-----+-----+        centre = origin + (x + 0.5, y + 0.5) * resolution [m]
//        |  | 0,0 | 1,0 |
//        |  o-----+-----+----> x
//     origin (origin_x, origin_y) [m]: the outer corner of cell (0, 0)
#pragma once

#include <cstddef>
#include <optional>

namespace alphanav::planner_core {

/// A grid cell [cells]; x = column, y = row (y grows with the map frame's y).
struct Cell {
  int x = 0;
  int y = 0;
  friend bool operator==(Cell a, Cell b) { return a.x == b.x && a.y == b.y; }
  friend bool operator!=(Cell a, Cell b) { return !(a == b); }
};

/// An inclusive cell box [x0..x1] × [y0..y1] [cells].
struct CellBox {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  bool empty() const { return x1 < x0 || y1 < y0; }
};

struct GridGeometry {
  int width = 0;             ///< [cells]
  int height = 0;            ///< [cells]
  double resolution = 0.05;  ///< [m/cell]
  double origin_x = 0.0;     ///< [m] outer corner of cell (0,0) in the grid's frame
  double origin_y = 0.0;     ///< [m]

  std::size_t cell_count() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
  bool contains(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width && c.y < height; }
  std::size_t index(Cell c) const {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(c.x);
  }
  Cell cell_of(std::size_t index) const {
    return {static_cast<int>(index % static_cast<std::size_t>(width)),
            static_cast<int>(index / static_cast<std::size_t>(width))};
  }
  /// The cell containing world point (wx, wy) [m], or nullopt outside the grid (or not finite).
  std::optional<Cell> world_to_cell(double wx, double wy) const;
  /// The cell containing (wx, wy) [m] whether or not it lies on the grid (for windows and
  /// rays that may start or end off it); coordinates saturate at ±2^30 cells, and a
  /// non-finite coordinate gives -2^30, so the result never overflows an int.
  Cell cell_at(double wx, double wy) const;
  /// The grid coordinate of (wx, wy) [cells, fractional]: cell_at's value before flooring.
  double grid_x(double wx) const { return (wx - origin_x) / resolution; }
  double grid_y(double wy) const { return (wy - origin_y) / resolution; }
  /// Centre of cell `c` [m].
  void cell_to_world(Cell c, double& wx, double& wy) const;
  /// True when both grids have the same size, resolution and origin.
  bool same_geometry(const GridGeometry& other) const;
};

}  // namespace alphanav::planner_core
