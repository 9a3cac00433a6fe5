// The obstacle layer: depth frames → obstacle / free cells on the costmap
// grid. Valid pixels are back-projected into `map` (REP-105; the floor is
// z = 0), points within the height band mark their cell, and every ray clears
// the cells it passed on its way (to max_range when it hit nothing nearer),
// so obstacles that moved or vanished disappear. All of it only inside a
// square window around the robot; pixels without data never clear. Optional
// hysteresis (mark_frames, clear_frames) keeps noisy edge cells from flickering,
// which matters because every flip re-inflates a disc of cells and so turns an
// unchanged world into a 'changed' costmap for the replanning policy.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "alphanav/costmap_2d/depth_image.hpp"
#include "alphanav/costmap_2d/grid.hpp"
#include "alphanav/costmap_2d/inflation.hpp"

namespace alphanav::costmap_2d {

struct ObstacleParams {
  double min_range = 0.2;             ///< [m] depth below this is ignored (D435 ≈ 0.17 m)
  double max_range = 4.0;             ///< [m] rays clear up to here; farther points do not mark
  double min_obstacle_height = 0.03;  ///< [m] above the floor (z in `map`); lower points are floor
  double max_obstacle_height = 0.25;  ///< [m] higher points (e.g. a table top) do not mark
  double window = 3.0;                ///< [m] half-size of the marking/clearing square around the robot
  int pixel_stride = 2;               ///< use every n-th pixel in u and v
  int min_points = 2;                 ///< points in a cell, in one frame, to mark it
  /// Hysteresis against flicker at obstacle edges (depth noise): a cell turns
  /// lethal after `mark_frames` frames in a row that mark it, and free after
  /// `clear_frames` frames in a row whose rays pass it without a mark. Frames
  /// that do not see the cell keep its run. 1 and 1: every frame decides.
  int mark_frames = 1;
  int clear_frames = 1;
};

struct ObstacleFrameStats {
  std::size_t points = 0;           ///< valid pixels used
  std::size_t obstacle_points = 0;  ///< within the height band
  std::size_t marked = 0;           ///< cells set to lethal this frame
  std::size_t cleared = 0;          ///< cells set to free this frame
};

class ObstacleLayer {
 public:
  /// `geometry` gives size, resolution and origin; its costs are ignored.
  /// Cells start unknown (255) when track_unknown_space, else free.
  ObstacleLayer(const Costmap& geometry, ObstacleParams params, bool track_unknown_space);

  /// Applies one frame. `map_T_camera` is the optical frame's pose in `map`,
  /// `robot` the robot's position in `map` [m] (the window's centre).
  /// Returns the box of cells whose value changed (empty if none).
  CellBox update(const DepthImage& image, const PinholeIntrinsics& k, const Eigen::Isometry3d& map_T_camera,
                 const Eigen::Vector2d& robot);

  /// Cells (1) where depth points do not mark: observations already explained
  /// by the static map (see LayersParams::static_match_distance). Empty: none.
  void set_explained(std::vector<std::uint8_t> mask) { explained_ = std::move(mask); }

  const Costmap& grid() const { return grid_; }
  const ObstacleFrameStats& last_stats() const { return stats_; }
  const ObstacleParams& params() const { return params_; }

 private:
  void prepare_rays(const PinholeIntrinsics& k);
  void trace(int x0, int y0, int x1, int y1, const CellBox& w);

  ObstacleParams params_;
  Costmap grid_;
  ObstacleFrameStats stats_;
  // Unit-z rays of the sampled pixels in the optical frame, and their pixels.
  PinholeIntrinsics rays_for_{};
  Eigen::Matrix3Xd rays_;
  Eigen::Matrix3Xd rays_map_;
  std::vector<int> ray_u_, ray_v_;
  // Per-frame scratch over the window (stamped: no clearing between frames).
  std::vector<std::uint16_t> hits_;
  std::vector<std::uint32_t> hit_stamp_, clear_stamp_, end_stamp_;
  std::uint32_t frame_ = 0;
  // Per cell of the whole grid: frames in a row that marked / cleared it (saturating).
  std::vector<std::uint8_t> mark_run_, clear_run_;
  std::vector<std::uint8_t> explained_;
  int win_w_ = 0, win_x0_ = 0, win_y0_ = 0;
};

}  // namespace alphanav::costmap_2d
