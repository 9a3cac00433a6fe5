#include "alphanav/planner_core/costmap.hpp"

#include <cmath>

namespace alphanav::planner_core {

Costmap::Costmap(int w, int h, double res, double ox, double oy, std::uint8_t fill)
    : GridGeometry{w, h, res, ox, oy}, cells(cell_count(), fill) {}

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
