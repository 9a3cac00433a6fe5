// The costmap model shared by every planner: uint8 costs with Nav2 semantics on
// a row-major grid, plus the nav_msgs/OccupancyGrid value conversions Nav2 uses.
//
// Frames and units: the grid lies in the `map` frame (REP-105); its geometry
// (resolution [m/cell], origin [m], cell indexing) is GridGeometry's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "alphanav/planner_core/grid_geometry.hpp"

namespace alphanav::planner_core {

namespace cost {
constexpr std::uint8_t kFree = 0;
constexpr std::uint8_t kMaxNonObstacle = 252;
constexpr std::uint8_t kInscribed = 253;
constexpr std::uint8_t kLethal = 254;
constexpr std::uint8_t kUnknown = 255;
}  // namespace cost

/// Nav2 costs on a grid: the geometry (GridGeometry) plus one uint8 per cell.
struct Costmap : GridGeometry {
  std::vector<std::uint8_t> cells;  ///< row-major, width * height

  Costmap() = default;
  Costmap(int w, int h, double res, double ox = 0.0, double oy = 0.0, std::uint8_t fill = cost::kFree);

  std::size_t size() const { return cells.size(); }
  std::uint8_t at(Cell c) const { return cells[index(c)]; }
  std::uint8_t& at(Cell c) { return cells[index(c)]; }
};

/// Nav2 costmap → OccupancyGrid value: 0→0, 253→99, 254→100, 255→−1,
/// 1..252 → 1 + 97·(c−1)/251 (integer arithmetic, as nav2_costmap_2d).
std::int8_t cost_to_occupancy(std::uint8_t cost);
/// OccupancyGrid value → cost: −1→255, else round(v·254/100) (v in 0..100;
/// values outside it are rejected by the caller's validation → 255 here).
std::uint8_t occupancy_to_cost(std::int8_t value);

}  // namespace alphanav::planner_core
