// Conversions between ROS 2 messages and alphanav's cores: time stamps,
// planar poses, and costmaps ↔ nav_msgs/OccupancyGrid with Nav2's value
// mapping. Messages that cannot be converted throw ConversionError naming the
// field and value.
#pragma once

#include <builtin_interfaces/msg/Time.h>
#include <geometry_msgs/msg/Pose.h>
#include <geometry_msgs/msg/Quaternion.h>
#include <nav_msgs/msg/OccupancyGrid.h>
#include <tf2_msgs/msg/TFMessage.h>

#include <array>
#include <chrono>
#include <stdexcept>
#include <string>

#include "alphanav/map_io/map_io.hpp"
#include "alphanav/planner_core/costmap.hpp"

namespace alphanav::ros_conversions {

class ConversionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The node clock's time (runtime/clock.hpp: wall time unless time_scale or /clock say otherwise).
builtin_interfaces::msg::Time now();
builtin_interfaces::msg::Time to_time(std::chrono::system_clock::time_point t);
/// Seconds since the epoch.
double to_seconds(const builtin_interfaces::msg::Time& t);

/// A rotation about z by `yaw` [rad].
geometry_msgs::msg::Quaternion quaternion_from_yaw(double yaw);
/// The yaw [rad] of a quaternion (its rotation about z, REP-103).
double yaw_from_quaternion(const geometry_msgs::msg::Quaternion& q);

/// A planar robot pose as REP-105 /tf: map → odom (identity: no drift) and
/// odom → base_link at (x, y, yaw) [m, m, rad].
tf2_msgs::msg::TFMessage planar_pose_tf(const builtin_interfaces::msg::Time& stamp, double x, double y, double yaw);
/// The same with a map → odom correction (x, y, yaw) [m, m, rad] for drifting odometry.
tf2_msgs::msg::TFMessage planar_pose_tf(const builtin_interfaces::msg::Time& stamp,
                                        const std::array<double, 3>& map_odom, const std::array<double, 3>& odom_base);

/// A map_server map as the OccupancyGrid nav2_map_server publishes.
nav_msgs::msg::OccupancyGrid to_occupancy_grid(const map_io::OccupancyMap& map, const std::string& frame_id,
                                               const builtin_interfaces::msg::Time& stamp);
/// A costmap as Nav2 publishes it (cost → occupancy value conversion).
nav_msgs::msg::OccupancyGrid to_occupancy_grid(const planner_core::Costmap& map, const std::string& frame_id,
                                               const builtin_interfaces::msg::Time& stamp);
/// How occupancy values map back to costs.
enum class OccupancyEncoding {
  /// A map (nav2 static layer): −1 → 255, 100 → 254, else round(v·254/100).
  kMap,
  /// A costmap published with Nav2's cost → occupancy table, inverted so
  /// that nothing lethal or inscribed becomes traversable: 0 → 0, 99 → 253,
  /// 100 → 254, −1 → 255, 1..98 → the smallest cost publishing as v.
  kNav2Costmap,
};

/// The names a grid message gives its fields, for errors.
struct GridFields {
  const char* message;  ///< "OccupancyGrid"
  const char* info;     ///< "info": where resolution and origin are
  const char* size;     ///< "info.width/height"
};
/// A costmap of w × h cells (all free) with the message's resolution and
/// origin, after the checks every grid message needs: not empty, `values`
/// = w · h, resolution > 0 (float32 taken as its shortest decimal), origin
/// finite and not rotated. Throws ConversionError naming the field.
planner_core::Costmap checked_grid(const GridFields& fields, std::uint64_t w, std::uint64_t h, std::size_t values,
                                   float resolution, const geometry_msgs::msg::Pose& origin);

/// One occupancy value (−1..100, checked by the caller) as a cost.
std::uint8_t occupancy_value_to_cost(std::int8_t v, OccupancyEncoding encoding);

/// An OccupancyGrid as costs. Throws ConversionError for an empty or
/// inconsistent grid, a non-positive or non-finite resolution, a rotated
/// origin, or values outside −1..100.
planner_core::Costmap to_costmap(const nav_msgs::msg::OccupancyGrid& grid,
                                 OccupancyEncoding encoding = OccupancyEncoding::kMap);

}  // namespace alphanav::ros_conversions
