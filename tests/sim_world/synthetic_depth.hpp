// The tests' names for planner_core's depth renderer.
#pragma once

#include "alphanav/sim_world/depth_render.hpp"

namespace alphanav::testing {
using costmap_2d::camera_pose;
using costmap_2d::optical_in_camera_link;
using sim_world::Box;
using sim_world::d435;
using sim_world::render;
inline costmap_2d::DepthImage view(const std::vector<std::uint16_t>& mm, int w, int h) {
  return costmap_2d::depth_view(mm, w, h);
}
}  // namespace alphanav::testing
