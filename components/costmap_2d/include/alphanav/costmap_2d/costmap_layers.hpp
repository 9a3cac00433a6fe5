// The layered costmap the builder maintains: static (from `map`), obstacles
// (from depth) and Nav2's inflation over both, recomputed only in the window
// a change can reach.
//
// Combination as Nav2's "max" layers: the obstacle layer's known cells (free
// or lethal) are combined with the static costs by max, except that a free
// obstacle cell overrides static UNKNOWN (it has been seen). Without
// track_unknown_space, unknown static cells count as free.
#pragma once

#include <memory>
#include <optional>

#include "alphanav/costmap_2d/grid.hpp"
#include "alphanav/costmap_2d/inflation.hpp"
#include "alphanav/costmap_2d/obstacle_layer.hpp"

namespace alphanav::costmap_2d {

struct LayersParams {
  InflationParams inflation;
  ObstacleParams obstacles;
  bool track_unknown_space = true;
  /// [m] A depth point this close (cell centre to cell centre) to a static
  /// lethal cell is taken to be that obstacle, seen again, and marks nothing.
  /// Why: a wall face lies on a cell boundary, and depth quantisation and noise
  /// put part of its points into the free cell in front, differently from every
  /// viewpoint; each such flip re-inflates a disc of cells, so the costmap
  /// 'changes' on every request of a robot driving along a wall. Keep it within
  /// the inscribed radius (those cells are untraversable anyway). 0: off.
  double static_match_distance = 0.0;
};

class CostmapLayers {
 public:
  /// Starts from `static_map` (its geometry is the costmap's).
  CostmapLayers(const Costmap& static_map, LayersParams params);

  /// Replaces the static layer; a different geometry starts over.
  void set_static(const Costmap& static_map);
  /// One depth frame (see ObstacleLayer::update); returns the box of the
  /// final costmap that changed.
  CellBox add_depth(const DepthImage& image, const PinholeIntrinsics& k, const Eigen::Isometry3d& map_T_camera,
                    const Eigen::Vector2d& robot);

  /// The current costs (static + obstacles, inflated).
  const Costmap& costmap() const { return inflated_; }
  const ObstacleLayer& obstacles() const { return obstacles_; }
  /// An immutable copy to hand to another thread (the planner).
  std::shared_ptr<const Costmap> snapshot() const { return std::make_shared<const Costmap>(inflated_); }

 private:
  void combine(const CellBox& box);
  void explain_static();
  LayersParams params_;
  Costmap static_;
  ObstacleLayer obstacles_;
  Costmap combined_;
  Costmap inflated_;
  Inflator inflator_;
};

}  // namespace alphanav::costmap_2d
