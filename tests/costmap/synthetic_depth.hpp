// The tests' names for planner_core's depth renderer.
#pragma once

#include "alphanav/planner_core/depth_render.hpp"

namespace alphanav::testing {
using planner_core::Box;
using planner_core::camera_pose;
using planner_core::d435;
using planner_core::optical_to_base;
using planner_core::render;
inline planner_core::DepthImage view(const std::vector<std::uint16_t>& mm, int w, int h) {
  return planner_core::depth_view(mm, w, h);
}
}  // namespace alphanav::testing
