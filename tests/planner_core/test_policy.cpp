// The replanning policy's decisions (the paper's Algorithm 1).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "alphanav/planner_core/astar.hpp"
#include "alphanav/planner_core/replanning_policy.hpp"

using namespace alphanav::planner_core;

namespace {
Costmap open_map() {
  return Costmap(60, 40, 0.05);
}

double optimum(const Costmap& m, Cell s, Cell g) {
  return cost_to_goal(m, {}, g)[m.index(s)];
}

PolicyConfig config(Algorithm a, int threshold = 0) {
  PolicyConfig c;
  c.algorithm = a;
  c.diff_threshold = threshold;
  c.path_deviation_tolerance = 0.2;  // 4 cells
  return c;
}
}  // namespace

TEMPLATE_TEST_CASE_SIG("policy decisions for each algorithm", "", ((Algorithm A), A), Algorithm::kDStarLite,
                       Algorithm::kAStar, Algorithm::kDijkstra) {
  ReplanningPolicy policy(config(A));
  Costmap m = open_map();
  const Cell goal{55, 30};
  auto r = policy.request(m, {2, 2}, goal);
  CHECK(r.stats.reason == Reason::kInitial);
  CHECK(r.path.cost == Approx(optimum(m, {2, 2}, goal)));
  CHECK(r.stats.expanded > 0);

  // Nothing changed, robot on the path: the rest of the previous path.
  const Cell along = r.path.cells[10];
  auto reuse = policy.request(m, along, goal);
  CHECK(reuse.stats.reason == Reason::kReuse);
  CHECK(reuse.stats.expanded == 0);
  CHECK(reuse.path.cells.front() == along);
  CHECK(reuse.path.cells.back() == goal);
  CHECK(reuse.path.cost == Approx(optimum(m, along, goal)));

  // Cells changed: repair (D* Lite) or plan again (A*, Dijkstra) on the new costs.
  for (int y = 0; y < 35; ++y) m.at({30, y}) = cost::kLethal;
  auto replan = policy.request(m, along, goal);
  CHECK(replan.stats.reason == Reason::kReplan);
  CHECK(replan.stats.changed_cells == 35);
  CHECK(replan.path.cost == Approx(optimum(m, along, goal)).epsilon(1e-9));
  CHECK(path_cost(m, {}, replan.path.cells) == Approx(replan.path.cost).epsilon(1e-9));

  // Robot far off the path: plan from where it is.
  auto dev = policy.request(m, {5, 38}, goal);
  CHECK(dev.stats.reason == Reason::kDeviation);
  CHECK(dev.path.cells.front() == Cell{5, 38});
  CHECK(dev.path.cost == Approx(optimum(m, {5, 38}, goal)).epsilon(1e-9));

  // Goal changed: from scratch.
  auto moved_goal = policy.request(m, {5, 38}, {50, 5});
  CHECK(moved_goal.stats.reason == Reason::kInitial);
  CHECK(moved_goal.path.cost == Approx(optimum(m, {5, 38}, {50, 5})).epsilon(1e-9));

  // Map geometry changed: from scratch.
  Costmap bigger(70, 40, 0.05);
  auto resized = policy.request(bigger, {5, 38}, {50, 5});
  CHECK(resized.stats.reason == Reason::kInitial);
}

TEST_CASE("the diff threshold ignores noise but catches drift against the used costs") {
  ReplanningPolicy policy(config(Algorithm::kDStarLite, 10));
  Costmap m = open_map();
  const Cell goal{55, 30};
  REQUIRE(policy.request(m, {2, 2}, goal).stats.reason == Reason::kInitial);
  // +6 everywhere in a block: below the threshold, so no change.
  for (int y = 10; y < 20; ++y)
    for (int x = 10; x < 40; ++x) m.at({x, y}) = 6;
  auto r = policy.request(m, {2, 2}, goal);
  CHECK(r.stats.reason == Reason::kReuse);
  CHECK(r.stats.changed_cells == 0);
  // Another +6 (12 in all against what the planner used): now it shows.
  for (int y = 10; y < 20; ++y)
    for (int x = 10; x < 40; ++x) m.at({x, y}) = 12;
  r = policy.request(m, {2, 2}, goal);
  CHECK(r.stats.reason == Reason::kReplan);
  CHECK(r.stats.changed_cells == 300);
  CHECK(policy.used().at({15, 15}) == 12);
  CHECK(r.path.cost == Approx(optimum(m, {2, 2}, goal)).epsilon(1e-9));
}

TEST_CASE("policy 'always' plans from scratch on every request") {
  PolicyConfig c = config(Algorithm::kAStar);
  c.always_plan = true;
  ReplanningPolicy policy(c);
  const Costmap m = open_map();
  for (int i = 0; i < 3; ++i) {
    auto r = policy.request(m, {2, 2}, {55, 30});
    CHECK(r.stats.reason == Reason::kInitial);
    CHECK(r.stats.expanded > 0);
  }
}

TEST_CASE("errors come back typed in the stats, and the next request starts over") {
  ReplanningPolicy policy(config(Algorithm::kDStarLite));
  Costmap m = open_map();
  auto r = policy.request(m, {2, 2}, {70, 3});
  CHECK(r.stats.reason == Reason::kError);
  CHECK(r.stats.error == ErrorCode::kGoalOutsideMap);
  CHECK(r.path.cells.empty());
  r = policy.request(m, {-3, 2}, {5, 3});
  CHECK(r.stats.error == ErrorCode::kStartOutsideMap);
  m.at({20, 20}) = cost::kLethal;
  r = policy.request(m, {2, 2}, {20, 20});
  CHECK(r.stats.error == ErrorCode::kGoalOccupied);
  r = policy.request(m, {2, 2}, {20, 20}, 0.06);  // tolerance [m]: one cell away is free
  CHECK(r.stats.reason == Reason::kInitial);
  CHECK(r.path.cells.back() != Cell{20, 20});
  for (int y = 0; y < 40; ++y) m.at({30, y}) = cost::kLethal;
  r = policy.request(m, {2, 2}, {50, 20});
  CHECK(r.stats.error == ErrorCode::kNoPath);
  CHECK_THAT(r.stats.error_message, Catch::Contains("no path"));
  for (int y = 0; y < 40; ++y) m.at({30, y}) = 0;
  r = policy.request(m, {2, 2}, {50, 20});
  CHECK(r.stats.reason == Reason::kInitial);
}

TEST_CASE("reuse follows the path forward and does not short-cut a U-turn") {
  // A U-shaped corridor: the path goes up the left leg and down the right.
  Costmap m(21, 30, 0.05, 0, 0, cost::kLethal);
  for (int y = 1; y < 29; ++y) {
    for (int x = 1; x < 4; ++x) m.at({x, y}) = 0;
    for (int x = 6; x < 9; ++x) m.at({x, y}) = 0;
  }
  for (int y = 26; y < 29; ++y)
    for (int x = 1; x < 9; ++x) m.at({x, y}) = 0;
  PolicyConfig c = config(Algorithm::kDStarLite);
  c.path_deviation_tolerance = 0.15;  // 3 cells: the legs are 3-5 cells apart
  ReplanningPolicy policy(c);
  const Cell goal{7, 1};
  auto r = policy.request(m, {2, 1}, goal);
  REQUIRE(r.stats.reason == Reason::kInitial);
  auto again = policy.request(m, {2, 3}, goal);
  CHECK(again.stats.reason == Reason::kReuse);
  CHECK(again.path.cost == Approx(optimum(m, {2, 3}, goal)).epsilon(1e-9));
}

// The catch-up takes the sub-threshold changes within catch_up_radius of a
// real one (its fringe), or, with a negative radius, all of them; off, none.
TEST_CASE("a real change also feeds the sub-threshold changes in its fringe, or all, or none") {
  struct Mode {
    bool catch_up;
    double radius;  // [m]
    std::size_t fed;
    int far_noise, near_noise;  // used costs after
  };
  for (const Mode mode : {Mode{true, 0.7, 2, 0, 8}, Mode{true, -1.0, 32, 8, 8}, Mode{false, 0.7, 1, 0, 0}}) {
    PolicyConfig c = config(Algorithm::kDStarLite, 10);
    c.catch_up_below_threshold = mode.catch_up;
    c.catch_up_radius = mode.radius;
    INFO("catch-up " << mode.catch_up << " radius " << mode.radius);
    ReplanningPolicy policy(c);
    Costmap m = open_map();  // 0.05 m cells: the radius 0.7 m is 14 cells
    const Cell goal{55, 30};
    REQUIRE(policy.request(m, {2, 2}, goal).stats.reason == Reason::kInitial);
    for (int x = 10; x < 40; ++x) m.at({x, 5}) = 8;  // noise: below the threshold, 15 rows off
    m.at({33, 33}) = 8;                              // and 13 cells off, diagonally: in the fringe
    m.at({20, 20}) = cost::kLethal;                  // a real change
    auto r = policy.request(m, {2, 2}, goal);
    CHECK(r.stats.reason == Reason::kReplan);
    CHECK(r.stats.changed_cells == 1);
    CHECK(r.stats.fed_cells == mode.fed);
    CHECK(policy.used().at({15, 5}) == mode.far_noise);
    CHECK(policy.used().at({33, 33}) == mode.near_noise);
    CHECK(policy.used().at({20, 20}) == cost::kLethal);
    CHECK(path_cost(policy.used(), {}, r.path.cells) == Approx(r.path.cost).epsilon(1e-9));
  }
}

TEST_CASE("a D* Lite repair over its budget falls back to a new plan, still optimal") {
  PolicyConfig c = config(Algorithm::kDStarLite);
  c.repair_budget = 0.01;  // any real repair is over budget
  ReplanningPolicy policy(c);
  Costmap m(200, 150, 0.05);
  const Cell goal{190, 140};
  REQUIRE(policy.request(m, {2, 2}, goal).stats.reason == Reason::kInitial);
  for (int y = 0; y < 140; ++y) m.at({100, y}) = cost::kLethal;
  auto r = policy.request(m, {2, 2}, goal);
  CHECK(r.stats.reason == Reason::kReplan);
  CHECK(r.stats.fallback);
  CHECK(r.path.cost == Approx(optimum(m, {2, 2}, goal)).epsilon(1e-9));
  // Within budget (the default) the same change is repaired in place.
  ReplanningPolicy normal(config(Algorithm::kDStarLite));
  Costmap m2(200, 150, 0.05);
  REQUIRE(normal.request(m2, {2, 2}, goal).stats.reason == Reason::kInitial);
  m2.at({150, 120}) = cost::kLethal;
  auto r2 = normal.request(m2, {2, 2}, goal);
  CHECK_FALSE(r2.stats.fallback);
  CHECK(r2.path.cost == Approx(optimum(m2, {2, 2}, goal)).epsilon(1e-9));
}

TEST_CASE("the guided search has its own budget: over it a new plan, without one it finishes") {
  const Cell goal{190, 140};
  for (const double budget : {0.01, 0.0}) {
    PolicyConfig c = config(Algorithm::kDStarLite);
    c.repair_budget = 0.0;  // the guided one alone decides
    c.guided_budget = budget;
    ReplanningPolicy policy(c);
    Costmap m(200, 150, 0.05);
    REQUIRE(policy.request(m, {2, 2}, goal).stats.reason == Reason::kInitial);
    for (int y = 0; y < 140; ++y) m.at({100, y}) = cost::kLethal;  // costs only rise
    const auto r = policy.request(m, {2, 2}, goal);
    INFO("guided_budget " << budget);
    CHECK(r.stats.reason == Reason::kReplan);
    CHECK(r.stats.fallback == (budget > 0));
    CHECK(r.stats.guided == (budget == 0));
    CHECK(r.path.cost == Approx(optimum(m, {2, 2}, goal)).epsilon(1e-9));
  }
}

// The diff skips equal pages and blocks below the threshold wholesale, and the
// catch-up revisits only blocks that differ; it must still find exactly the
// cells a plain cell-by-cell comparison finds, at any map size (partial pages
// and blocks) and threshold.
TEST_CASE("the costmap diff counts exactly the cells past the threshold") {
  std::mt19937 rng(11);
  for (const auto& [w, h] : {std::pair{37, 41}, std::pair{300, 211}, std::pair{64, 64}}) {
    for (const int thr : {0, 5, 40}) {
      for (const bool catch_up : {false, true}) {
        PolicyConfig c = config(Algorithm::kAStar, thr);
        c.catch_up_below_threshold = catch_up;
        c.catch_up_radius = -1.0;  // the whole map: every differing cell
        ReplanningPolicy policy(c);
        Costmap m(w, h, 0.05);
        std::uniform_int_distribution<int> cost(0, 200), pick(0, 99), delta(-60, 60);
        for (auto& v : m.cells) v = static_cast<std::uint8_t>(cost(rng));
        const Cell start{0, 0}, goal{w - 1, h - 1};
        m.at(start) = m.at(goal) = 0;
        REQUIRE(policy.request(m, start, goal).stats.reason == Reason::kInitial);
        Costmap next = m;
        std::size_t expected = 0, differing = 0;
        for (std::size_t i = 0; i < next.size(); ++i) {
          if (pick(rng) >= 7 || static_cast<int>(i) == static_cast<int>(next.index(goal))) continue;
          const int v = std::clamp(int{next.cells[i]} + delta(rng), 0, 200);
          next.cells[i] = static_cast<std::uint8_t>(v);
          expected += std::abs(v - int{m.cells[i]}) > thr;
          differing += v != int{m.cells[i]};
        }
        INFO(w << "x" << h << " threshold " << thr << " catch-up " << catch_up);
        REQUIRE(expected > 0);
        const auto r = policy.request(next, start, goal);
        CHECK(r.stats.changed_cells == expected);
        CHECK(r.stats.fed_cells == (catch_up ? differing : expected));
        if (catch_up) CHECK(policy.used().cells == next.cells);
      }
    }
  }
}

// The fringe's catch-up, against a cell-by-cell reading of its rule: every
// sub-threshold change within the radius (a square of cells) of one past the
// threshold is fed, nothing that does not differ is, and the used costs stay
// within the threshold of the snapshot everywhere.
TEST_CASE("the fringe's catch-up feeds every sub-threshold change near a real one") {
  std::mt19937 rng(12);
  for (const auto& [w, h] : {std::pair{37, 41}, std::pair{300, 211}, std::pair{1000, 9}}) {
    for (const double radius : {0.0, 0.15, 0.7}) {
      const int thr = 5, r_cells = static_cast<int>(std::ceil(radius / 0.05));
      PolicyConfig c = config(Algorithm::kAStar, thr);
      c.catch_up_radius = radius;
      ReplanningPolicy policy(c);
      Costmap m(w, h, 0.05);
      const Cell start{0, 0}, goal{w - 1, h - 1};
      REQUIRE(policy.request(m, start, goal).stats.reason == Reason::kInitial);
      Costmap next = m;
      std::uniform_int_distribution<int> pick(0, 999), small(1, thr), xd(0, w - 1), yd(0, h - 1);
      for (std::size_t i = 0; i < next.size(); ++i)
        if (pick(rng) < 20) next.cells[i] = static_cast<std::uint8_t>(small(rng));  // noise
      std::vector<Cell> real;
      for (int k = 0; k < 3; ++k) {
        const Cell cell{xd(rng), yd(rng)};
        if (cell == start || cell == goal) continue;
        next.at(cell) = 100;
        real.push_back(cell);
      }
      REQUIRE_FALSE(real.empty());
      INFO(w << "x" << h << " radius " << radius);
      const auto result = policy.request(next, start, goal);
      CHECK(result.stats.changed_cells == real.size());
      std::size_t missed = 0, wrong = 0, off = 0;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const int used = policy.used().at({x, y}), now = next.at({x, y}), before = m.at({x, y});
          const bool near = std::any_of(real.begin(), real.end(), [&](const Cell& r) {
            return std::abs(r.x - x) <= r_cells && std::abs(r.y - y) <= r_cells;
          });
          if (near && used != now) ++missed;
          if (used != before && used != now) ++wrong;
          if (std::abs(used - now) > thr) ++off;
        }
      CHECK(missed == 0);
      CHECK(wrong == 0);
      CHECK(off == 0);
    }
  }
}
