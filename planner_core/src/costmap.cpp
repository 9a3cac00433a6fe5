#include "alphanav/planner_core/costmap.hpp"

#include <cmath>

namespace alphanav::planner_core {

Costmap::Costmap(int w, int h, double res, double ox, double oy, std::uint8_t fill)
    : width(w),
      height(h),
      resolution(res),
      origin_x(ox),
      origin_y(oy),
      cells(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), fill) {}

std::optional<Cell> Costmap::world_to_cell(double wx, double wy) const {
  if (!std::isfinite(wx) || !std::isfinite(wy)) return std::nullopt;
  const double fx = (wx - origin_x) / resolution;
  const double fy = (wy - origin_y) / resolution;
  if (fx < 0.0 || fy < 0.0 || fx >= width || fy >= height) return std::nullopt;
  return Cell{static_cast<int>(fx), static_cast<int>(fy)};
}

void Costmap::cell_to_world(Cell c, double& wx, double& wy) const {
  wx = origin_x + (c.x + 0.5) * resolution;
  wy = origin_y + (c.y + 0.5) * resolution;
}

bool Costmap::same_geometry(const Costmap& o) const {
  return width == o.width && height == o.height && resolution == o.resolution && origin_x == o.origin_x &&
         origin_y == o.origin_y;
}

std::int8_t cost_to_occupancy(std::uint8_t c) {
  if (c == cost::kFree) return 0;
  if (c == cost::kInscribed) return 99;
  if (c == cost::kLethal) return 100;
  if (c == cost::kUnknown) return -1;
  return static_cast<std::int8_t>(1 + (97 * (c - 1)) / 251);
}

std::uint8_t occupancy_to_cost(std::int8_t v) {
  if (v < 0 || v > 100) return cost::kUnknown;
  return static_cast<std::uint8_t>(std::lround(v * 254.0 / 100.0));
}

}  // namespace alphanav::planner_core
