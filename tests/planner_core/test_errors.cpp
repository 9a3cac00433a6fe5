#include <catch2/catch.hpp>
#include <cmath>
#include <optional>
#include <random>

#include "alphanav/planner_core/astar.hpp"
#include "alphanav/planner_core/dstar_lite.hpp"

using namespace alphanav::planner_core;

namespace {
Costmap walled() {
  // A wall across x = 5 with no gap: the right side is unreachable.
  Costmap m(10, 6, 0.1);
  for (int y = 0; y < 6; ++y) m.at({5, y}) = cost::kLethal;
  return m;
}
}  // namespace

TEMPLATE_TEST_CASE("every planner reports typed errors", "", AStarPlanner, DStarLite) {
  TestType planner;
  Costmap m = walled();
  CHECK_THROWS_AS(planner.plan(m, {-1, 0}, {1, 1}), StartOutsideMap);
  CHECK_THROWS_AS(planner.plan(m, {0, 0}, {10, 1}), GoalOutsideMap);
  CHECK_THROWS_AS(planner.plan(m, {0, 0}, {5, 1}), GoalOccupied);
  CHECK_THROWS_AS(planner.plan(m, {0, 0}, {8, 1}), NoPath);
  CHECK_THROWS_WITH(planner.plan(m, {0, 0}, {8, 1}), Catch::Contains("(8, 1)"));
  // A start inside an obstacle can be left (as NavFn's clearRobotCell).
  m.at({1, 1}) = cost::kLethal;
  const GridPath p = planner.plan(m, {1, 1}, {3, 3});
  CHECK(p.cells.front() == Cell{1, 1});
  CHECK(p.cells.back() == Cell{3, 3});
  // Deep inside an obstacle (no free neighbour): StartOccupied.
  for (int y = 0; y <= 2; ++y)
    for (int x = 0; x <= 2; ++x) m.at({x, y}) = cost::kLethal;
  CHECK_THROWS_AS(planner.plan(m, {1, 1}, {3, 3}), StartOccupied);
  // An iteration cap stops a long search with Timeout.
  Costmap open(200, 200, 0.05);
  CHECK_THROWS_AS(planner.plan(open, {0, 0}, {199, 199}, {10, 0.0}), Timeout);
  CHECK_THROWS_WITH(planner.plan(open, {0, 0}, {199, 199}, {10, 0.0}), Catch::Contains("after 10 expansions"));
  // So does a deadline (read every 1024 expansions: a wall makes thousands).
  for (int y = 0; y < 199; ++y) open.at({100, y}) = cost::kLethal;
  CHECK_THROWS_WITH(planner.plan(open, {0, 0}, {199, 0}, {0, 1e-9}), Catch::Contains("search exceeded"));
  // The limits were those calls' only: the next plan has none.
  CHECK_NOTHROW(planner.plan(open, {0, 0}, {199, 0}));
}

TEST_CASE("no corner cutting: a diagonal needs both side cells free") {
  Costmap m(3, 3, 0.1);
  m.at({1, 0}) = cost::kLethal;  // blocks the corner between (0,0) and (1,1)
  AStarPlanner astar;
  const GridPath p = astar.plan(m, {0, 0}, {1, 1});
  CHECK(p.cells.size() == 3);  // up, then right
  CHECK(p.cost == Approx(100.0));
  m.at({0, 1}) = cost::kLethal;  // both sides blocked: (0,0) is sealed off
  CHECK_THROWS_AS(astar.plan(m, {0, 0}, {1, 1}), NoPath);
}

TEST_CASE("unknown space is cost 253 when allowed, else blocked") {
  Costmap m(5, 1, 0.1, 0, 0, cost::kUnknown);
  m.at({0, 0}) = 0;
  m.at({4, 0}) = 0;
  AStarPlanner allow;
  CHECK(allow.plan(m, {0, 0}, {4, 0}).cost == Approx(3 * (50 + 0.8 * 253) + 50));
  CostModel strict;
  strict.allow_unknown = false;
  AStarPlanner deny(strict);
  CHECK_THROWS_AS(deny.plan(m, {0, 0}, {4, 0}), NoPath);
}

TEST_CASE("a blocked goal resolves to the nearest free cell within the tolerance") {
  Costmap m(10, 10, 0.1);
  for (int y = 3; y <= 5; ++y)
    for (int x = 3; x <= 5; ++x) m.at({x, y}) = cost::kLethal;
  CHECK(resolve_goal(m, {}, {4, 4}, 2.0) == Cell{4, 2});  // first at distance 2 (scan order)
  CHECK_THROWS_AS(resolve_goal(m, {}, {4, 4}, 1.5), GoalOccupied);
  CHECK(resolve_goal(m, {}, {1, 1}, 0.0) == Cell{1, 1});
}

// Hardening: a GetPlan with its goal in a wall and a tolerance of 5000 m used to
// scan a (2r+1)² square around it (10^11 cells at 5 cm) and stall the server.
TEST_CASE("the goal tolerance scan is bounded by the map, whatever the tolerance") {
  Costmap m(200, 150, 0.05);
  for (auto& c : m.cells) c = cost::kLethal;
  m.at({199, 149}) = cost::kFree;  // the only free cell, in the far corner
  for (const double tolerance : {1e3, 1e9, 1e15, 1e300}) {
    CAPTURE(tolerance);
    CHECK(resolve_goal(m, {}, {0, 0}, tolerance) == Cell{199, 149});
  }
  m.at({199, 149}) = cost::kLethal;
  CHECK_THROWS_AS(resolve_goal(m, {}, {0, 0}, 1e12), GoalOccupied);
  CHECK_THROWS_AS(resolve_goal(m, {}, {100, 75}, 1e12), GoalOccupied);
  CHECK_THROWS_AS(resolve_goal(m, {}, {0, 0}, std::nan("")), std::invalid_argument);
}

TEST_CASE("the goal tolerance scan finds what a scan of the whole square finds") {
  std::mt19937 rng(11);
  for (int round = 0; round < 200; ++round) {
    Costmap m(23, 17, 0.1);
    for (auto& c : m.cells) c = rng() % 3 == 0 ? cost::kFree : cost::kLethal;
    const Cell goal{static_cast<int>(rng() % 23), static_cast<int>(rng() % 17)};
    const double tolerance = 0.5 * static_cast<double>(rng() % 40);
    // The reference: every cell, nearest first, ties to the first in row-major order.
    std::optional<Cell> want;
    double best = INFINITY;
    if (m.at(goal) != cost::kLethal) want = goal;
    for (int y = 0; y < m.height && !want.has_value(); ++y)
      for (int x = 0; x < m.width; ++x) {
        const double d = std::hypot(x - goal.x, y - goal.y);
        if (m.at({x, y}) != cost::kLethal && d <= tolerance && d < best) best = d;
      }
    for (int y = 0; y < m.height && !want.has_value() && best < INFINITY; ++y)
      for (int x = 0; x < m.width && !want.has_value(); ++x)
        if (m.at({x, y}) != cost::kLethal && std::hypot(x - goal.x, y - goal.y) == best) want = Cell{x, y};
    CAPTURE(round, goal.x, goal.y, tolerance);
    if (want) {
      CHECK(resolve_goal(m, {}, goal, tolerance) == *want);
    } else {
      CHECK_THROWS_AS(resolve_goal(m, {}, goal, tolerance), GoalOccupied);
    }
  }
}

TEST_CASE("a cancel check that says stop ends the goal scan and every search") {
  bool stop = true;
  int asked = 0;
  const CancelCheck cancel = [&] {
    ++asked;
    return stop;
  };
  SearchLimits limits;
  limits.cancel = &cancel;
  Costmap walls(300, 300, 0.05);
  for (auto& c : walls.cells) c = cost::kLethal;
  CHECK_THROWS_AS(resolve_goal(walls, {}, {150, 150}, 1e9, limits), Cancelled);
  // A wall closes the goal off: each search expands a whole side (thousands of
  // cells, past the first clock check at 1024) before it could say NoPath.
  Costmap split(300, 300, 0.05);
  for (int y = 0; y < 300; ++y) split.at({150, y}) = cost::kLethal;
  AStarPlanner astar;
  DStarLite dstar;
  CHECK_THROWS_AS(astar.plan(split, {0, 0}, {299, 299}, limits), Cancelled);
  CHECK_THROWS_WITH(dstar.plan(split, {0, 0}, {299, 299}, limits), Catch::Contains("cancelled"));
  stop = false;
  asked = 0;
  CHECK_THROWS_AS(astar.plan(split, {0, 0}, {299, 299}, limits), NoPath);
  CHECK(asked > 1);  // at the start and again once per 1024 of the side's 45 000 expansions
  CHECK_THROWS_AS(dstar.plan(split, {0, 0}, {299, 299}, limits), NoPath);
}
