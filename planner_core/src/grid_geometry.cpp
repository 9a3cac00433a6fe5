#include "alphanav/planner_core/grid_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace alphanav::planner_core {
namespace {
constexpr double kCellLimit = 1 << 30;  // |cell| beyond this is off any grid we could allocate
int floor_saturated(double v) {
  if (!std::isfinite(v)) return -static_cast<int>(kCellLimit);
  return static_cast<int>(std::clamp(std::floor(v), -kCellLimit, kCellLimit));
}
}  // namespace

std::optional<Cell> GridGeometry::world_to_cell(double wx, double wy) const {
  if (!std::isfinite(wx) || !std::isfinite(wy)) return std::nullopt;
  const double fx = grid_x(wx);
  const double fy = grid_y(wy);
  if (fx < 0.0 || fy < 0.0 || fx >= width || fy >= height) return std::nullopt;
  return Cell{static_cast<int>(fx), static_cast<int>(fy)};
}

Cell GridGeometry::cell_at(double wx, double wy) const {
  return {floor_saturated(grid_x(wx)), floor_saturated(grid_y(wy))};
}

void GridGeometry::cell_to_world(Cell c, double& wx, double& wy) const {
  wx = origin_x + (c.x + 0.5) * resolution;
  wy = origin_y + (c.y + 0.5) * resolution;
}

bool GridGeometry::same_geometry(const GridGeometry& o) const {
  return width == o.width && height == o.height && resolution == o.resolution && origin_x == o.origin_x &&
         origin_y == o.origin_y;
}

}  // namespace alphanav::planner_core
