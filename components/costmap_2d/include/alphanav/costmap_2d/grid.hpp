// Costmap building works on planning's grid: these are planner_core's types.
#pragma once

#include "alphanav/planner_core/costmap.hpp"

namespace alphanav::costmap_2d {
using planner_core::Cell;
using planner_core::CellBox;
using planner_core::Costmap;
using planner_core::GridGeometry;
namespace cost = planner_core::cost;
}  // namespace alphanav::costmap_2d
