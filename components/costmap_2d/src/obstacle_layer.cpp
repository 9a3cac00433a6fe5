#include "alphanav/costmap_2d/obstacle_layer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace alphanav::costmap_2d {

ObstacleLayer::ObstacleLayer(const Costmap& geometry, ObstacleParams params, bool track_unknown_space)
    : params_(params),
      grid_(geometry.width, geometry.height, geometry.resolution, geometry.origin_x, geometry.origin_y,
            track_unknown_space ? cost::kUnknown : cost::kFree) {
  params_.pixel_stride = std::max(1, params_.pixel_stride);
  params_.min_points = std::max(1, params_.min_points);
  params_.mark_frames = std::clamp(params_.mark_frames, 1, 255);
  params_.clear_frames = std::clamp(params_.clear_frames, 1, 255);
  mark_run_.assign(grid_.size(), 0);
  clear_run_.assign(grid_.size(), 0);
  const int half = static_cast<int>(std::ceil(params_.window / grid_.resolution));
  win_w_ = 2 * half + 1;
  const std::size_t n = static_cast<std::size_t>(win_w_) * static_cast<std::size_t>(win_w_);
  hits_.assign(n, 0);
  hit_stamp_.assign(n, 0);
  clear_stamp_.assign(n, 0);
  end_stamp_.assign(n, 0);
}

void ObstacleLayer::prepare_rays(const PinholeIntrinsics& k) {
  if (k.width == rays_for_.width && k.height == rays_for_.height && k.fx == rays_for_.fx && k.fy == rays_for_.fy &&
      k.cx == rays_for_.cx && k.cy == rays_for_.cy && rays_.cols() > 0)
    return;
  rays_for_ = k;
  const int s = params_.pixel_stride;
  const int nu = (k.width + s - 1) / s, nv = (k.height + s - 1) / s;
  rays_.resize(3, nu * nv);
  ray_u_.resize(static_cast<std::size_t>(nu * nv));
  ray_v_.resize(static_cast<std::size_t>(nu * nv));
  int i = 0;
  for (int v = 0; v < k.height; v += s)
    for (int u = 0; u < k.width; u += s, ++i) {
      rays_.col(i) << (u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0;
      ray_u_[static_cast<std::size_t>(i)] = u;
      ray_v_[static_cast<std::size_t>(i)] = v;
    }
  rays_map_.resize(3, rays_.cols());
}

// Clears the cells from (x0, y0) up to, not including, (x1, y1) (Bresenham),
// within the window `w`.
void ObstacleLayer::trace(int x0, int y0, int x1, int y1, const CellBox& w) {
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  int x = x0, y = y0;
  while (x != x1 || y != y1) {
    if (x < w.x0 || x > w.x1 || y < w.y0 || y > w.y1) return;
    clear_stamp_[static_cast<std::size_t>((y - win_y0_) * win_w_ + (x - win_x0_))] = frame_;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y += sy;
    }
  }
}

CellBox ObstacleLayer::update(const DepthImage& image, const PinholeIntrinsics& k,
                              const Eigen::Isometry3d& map_T_camera, const Eigen::Vector2d& robot) {
  stats_ = {};
  prepare_rays(k);
  if (++frame_ == 0) {  // stamps wrapped: reset once
    std::fill(hit_stamp_.begin(), hit_stamp_.end(), 0);
    std::fill(clear_stamp_.begin(), clear_stamp_.end(), 0);
    std::fill(end_stamp_.begin(), end_stamp_.end(), 0);
    frame_ = 1;
  }
  const int half = win_w_ / 2;
  const Cell robot_cell = grid_.cell_at(robot.x(), robot.y());
  win_x0_ = robot_cell.x - half;
  win_y0_ = robot_cell.y - half;
  const CellBox w{std::max(0, win_x0_), std::max(0, win_y0_), std::min(grid_.width - 1, win_x0_ + win_w_ - 1),
                  std::min(grid_.height - 1, win_y0_ + win_w_ - 1)};
  if (w.empty()) return {};

  rays_map_.noalias() = map_T_camera.linear() * rays_;
  const Eigen::Vector3d o = map_T_camera.translation();
  const Cell camera_cell = grid_.cell_at(o.x(), o.y());
  auto in_window = [&](int x, int y) { return x >= w.x0 && x <= w.x1 && y >= w.y0 && y <= w.y1; };
  auto slot = [&](int x, int y) { return static_cast<std::size_t>((y - win_y0_) * win_w_ + (x - win_x0_)); };

  for (Eigen::Index i = 0; i < rays_.cols(); ++i) {
    double z = image.depth(ray_u_[static_cast<std::size_t>(i)], ray_v_[static_cast<std::size_t>(i)]);
    if (z <= 0.0 || z < params_.min_range) continue;  // no data never clears
    ++stats_.points;
    const bool beyond = z > params_.max_range;
    if (beyond) z = params_.max_range;
    const Eigen::Vector3d p = o + z * rays_map_.col(i);
    const Cell point_cell = grid_.cell_at(p.x(), p.y());
    const int px = point_cell.x, py = point_cell.y;
    const bool obstacle = !beyond && p.z() >= params_.min_obstacle_height && p.z() <= params_.max_obstacle_height;
    if (obstacle && in_window(px, py) &&
        (explained_.empty() || !explained_[static_cast<std::size_t>(py) * static_cast<std::size_t>(grid_.width) +
                                           static_cast<std::size_t>(px)])) {
      ++stats_.obstacle_points;
      const std::size_t s = slot(px, py);
      if (hit_stamp_[s] != frame_) {
        hit_stamp_[s] = frame_;
        hits_[s] = 0;
      }
      if (hits_[s] < 65535) ++hits_[s];
    }
    // One trace per distinct end cell: many pixels end in the same cell.
    if (in_window(px, py)) {
      const std::size_t s = slot(px, py);
      if (end_stamp_[s] == frame_) continue;
      end_stamp_[s] = frame_;
      // A ray that reached the floor, or nothing within range, saw its end cell free too.
      if (!obstacle && p.z() < params_.min_obstacle_height) clear_stamp_[s] = frame_;
    }
    trace(camera_cell.x, camera_cell.y, px, py, w);
  }

  CellBox changed{grid_.width, grid_.height, -1, -1};
  for (int y = w.y0; y <= w.y1; ++y)
    for (int x = w.x0; x <= w.x1; ++x) {
      const std::size_t s = slot(x, y);
      std::uint8_t& c = grid_.at({x, y});
      std::uint8_t v = c;
      const std::size_t g = grid_.index({x, y});
      if (hit_stamp_[s] == frame_ && hits_[s] >= params_.min_points) {
        clear_run_[g] = 0;
        if (mark_run_[g] < 255) ++mark_run_[g];
        if (mark_run_[g] >= params_.mark_frames) v = cost::kLethal;
      } else if (clear_stamp_[s] == frame_) {
        mark_run_[g] = 0;
        if (clear_run_[g] < 255) ++clear_run_[g];
        if (clear_run_[g] >= params_.clear_frames) v = cost::kFree;
      }
      if (v == c) continue;
      (v == cost::kLethal ? stats_.marked : stats_.cleared) += 1;
      c = v;
      changed.x0 = std::min(changed.x0, x);
      changed.y0 = std::min(changed.y0, y);
      changed.x1 = std::max(changed.x1, x);
      changed.y1 = std::max(changed.y1, y);
    }
  return changed;
}

}  // namespace alphanav::costmap_2d
