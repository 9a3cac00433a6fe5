// The costmap model shared by every planner: uint8 costs with Nav2 semantics on
// a row-major grid, plus the nav_msgs/OccupancyGrid value conversions Nav2 uses.
//
// Frames and units: the grid lies in the `map` frame (REP-105). `resolution`
// is [m/cell]; `origin_x/y` [m] is the outer corner of cell (0,0); cell (x,y)
// has its centre at origin + (x + 0.5, y + 0.5) * resolution; index = y * W + x.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace alphanav::planner_core {

namespace cost {
constexpr std::uint8_t kFree = 0;
constexpr std::uint8_t kMaxNonObstacle = 252;
constexpr std::uint8_t kInscribed = 253;
constexpr std::uint8_t kLethal = 254;
constexpr std::uint8_t kUnknown = 255;
}  // namespace cost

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

struct Costmap {
  int width = 0;                    ///< [cells]
  int height = 0;                   ///< [cells]
  double resolution = 0.05;         ///< [m/cell]
  double origin_x = 0.0;            ///< [m] corner of cell (0,0) in `map`
  double origin_y = 0.0;            ///< [m]
  std::vector<std::uint8_t> cells;  ///< row-major, width * height

  Costmap() = default;
  Costmap(int w, int h, double res, double ox = 0.0, double oy = 0.0, std::uint8_t fill = cost::kFree);

  std::size_t size() const { return cells.size(); }
  bool contains(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width && c.y < height; }
  std::size_t index(Cell c) const {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(c.x);
  }
  Cell cell_of(std::size_t index) const {
    return {static_cast<int>(index % static_cast<std::size_t>(width)),
            static_cast<int>(index / static_cast<std::size_t>(width))};
  }
  std::uint8_t at(Cell c) const { return cells[index(c)]; }
  std::uint8_t& at(Cell c) { return cells[index(c)]; }

  /// The cell containing world point (wx, wy) [m], or nullopt outside the map.
  std::optional<Cell> world_to_cell(double wx, double wy) const;
  /// Centre of cell `c` [m].
  void cell_to_world(Cell c, double& wx, double& wy) const;
  /// True when both maps have the same size, resolution and origin.
  bool same_geometry(const Costmap& other) const;
};

/// Nav2 costmap → OccupancyGrid value: 0→0, 253→99, 254→100, 255→−1,
/// 1..252 → 1 + 97·(c−1)/251 (integer arithmetic, as nav2_costmap_2d).
std::int8_t cost_to_occupancy(std::uint8_t cost);
/// OccupancyGrid value → cost: −1→255, else round(v·254/100) (v in 0..100;
/// values outside it are rejected by the caller's validation → 255 here).
std::uint8_t occupancy_to_cost(std::int8_t value);

}  // namespace alphanav::planner_core
