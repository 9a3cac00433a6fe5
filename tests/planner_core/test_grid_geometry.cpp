#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "alphanav/planner_core/costmap.hpp"

using namespace alphanav::planner_core;

TEST_CASE("GridGeometry: world to cell and back on a grid with an offset origin") {
  const GridGeometry g{10, 5, 0.5, -2.0, 1.0};
  REQUIRE(g.cell_count() == 50);
  CHECK(g.world_to_cell(-2.0, 1.0) == Cell{0, 0});  // the origin corner belongs to cell (0,0)
  CHECK(g.world_to_cell(-1.76, 1.49) == Cell{0, 0});
  CHECK(g.world_to_cell(2.99, 3.49) == Cell{9, 4});
  CHECK_FALSE(g.world_to_cell(3.0, 2.0));  // x = origin + width·res is outside
  CHECK_FALSE(g.world_to_cell(-2.01, 2.0));
  CHECK_FALSE(g.world_to_cell(NAN, 2.0));
  CHECK_FALSE(g.world_to_cell(0.0, INFINITY));
  double wx = 0, wy = 0;
  g.cell_to_world({3, 2}, wx, wy);
  CHECK(wx == Approx(-0.25));
  CHECK(wy == Approx(2.25));
  CHECK(g.world_to_cell(wx, wy) == Cell{3, 2});
  CHECK(g.index({3, 2}) == 23);
  CHECK(g.cell_of(23) == Cell{3, 2});
}

TEST_CASE("GridGeometry: cell_at floors off the grid and saturates instead of overflowing") {
  const GridGeometry g{10, 10, 0.1, 0.0, 0.0};
  CHECK(g.cell_at(-0.05, 0.15) == Cell{-1, 1});  // floor, not truncation towards zero
  CHECK(g.cell_at(2.05, -1.0) == Cell{20, -10});
  const Cell far = g.cell_at(1e300, -1e300);
  CHECK(far.x == (1 << 30));
  CHECK(far.y == -(1 << 30));
  CHECK(g.cell_at(NAN, INFINITY) == Cell{-(1 << 30), -(1 << 30)});
}

TEST_CASE("GridGeometry: a costmap is its geometry plus costs") {
  const Costmap a(4, 3, 0.05, 1.0, 2.0, cost::kLethal);
  REQUIRE(a.size() == 12);
  CHECK(a.at({3, 2}) == cost::kLethal);
  const GridGeometry& g = a;
  CHECK(g.same_geometry(GridGeometry{4, 3, 0.05, 1.0, 2.0}));
  CHECK_FALSE(g.same_geometry(GridGeometry{4, 3, 0.05, 1.0, 2.5}));
  CHECK_FALSE(a.same_geometry(Costmap(3, 4, 0.05, 1.0, 2.0)));
}
