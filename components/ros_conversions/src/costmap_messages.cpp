#include "alphanav/ros_conversions/costmap_messages.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace alphanav::ros_conversions {

namespace {
std::string box_text(std::int64_t x, std::int64_t y, std::int64_t w, std::int64_t h) {
  return std::to_string(w) + " x " + std::to_string(h) + " at (" + std::to_string(x) + ", " + std::to_string(y) + ")";
}

// The window [x, x + w) × [y, y + h) of a `what` with `n` values, checked against `map`.
planner_core::CellBox checked_window(const planner_core::Costmap& map, std::int64_t x, std::int64_t y, std::int64_t w,
                                     std::int64_t h, std::size_t n, const char* what) {
  if (w <= 0 || h <= 0) throw ConversionError(std::string(what) + " window " + box_text(x, y, w, h) + " is empty");
  if (x < 0 || y < 0 || x + w > map.width || y + h > map.height)
    throw ConversionError(std::string(what) + " window " + box_text(x, y, w, h) + " does not fit the last full " +
                          std::to_string(map.width) + " x " + std::to_string(map.height) + " map");
  if (static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(h) != n)
    throw ConversionError(std::string(what) + " data has " + std::to_string(n) + " values, the window " +
                          box_text(x, y, w, h) + " needs " + std::to_string(w * h));
  return {static_cast<int>(x), static_cast<int>(y), static_cast<int>(x + w - 1), static_cast<int>(y + h - 1)};
}
}  // namespace

nav2_msgs::msg::Costmap to_costmap_raw(const planner_core::Costmap& map, const std::string& frame_id,
                                       const builtin_interfaces::msg::Time& stamp) {
  nav2_msgs::msg::Costmap m;
  m.header().frame_id(frame_id);
  m.header().stamp(stamp);
  auto& md = m.metadata();
  md.update_time(stamp);
  md.layer("master");  // as Nav2 names the combined costmap
  md.resolution(static_cast<float>(map.resolution));
  md.size_x(static_cast<std::uint32_t>(map.width));
  md.size_y(static_cast<std::uint32_t>(map.height));
  md.origin().position().x(map.origin_x);
  md.origin().position().y(map.origin_y);
  md.origin().orientation().w(1.0);
  m.data(map.cells);
  return m;
}

namespace {
template <class T, class Value>
void fill_window(T& u, const planner_core::CellBox& box, const std::string& frame_id,
                 const builtin_interfaces::msg::Time& stamp, std::vector<Value>& data, const planner_core::Costmap& map,
                 Value (*convert)(std::uint8_t)) {
  u.header().frame_id(frame_id);
  u.header().stamp(stamp);
  data.clear();
  data.reserve(static_cast<std::size_t>(box.x1 - box.x0 + 1) * static_cast<std::size_t>(box.y1 - box.y0 + 1));
  for (int y = box.y0; y <= box.y1; ++y)
    for (int x = box.x0; x <= box.x1; ++x) data.push_back(convert(map.at({x, y})));
}
std::uint8_t raw_cost(std::uint8_t c) {
  return c;
}
std::int8_t occupancy(std::uint8_t c) {
  return planner_core::cost_to_occupancy(c);
}
}  // namespace

nav2_msgs::msg::CostmapUpdate to_costmap_update(const planner_core::Costmap& map, const planner_core::CellBox& box,
                                                const std::string& frame_id,
                                                const builtin_interfaces::msg::Time& stamp) {
  nav2_msgs::msg::CostmapUpdate u;
  u.x(static_cast<std::uint32_t>(box.x0));
  u.y(static_cast<std::uint32_t>(box.y0));
  u.size_x(static_cast<std::uint32_t>(box.x1 - box.x0 + 1));
  u.size_y(static_cast<std::uint32_t>(box.y1 - box.y0 + 1));
  fill_window(u, box, frame_id, stamp, u.data(), map, &raw_cost);
  return u;
}

map_msgs::msg::OccupancyGridUpdate to_occupancy_grid_update(const planner_core::Costmap& map,
                                                            const planner_core::CellBox& box,
                                                            const std::string& frame_id,
                                                            const builtin_interfaces::msg::Time& stamp) {
  map_msgs::msg::OccupancyGridUpdate u;
  u.x(box.x0);
  u.y(box.y0);
  u.width(static_cast<std::uint32_t>(box.x1 - box.x0 + 1));
  u.height(static_cast<std::uint32_t>(box.y1 - box.y0 + 1));
  fill_window(u, box, frame_id, stamp, u.data(), map, &occupancy);
  return u;
}

planner_core::Costmap to_costmap(const nav2_msgs::msg::Costmap& m) {
  const auto& md = m.metadata();
  planner_core::Costmap c = checked_grid({"Costmap", "metadata", "metadata.size_x/size_y"}, md.size_x(), md.size_y(),
                                         m.data().size(), md.resolution(), md.origin());
  c.cells.assign(m.data().begin(), m.data().end());
  return c;
}

planner_core::CellBox apply_update(planner_core::Costmap& map, const nav2_msgs::msg::CostmapUpdate& u) {
  const planner_core::CellBox box =
      checked_window(map, u.x(), u.y(), u.size_x(), u.size_y(), u.data().size(), "CostmapUpdate");
  const std::size_t w = u.size_x();
  for (int y = box.y0; y <= box.y1; ++y)
    std::copy_n(u.data().begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y - box.y0) * w), w,
                map.cells.begin() + static_cast<std::ptrdiff_t>(map.index({box.x0, y})));
  return box;
}

planner_core::CellBox apply_update(planner_core::Costmap& map, const map_msgs::msg::OccupancyGridUpdate& u,
                                   OccupancyEncoding encoding) {
  const planner_core::CellBox box =
      checked_window(map, u.x(), u.y(), u.width(), u.height(), u.data().size(), "OccupancyGridUpdate");
  for (std::size_t i = 0; i < u.data().size(); ++i)
    if (u.data()[i] < -1 || u.data()[i] > 100)
      throw ConversionError("OccupancyGridUpdate data[" + std::to_string(i) + "] = " + std::to_string(u.data()[i]) +
                            " is outside -1..100");
  const std::size_t w = u.width();
  for (std::size_t i = 0; i < u.data().size(); ++i) {
    const int x = box.x0 + static_cast<int>(i % w), y = box.y0 + static_cast<int>(i / w);
    map.at({x, y}) = occupancy_value_to_cost(u.data()[i], encoding);
  }
  return box;
}

}  // namespace alphanav::ros_conversions
