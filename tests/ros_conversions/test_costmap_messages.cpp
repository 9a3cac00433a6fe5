// Nav2's costmap messages in: costmap_raw cell for cell, update windows that
// patch only their box, and updates that cannot belong to the map refused
// with the map left as it was.
#include <catch2/catch.hpp>

#include "alphanav/ros_conversions/costmap_messages.hpp"

using namespace alphanav;
using ros_conversions::ConversionError;

namespace {
nav2_msgs::msg::Costmap raw(std::uint32_t w, std::uint32_t h, float res = 0.05f) {
  nav2_msgs::msg::Costmap m;
  m.header().frame_id("map");
  m.metadata().size_x(w);
  m.metadata().size_y(h);
  m.metadata().resolution(res);
  m.metadata().origin().position().x(-1.0);
  m.metadata().origin().position().y(-2.0);
  m.metadata().origin().orientation().w(1.0);
  m.data().resize(static_cast<std::size_t>(w) * h);
  for (std::size_t i = 0; i < m.data().size(); ++i) m.data()[i] = static_cast<std::uint8_t>(i % 256);
  return m;
}
}  // namespace

TEST_CASE("costmap_raw becomes a costmap cell for cell, with its geometry") {
  const auto m = raw(40, 30);
  const planner_core::Costmap c = ros_conversions::to_costmap(m);
  CHECK(c.width == 40);
  CHECK(c.height == 30);
  CHECK(c.resolution == 0.05);  // the float's shortest decimal
  CHECK(c.origin_x == -1.0);
  CHECK(c.origin_y == -2.0);
  for (std::size_t i = 0; i < c.size(); ++i) REQUIRE(c.cells[i] == m.data()[i]);  // 253, 254, 255 too
  auto bad = m;
  bad.data().pop_back();
  CHECK_THROWS_WITH(ros_conversions::to_costmap(bad), Catch::Contains("1199 cells") && Catch::Contains("40 x 30"));
  bad = raw(0, 30);
  CHECK_THROWS_WITH(ros_conversions::to_costmap(bad), Catch::Contains("size_x/size_y is 0"));
  bad = raw(4, 3, 0.0f);
  CHECK_THROWS_WITH(ros_conversions::to_costmap(bad), Catch::Contains("resolution"));
  bad = raw(4, 3);
  bad.metadata().origin().orientation().z(0.7071);
  bad.metadata().origin().orientation().w(0.7071);
  CHECK_THROWS_WITH(ros_conversions::to_costmap(bad), Catch::Contains("rotated"));
}

TEST_CASE("an update rewrites its window only, and one that does not fit is refused and changes nothing") {
  planner_core::Costmap map(20, 10, 0.05);
  nav2_msgs::msg::CostmapUpdate u;
  u.x(3);
  u.y(2);
  u.size_x(4);
  u.size_y(3);
  u.data().assign(12, 200);
  u.data()[11] = 254;
  const planner_core::CellBox box = ros_conversions::apply_update(map, u);
  CHECK((box.x0 == 3 && box.y0 == 2 && box.x1 == 6 && box.y1 == 4));
  std::size_t changed = 0;
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) changed += map.at({x, y}) != 0;
  CHECK(changed == 12);
  CHECK(map.at({6, 4}) == 254);
  CHECK(map.at({3, 2}) == 200);
  const planner_core::Costmap before = map;
  auto outside = u;
  outside.x(18);  // 18 + 4 > 20
  CHECK_THROWS_WITH(ros_conversions::apply_update(map, outside), Catch::Contains("does not fit the last full 20 x 10"));
  auto short_data = u;
  short_data.data().pop_back();
  CHECK_THROWS_WITH(ros_conversions::apply_update(map, short_data),
                    Catch::Contains("11 values") && Catch::Contains("needs 12"));
  auto empty = u;
  empty.size_x(0);
  empty.data().clear();
  CHECK_THROWS_WITH(ros_conversions::apply_update(map, empty), Catch::Contains("empty"));
  CHECK(map.cells == before.cells);

  // The OccupancyGrid's update: occupancy values, converted as the full grid's.
  map_msgs::msg::OccupancyGridUpdate g;
  g.x(0);
  g.y(0);
  g.width(2);
  g.height(1);
  g.data() = {100, -1};
  ros_conversions::apply_update(map, g, ros_conversions::OccupancyEncoding::kNav2Costmap);
  CHECK(map.at({0, 0}) == planner_core::cost::kLethal);
  CHECK(map.at({1, 0}) == planner_core::cost::kUnknown);
  g.data() = {50, 101};
  const planner_core::Costmap before2 = map;
  CHECK_THROWS_WITH(ros_conversions::apply_update(map, g, ros_conversions::OccupancyEncoding::kMap),
                    Catch::Contains("data[1] = 101"));
  CHECK(map.cells == before2.cells);
  g.x(-1);
  CHECK_THROWS_WITH(ros_conversions::apply_update(map, g, ros_conversions::OccupancyEncoding::kMap),
                    Catch::Contains("does not fit"));
}
