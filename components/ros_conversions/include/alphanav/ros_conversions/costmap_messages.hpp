// Nav2's costmap messages as planner_core costmaps: nav2_msgs/Costmap
// (costmap_raw, the raw costs 0..255, no lossy conversion) and the update
// windows that patch the last full one: nav2_msgs/CostmapUpdate (Jazzy's
// costmap_raw_updates) and map_msgs/OccupancyGridUpdate (costmap_updates, on
// an OccupancyGrid costmap). A full message resets; an update rewrites its
// window in place and says which box it was, so a consumer that diffs (the
// replanning policy) reads only that box.
#pragma once

#include <map_msgs/msg/OccupancyGridUpdate.h>
#include <nav2_msgs/msg/Costmap.h>
#include <nav2_msgs/msg/CostmapUpdate.h>

#include "alphanav/planner_core/costmap.hpp"
#include "alphanav/ros_conversions/conversions.hpp"

namespace alphanav::ros_conversions {

/// A costmap as Nav2's costmap_raw (the raw costs).
nav2_msgs::msg::Costmap to_costmap_raw(const planner_core::Costmap& map, const std::string& frame_id,
                                       const builtin_interfaces::msg::Time& stamp);
/// The window `box` [cells] of `map` as the two update messages Nav2
/// publishes: raw costs, and occupancy values (Nav2's cost → occupancy table).
nav2_msgs::msg::CostmapUpdate to_costmap_update(const planner_core::Costmap& map, const planner_core::CellBox& box,
                                                const std::string& frame_id,
                                                const builtin_interfaces::msg::Time& stamp);
map_msgs::msg::OccupancyGridUpdate to_occupancy_grid_update(const planner_core::Costmap& map,
                                                            const planner_core::CellBox& box,
                                                            const std::string& frame_id,
                                                            const builtin_interfaces::msg::Time& stamp);

/// costmap_raw as costs, cell for cell. Throws ConversionError (naming the
/// field) for an empty or inconsistent map, a resolution that is not > 0, a
/// non-finite or rotated origin.
planner_core::Costmap to_costmap(const nav2_msgs::msg::Costmap& m);

/// Rewrites the update's window of `map` [cells] and returns it. Throws
/// ConversionError, leaving `map` as it was, when the window does not lie
/// inside `map` or the data is not size_x · size_y values (an update for
/// another map than the last full one).
planner_core::CellBox apply_update(planner_core::Costmap& map, const nav2_msgs::msg::CostmapUpdate& u);
/// The same for an OccupancyGrid's update (values −1..100, else ConversionError).
planner_core::CellBox apply_update(planner_core::Costmap& map, const map_msgs::msg::OccupancyGridUpdate& u,
                                   OccupancyEncoding encoding);

}  // namespace alphanav::ros_conversions
