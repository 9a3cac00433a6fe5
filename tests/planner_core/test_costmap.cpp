#include <catch2/catch.hpp>

#include "alphanav/planner_core/costmap.hpp"

using namespace alphanav::planner_core;

TEST_CASE("costmap values convert to OccupancyGrid as Nav2 does") {
  CHECK(cost_to_occupancy(0) == 0);
  CHECK(cost_to_occupancy(253) == 99);
  CHECK(cost_to_occupancy(254) == 100);
  CHECK(cost_to_occupancy(255) == -1);
  CHECK(cost_to_occupancy(1) == 1);
  CHECK(cost_to_occupancy(252) == 1 + 97 * 251 / 251);
  CHECK(cost_to_occupancy(128) == 1 + 97 * 127 / 251);
  for (int c = 1; c <= 252; ++c) {
    const int v = cost_to_occupancy(static_cast<std::uint8_t>(c));
    CHECK(v >= 1);
    CHECK(v <= 98);
  }
}

TEST_CASE("OccupancyGrid values convert to costs as Nav2 does") {
  CHECK(occupancy_to_cost(-1) == 255);
  CHECK(occupancy_to_cost(0) == 0);
  CHECK(occupancy_to_cost(100) == 254);
  CHECK(occupancy_to_cost(50) == 127);
  CHECK(occupancy_to_cost(99) == 251);   // round(251.46)
  CHECK(occupancy_to_cost(1) == 3);      // round(2.54)
  CHECK(occupancy_to_cost(101) == 255);  // invalid values are unknown
}

TEST_CASE("world and cell coordinates agree, with bounds checks") {
  Costmap m(10, 5, 0.1, -1.0, 2.0);
  auto c = m.world_to_cell(-1.0 + 0.05, 2.0 + 0.05);
  REQUIRE(c);
  CHECK(*c == Cell{0, 0});
  c = m.world_to_cell(-1.0 + 0.95, 2.0 + 0.45);
  REQUIRE(c);
  CHECK(*c == Cell{9, 4});
  CHECK_FALSE(m.world_to_cell(-1.0001, 2.1));
  CHECK_FALSE(m.world_to_cell(0.0, 2.5));  // x = 1.0 m past the last cell
  CHECK_FALSE(m.world_to_cell(std::nan(""), 2.1));
  double wx, wy;
  m.cell_to_world({3, 2}, wx, wy);
  CHECK(wx == Approx(-1.0 + 0.35));
  CHECK(wy == Approx(2.0 + 0.25));
  CHECK(m.index({3, 2}) == 23);
  CHECK(m.cell_of(23) == Cell{3, 2});
}
