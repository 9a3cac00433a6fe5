#include "alphanav/ros_conversions/conversions.hpp"

#include <array>
#include <cmath>

#include "alphanav/runtime/clock.hpp"

namespace alphanav::ros_conversions {

namespace {
builtin_interfaces::msg::Time time_from_ns(std::int64_t ns) {
  builtin_interfaces::msg::Time out;
  out.sec(static_cast<std::int32_t>(ns / 1000000000));
  out.nanosec(static_cast<std::uint32_t>(ns % 1000000000));
  return out;
}
}  // namespace

builtin_interfaces::msg::Time to_time(std::chrono::system_clock::time_point t) {
  return time_from_ns(std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count());
}

builtin_interfaces::msg::Time now() {
  return time_from_ns(runtime::node_clock::now_ns());
}

double to_seconds(const builtin_interfaces::msg::Time& t) {
  return t.sec() + t.nanosec() * 1e-9;
}

geometry_msgs::msg::Quaternion quaternion_from_yaw(double yaw) {
  geometry_msgs::msg::Quaternion q;
  q.x(0.0);
  q.y(0.0);
  q.z(std::sin(yaw / 2));
  q.w(std::cos(yaw / 2));
  return q;
}

double yaw_from_quaternion(const geometry_msgs::msg::Quaternion& q) {
  return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}

tf2_msgs::msg::TFMessage planar_pose_tf(const builtin_interfaces::msg::Time& stamp, double x, double y, double yaw) {
  return planar_pose_tf(stamp, {0.0, 0.0, 0.0}, {x, y, yaw});
}

tf2_msgs::msg::TFMessage planar_pose_tf(const builtin_interfaces::msg::Time& stamp,
                                        const std::array<double, 3>& map_odom, const std::array<double, 3>& odom_base) {
  auto planar = [&](const char* parent, const char* child, const std::array<double, 3>& p) {
    geometry_msgs::msg::TransformStamped t;
    t.header().frame_id(parent);
    t.header().stamp(stamp);
    t.child_frame_id(child);
    t.transform().translation().x(p[0]);
    t.transform().translation().y(p[1]);
    t.transform().rotation(quaternion_from_yaw(p[2]));
    return t;
  };
  tf2_msgs::msg::TFMessage m;
  m.transforms({planar("map", "odom", map_odom), planar("odom", "base_link", odom_base)});
  return m;
}

namespace {
void fill_info(nav_msgs::msg::OccupancyGrid& g, int w, int h, double res, double ox, double oy, double yaw,
               const std::string& frame, const builtin_interfaces::msg::Time& stamp) {
  g.header().frame_id(frame);
  g.header().stamp(stamp);
  g.info().map_load_time(stamp);
  g.info().resolution(static_cast<float>(res));
  g.info().width(static_cast<std::uint32_t>(w));
  g.info().height(static_cast<std::uint32_t>(h));
  g.info().origin().position().x(ox);
  g.info().origin().position().y(oy);
  g.info().origin().position().z(0.0);
  g.info().origin().orientation(quaternion_from_yaw(yaw));
}
}  // namespace

nav_msgs::msg::OccupancyGrid to_occupancy_grid(const map_io::OccupancyMap& map, const std::string& frame_id,
                                               const builtin_interfaces::msg::Time& stamp) {
  nav_msgs::msg::OccupancyGrid g;
  fill_info(g, map.width, map.height, map.meta.resolution, map.meta.origin[0], map.meta.origin[1], map.meta.origin[2],
            frame_id, stamp);
  g.data(map.data);
  return g;
}

nav_msgs::msg::OccupancyGrid to_occupancy_grid(const planner_core::Costmap& map, const std::string& frame_id,
                                               const builtin_interfaces::msg::Time& stamp) {
  nav_msgs::msg::OccupancyGrid g;
  fill_info(g, map.width, map.height, map.resolution, map.origin_x, map.origin_y, 0.0, frame_id, stamp);
  std::vector<std::int8_t> data(map.size());
  for (std::size_t i = 0; i < map.size(); ++i) data[i] = planner_core::cost_to_occupancy(map.cells[i]);
  g.data(std::move(data));
  return g;
}

namespace {
// For each occupancy value 1..98 the smallest cost in 1..252 Nav2 publishes
// as it: the round trip never raises a cost into the blocked range.
std::array<std::uint8_t, 101> nav2_inverse() {
  std::array<std::uint8_t, 101> t{};
  t.fill(0);
  for (int c = 252; c >= 1; --c)
    t[static_cast<std::size_t>(planner_core::cost_to_occupancy(static_cast<std::uint8_t>(c)))] =
        static_cast<std::uint8_t>(c);
  t[0] = 0;
  t[99] = planner_core::cost::kInscribed;
  t[100] = planner_core::cost::kLethal;
  return t;
}
}  // namespace

std::uint8_t occupancy_value_to_cost(std::int8_t v, OccupancyEncoding encoding) {
  static const std::array<std::uint8_t, 101> inverse = nav2_inverse();
  if (encoding == OccupancyEncoding::kNav2Costmap)
    return v < 0 ? planner_core::cost::kUnknown : inverse[static_cast<std::size_t>(v)];
  return planner_core::occupancy_to_cost(v);  // 100 → 254
}

planner_core::Costmap checked_grid(const GridFields& f, std::uint64_t w, std::uint64_t h, std::size_t values,
                                   float resolution, const geometry_msgs::msg::Pose& origin) {
  const std::string msg = f.message;
  // The message carries float32: 0.05f is 0.0500000007, which would put a
  // point at exactly 1.0 m into cell 19 instead of 20. Take the shortest
  // decimal that is the same float (0.05) when there is one.
  double res = resolution;
  const double snapped = std::round(static_cast<double>(resolution) * 1e7) / 1e7;
  if (static_cast<float>(snapped) == resolution) res = snapped;
  if (w == 0 || h == 0) throw ConversionError(msg + " " + f.size + " is 0 (empty map)");
  if (w * h != values)
    throw ConversionError(msg + " data has " + std::to_string(values) + " cells, " + f.info + " says " +
                          std::to_string(w) + " x " + std::to_string(h));
  if (!(res > 0.0) || !std::isfinite(res))
    throw ConversionError(msg + " " + f.info + ".resolution " + std::to_string(res) + " is not > 0");
  if (!std::isfinite(origin.position().x()) || !std::isfinite(origin.position().y()))
    throw ConversionError(msg + " " + f.info + ".origin.position is not finite");
  const double yaw = yaw_from_quaternion(origin.orientation());
  if (std::abs(yaw) > 1e-6)
    throw ConversionError(msg + " " + f.info + ".origin is rotated (yaw " + std::to_string(yaw) +
                          " rad); only axis-aligned grids are supported");
  return planner_core::Costmap(static_cast<int>(w), static_cast<int>(h), res, origin.position().x(),
                               origin.position().y());
}

planner_core::Costmap to_costmap(const nav_msgs::msg::OccupancyGrid& grid, OccupancyEncoding encoding) {
  planner_core::Costmap c =
      checked_grid({"OccupancyGrid", "info", "info.width/height"}, grid.info().width(), grid.info().height(),
                   grid.data().size(), grid.info().resolution(), grid.info().origin());
  for (std::size_t i = 0; i < c.size(); ++i) {
    const std::int8_t v = grid.data()[i];
    if (v < -1 || v > 100)
      throw ConversionError("OccupancyGrid data[" + std::to_string(i) + "] = " + std::to_string(v) +
                            " is outside -1..100");
    c.cells[i] = occupancy_value_to_cost(v, encoding);
  }
  return c;
}

}  // namespace alphanav::ros_conversions
