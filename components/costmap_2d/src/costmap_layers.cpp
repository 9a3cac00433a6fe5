#include "alphanav/costmap_2d/costmap_layers.hpp"

#include <algorithm>

namespace alphanav::costmap_2d {

CostmapLayers::CostmapLayers(const Costmap& static_map, LayersParams params)
    : params_(params),
      static_(static_map),
      obstacles_(static_map, params.obstacles, params.track_unknown_space),
      inflator_(params.inflation, static_map.resolution) {
  set_static(static_map);
}

void CostmapLayers::set_static(const Costmap& static_map) {
  if (!static_map.same_geometry(obstacles_.grid()))
    obstacles_ = ObstacleLayer(static_map, params_.obstacles, params_.track_unknown_space);
  if (static_map.resolution != static_.resolution) inflator_ = Inflator(params_.inflation, static_map.resolution);
  static_ = static_map;
  if (!params_.track_unknown_space)
    for (auto& c : static_.cells)
      if (c == cost::kUnknown) c = cost::kFree;
  explain_static();
  combined_ = static_;
  combine({0, 0, static_.width - 1, static_.height - 1});
  inflator_.inflate(combined_, inflated_);
}

void CostmapLayers::explain_static() {
  if (params_.static_match_distance <= 0) {
    obstacles_.set_explained({});
    return;
  }
  const double r = params_.static_match_distance / static_.resolution;  // [cells]
  const int ri = static_cast<int>(std::floor(r + 1e-9));
  std::vector<std::uint8_t> mask(static_.size(), 0);
  for (int y = 0; y < static_.height; ++y)
    for (int x = 0; x < static_.width; ++x) {
      if (static_.at({x, y}) != cost::kLethal) continue;
      for (int dy = -ri; dy <= ri; ++dy)
        for (int dx = -ri; dx <= ri; ++dx) {
          const Cell c{x + dx, y + dy};
          if (static_.contains(c) && dx * dx + dy * dy <= r * r + 1e-9) mask[static_.index(c)] = 1;
        }
    }
  obstacles_.set_explained(std::move(mask));
}

void CostmapLayers::combine(const CellBox& b) {
  const Costmap& ob = obstacles_.grid();
  for (int y = b.y0; y <= b.y1; ++y)
    for (int x = b.x0; x <= b.x1; ++x) {
      const std::size_t i = static_.index({x, y});
      const std::uint8_t s = static_.cells[i], o = ob.cells[i];
      std::uint8_t v = s;
      if (o != cost::kUnknown) v = s == cost::kUnknown ? o : std::max(s, o);
      combined_.cells[i] = v;
    }
}

CellBox CostmapLayers::add_depth(const DepthImage& image, const PinholeIntrinsics& k,
                                 const Eigen::Isometry3d& map_T_camera, const Eigen::Vector2d& robot) {
  const CellBox changed = obstacles_.update(image, k, map_T_camera, robot);
  if (changed.empty()) return changed;
  combine(changed);
  return inflator_.reinflate(combined_, changed, inflated_);
}

}  // namespace alphanav::costmap_2d
