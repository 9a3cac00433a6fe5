// How well a costmap as seen matches the true world, inside the area a
// forward-looking depth camera actually observed (the paper compared its
// generated map with the ground truth). Pure geometry on grids; the
// run_recorder feeds it the simulator's truth and trajectory.
#pragma once

#include <cstdint>
#include <vector>

#include "alphanav/planner_core/costmap.hpp"

namespace alphanav::sim_world {

using planner_core::Costmap;
namespace cost = planner_core::cost;

/// A camera pose on the ground plane: position [m] and heading [rad] in the map frame.
struct ViewPose {
  double x = 0, y = 0, yaw = 0;
};

/// 1 for every cell of `truth` some pose saw: rays over the horizontal field of
/// view `hfov` [rad] up to `max_range` [m], each stopping at (and including)
/// the first lethal cell. Rays are spaced so that no cell at max_range is skipped.
std::vector<std::uint8_t> observed_cells(const Costmap& truth, const std::vector<ViewPose>& poses, double hfov,
                                         double max_range);

struct MapAccuracy {
  std::size_t observed = 0;        ///< [cells] observed and inside both maps
  std::size_t true_obstacles = 0;  ///< observed cells that are obstacles in truth
  std::size_t detected = 0;        ///< ... of those, lethal in the costmap
  std::size_t lethal = 0;          ///< observed cells lethal in the costmap
  std::size_t lethal_true = 0;     ///< ... of those, obstacles in truth
  double precision = 1.0;          ///< lethal_true / lethal (1 when nothing is lethal)
  double recall = 1.0;             ///< detected / true_obstacles (1 when there are none)
};

/// Compares `seen` (any geometry: cells are matched by their centres) with
/// `truth` (lethal = obstacle) on the cells of `truth` flagged in `observed`.
MapAccuracy map_accuracy(const Costmap& truth, const Costmap& seen, const std::vector<std::uint8_t>& observed);

}  // namespace alphanav::sim_world
