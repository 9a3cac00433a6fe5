#include "alphanav/sim_world/map_accuracy.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace alphanav::sim_world {

std::vector<std::uint8_t> observed_cells(const Costmap& truth, const std::vector<ViewPose>& poses, double hfov,
                                         double max_range) {
  std::vector<std::uint8_t> seen(truth.size(), 0);
  if (truth.size() == 0 || max_range <= 0 || hfov <= 0) return seen;
  // Half a cell of arc at max_range between rays; half-cell steps along a ray.
  const double dtheta = 0.5 * truth.resolution / max_range;
  const int rays = std::max(1, static_cast<int>(std::ceil(hfov / dtheta)));
  const double step = 0.5 * truth.resolution;
  for (const auto& p : poses) {
    for (int r = 0; r <= rays; ++r) {
      const double a = p.yaw - hfov / 2 + hfov * r / rays;
      const double ca = std::cos(a), sa = std::sin(a);
      for (double d = 0; d <= max_range; d += step) {
        const auto c = truth.world_to_cell(p.x + d * ca, p.y + d * sa);
        if (!c) break;
        const std::size_t i = truth.index(*c);
        seen[i] = 1;
        if (truth.cells[i] == cost::kLethal) break;
      }
    }
  }
  return seen;
}

MapAccuracy map_accuracy(const Costmap& truth, const Costmap& seen, const std::vector<std::uint8_t>& observed) {
  if (observed.size() != truth.size())
    throw std::invalid_argument("map_accuracy: the observed mask has " + std::to_string(observed.size()) +
                                " cells, the truth " + std::to_string(truth.size()));
  MapAccuracy a;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (!observed[i]) continue;
    double wx, wy;
    truth.cell_to_world(truth.cell_of(i), wx, wy);
    const auto c = seen.world_to_cell(wx, wy);
    if (!c) continue;
    ++a.observed;
    const bool obstacle = truth.cells[i] == cost::kLethal;
    const bool lethal = seen.at(*c) == cost::kLethal;
    a.true_obstacles += obstacle;
    a.detected += obstacle && lethal;
    a.lethal += lethal;
    a.lethal_true += lethal && obstacle;
  }
  if (a.lethal) a.precision = static_cast<double>(a.lethal_true) / static_cast<double>(a.lethal);
  if (a.true_obstacles) a.recall = static_cast<double>(a.detected) / static_cast<double>(a.true_obstacles);
  return a;
}

}  // namespace alphanav::sim_world
