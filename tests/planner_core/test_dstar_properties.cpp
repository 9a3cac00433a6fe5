// Randomised: after random cost changes and robot moves, D* Lite's repaired
// path costs exactly what a from-scratch Dijkstra says, and is a legal path.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <random>
#include <string>

#include "alphanav/costmap_2d/inflation.hpp"
#include "alphanav/planner_core/astar.hpp"
#include "alphanav/planner_core/dstar_lite.hpp"

using namespace alphanav::planner_core;
using namespace alphanav::costmap_2d;

namespace {

Costmap random_map(std::mt19937& rng, int w, int h) {
  Costmap m(w, h, 0.05);
  std::uniform_int_distribution<int> kind(0, 99), cost(1, 252);
  for (auto& c : m.cells) {
    const int k = kind(rng);
    c = static_cast<std::uint8_t>(k < 18   ? cost::kLethal
                                  : k < 21 ? cost::kInscribed
                                  : k < 24 ? cost::kUnknown
                                  : k < 55 ? cost(rng)
                                           : 0);
  }
  return m;
}

Cell random_free(std::mt19937& rng, const Costmap& m, const CostModel& model) {
  const auto w = model.weights();
  std::uniform_int_distribution<int> xd(0, m.width - 1), yd(0, m.height - 1);
  for (;;) {
    const Cell c{xd(rng), yd(rng)};
    if (w[m.at(c)] != INFINITY) return c;
  }
}

void check_against_dijkstra(const Costmap& m, const CostModel& model, Cell start, Cell goal, DStarLite& d,
                            const std::function<GridPath()>& run) {
  const auto ref = cost_to_goal(m, model, goal);
  const double expected = ref[m.index(start)];
  if (expected == INFINITY) {
    CHECK_THROWS_AS(run(), NoPath);
    return;
  }
  const GridPath p = run();
  CHECK(p.cost == Approx(expected).epsilon(1e-9));
  CHECK(path_cost(m, model, p.cells) == Approx(p.cost).epsilon(1e-9));
  CHECK(p.cells.front() == start);
  CHECK(p.cells.back() == goal);
  CHECK(d.costs().cells == m.cells);
}

// Raises column x of m, over its whole height, to `cost`: the changes.
std::vector<CellChange> raise_column(Costmap& m, int x, std::uint8_t cost) {
  std::vector<CellChange> changes;
  for (int y = 0; y < m.height; ++y) {
    m.at({x, y}) = cost;
    changes.push_back({static_cast<std::uint32_t>(m.index({x, y})), cost});
  }
  return changes;
}

// p answers a guided repair that had to reroute (dearer than `before`), exactly on m.
void check_guided_reroute(const Costmap& m, const CostModel& model, Cell start, Cell goal, const DStarLite& d,
                          const GridPath& p, double before) {
  CHECK(d.last_repair_guided());
  CHECK(p.cost > before);
  CHECK(p.cost == Approx(cost_to_goal(m, model, goal)[m.index(start)]).epsilon(1e-12));
  CHECK(path_cost(m, model, p.cells) == Approx(p.cost).epsilon(1e-12));
}

}  // namespace

// ALPHANAV_PROPERTY_SEEDS runs more seeds (and larger maps) than ctest's 60.
TEST_CASE("D* Lite repairs equal from-scratch Dijkstra over random changes and moves") {
  const char* env = std::getenv("ALPHANAV_PROPERTY_SEEDS");
  const std::uint32_t seeds = env ? static_cast<std::uint32_t>(std::stoul(env)) : 60;
  const bool guided = GENERATE(true, false);
  INFO("guided repair " << guided);
  for (std::uint32_t seed = 1; seed <= seeds; ++seed) {
    std::mt19937 rng(seed);
    CostModel model;
    model.allow_unknown = seed % 3 != 0;
    const int w = 20 + static_cast<int>(seed % 4) * 10 + static_cast<int>(seed / 60) * 20;
    const int h = 15 + static_cast<int>(seed % 5) * 7 + static_cast<int>(seed / 60) * 15;
    Costmap m = random_map(rng, w, h);
    Cell goal = random_free(rng, m, model);
    Cell start = random_free(rng, m, model);
    DStarLite d(model);
    d.set_guided_repair(guided);
    INFO("seed " << seed);
    bool planned = true;
    check_against_dijkstra(m, model, start, goal, d, [&] { return d.plan(m, start, goal); });
    std::uniform_int_distribution<int> xd(0, w - 1), yd(0, h - 1), nchg(1, 40), cd(0, 255), step(-2, 2);
    for (int round = 0; round < 15 && planned; ++round) {
      std::vector<CellChange> changes;
      const int n = nchg(rng);
      for (int k = 0; k < n; ++k) {
        const Cell c{xd(rng), yd(rng)};
        if (c == goal) continue;
        const auto v = static_cast<std::uint8_t>(cd(rng) < 128 ? cost::kLethal : cd(rng));
        m.at(c) = v;
        changes.push_back({static_cast<std::uint32_t>(m.index(c)), v});
      }
      // The robot moves a little (possibly into an obstacle: it may leave it).
      const Cell moved{std::clamp(start.x + step(rng), 0, w - 1), std::clamp(start.y + step(rng), 0, h - 1)};
      start = moved;
      check_against_dijkstra(m, model, start, goal, d, [&] { return d.update(changes, start); });
      if (round % 5 == 4) {  // sometimes a clear-up: obstacles vanish
        std::vector<CellChange> clear;
        for (std::size_t i = 0; i < m.size(); i += 7)
          if (m.cells[i] == cost::kLethal) {
            m.cells[i] = 0;
            clear.push_back({static_cast<std::uint32_t>(i), 0});
          }
        check_against_dijkstra(m, model, start, goal, d, [&] { return d.update(clear, start); });
      }
    }
  }
}

TEST_CASE("A* and Dijkstra equal the reference on random maps") {
  for (std::uint32_t seed = 100; seed < 140; ++seed) {
    std::mt19937 rng(seed);
    CostModel model;
    model.allow_unknown = seed % 2 == 0;
    const Costmap m = random_map(rng, 40, 30);
    const Cell goal = random_free(rng, m, model), start = random_free(rng, m, model);
    const double expected = cost_to_goal(m, model, goal)[m.index(start)];
    AStarPlanner astar(model), dijkstra(model, false);
    INFO("seed " << seed);
    if (expected == INFINITY) {
      CHECK_THROWS_AS(astar.plan(m, start, goal), NoPath);
      CHECK_THROWS_AS(dijkstra.plan(m, start, goal), NoPath);
      continue;
    }
    const GridPath a = astar.plan(m, start, goal);
    const GridPath k = dijkstra.plan(m, start, goal);
    CHECK(a.cost == Approx(expected).epsilon(1e-9));
    CHECK(k.cost == Approx(expected).epsilon(1e-9));
    CHECK(path_cost(m, model, a.cells) == Approx(a.cost).epsilon(1e-9));
  }
}

// Exact costs make equal-cost paths bit-equal, so the search never re-settles
// a vertex over rounding noise, and eager raises keep a repair from raising
// and re-lowering the same vertex round after round. On an inflated map (cost
// gradients near obstacles, ties in the open) every settled vertex holds a
// finite potential, so a plan that settles each once expands exactly as many
// vertices as hold one; a repair settles no more than hold one afterwards.
TEST_CASE("D* Lite settles each vertex once on an inflated map, and repairs without re-settling") {
  std::mt19937 rng(7);
  Costmap obstacles(240, 200, 0.05), m(240, 200, 0.05);
  std::uniform_int_distribution<int> xd(0, 229), yd(0, 189), sd(1, 8);
  for (int k = 0; k < 40; ++k) {
    const int x0 = xd(rng), y0 = yd(rng), s = sd(rng);
    for (int y = y0; y < y0 + s; ++y)
      for (int x = x0; x < x0 + s; ++x) obstacles.at({x, y}) = cost::kLethal;
  }
  Inflator inflator({0.1, 0.6, 3.0}, 0.05);
  inflator.inflate(obstacles, m);
  const CostModel model;
  auto settled = [&](const DStarLite& d) {
    std::size_t n = 0;
    for (int y = 0; y < m.height; ++y)
      for (int x = 0; x < m.width; ++x) n += d.potential({x, y}) != INFINITY;
    return n;
  };
  Cell start = random_free(rng, m, model), goal = random_free(rng, m, model);
  DStarLite d(model);
  d.set_guided_repair(false);  // this is about D* Lite's own repair
  const GridPath first = d.plan(m, start, goal);
  REQUIRE(first.cost == Approx(cost_to_goal(m, model, goal)[m.index(start)]).epsilon(1e-12));
  CHECK(d.stats().expanded == settled(d));

  // A box dropped on the middle of the path, the robot a few cells along.
  const Cell mid = first.cells[first.cells.size() / 2];
  for (int y = mid.y - 4; y <= mid.y + 4; ++y)
    for (int x = mid.x - 4; x <= mid.x + 4; ++x)
      if (obstacles.contains({x, y}) && Cell{x, y} != goal) obstacles.at({x, y}) = cost::kLethal;
  Costmap after = m;
  inflator.inflate(obstacles, after);
  std::vector<CellChange> changes;
  for (std::size_t i = 0; i < m.size(); ++i)
    if (after.cells[i] != m.cells[i]) changes.push_back({static_cast<std::uint32_t>(i), after.cells[i]});
  m = after;
  start = first.cells[std::min<std::size_t>(5, first.cells.size() - 1)];
  const double expected = cost_to_goal(m, model, goal)[m.index(start)];
  if (expected == INFINITY) {
    CHECK_THROWS_AS(d.update(changes, start), NoPath);
    return;
  }
  const GridPath repaired = d.update(changes, start);
  CHECK(repaired.cost == Approx(expected).epsilon(1e-12));
  CHECK(d.stats().expanded <= settled(d));
}

// Raised costs leave the field a lower bound: the guided search answers them
// without touching it. A lowered cost goes to the field (D* Lite's own
// repair), the raised ones stay deferred, and the guided search answers on top.
TEST_CASE("D* Lite's guided repair equals from-scratch Dijkstra, the field taking only the lowered costs") {
  const char* env = std::getenv("ALPHANAV_PROPERTY_SEEDS");
  const std::uint32_t seeds = env ? static_cast<std::uint32_t>(std::stoul(env)) : 60;
  const double margin = GENERATE(0.0, 0.1);
  INFO("field margin " << margin);
  for (std::uint32_t seed = 1; seed <= seeds; ++seed) {
    std::mt19937 rng(1000 + seed);
    CostModel model;
    model.allow_unknown = seed % 3 != 0;
    const int w = 25 + static_cast<int>(seed % 4) * 10, h = 20 + static_cast<int>(seed % 5) * 6;
    Costmap m = random_map(rng, w, h);
    // Fewer walls than random_map's, so raised costs reroute rather than cut off.
    for (auto& c : m.cells)
      if (c == cost::kLethal && rng() % 2 == 0) c = 0;
    const Cell goal = random_free(rng, m, model);
    Cell start = random_free(rng, m, model);
    DStarLite d(model);
    d.set_field_margin(margin);
    INFO("seed " << seed);
    check_against_dijkstra(m, model, start, goal, d, [&] { return d.plan(m, start, goal); });
    std::uniform_int_distribution<int> xd(0, w - 1), yd(0, h - 1), nchg(1, 25), cd(0, 255), step(-1, 1);
    for (int round = 0; round < 12; ++round) {
      const bool lower = round % 4 == 3;
      std::vector<CellChange> changes;
      const int n = nchg(rng);
      for (int k = 0; k < n; ++k) {
        const Cell c{xd(rng), yd(rng)};
        if (c == goal) continue;
        const int old = m.at(c);
        const int v = lower ? (k == 0 ? 0 : cd(rng)) : std::max(old, cd(rng) < 40 ? int{cost::kLethal} : cd(rng));
        m.at(c) = static_cast<std::uint8_t>(v);
        changes.push_back({static_cast<std::uint32_t>(m.index(c)), static_cast<std::uint8_t>(v)});
      }
      const auto w_of = model.weights();
      const bool raises_only = std::all_of(changes.begin(), changes.end(), [&](const CellChange& ch) {
        return w_of[ch.cost] >= w_of[d.field_costs().cells[ch.index]];
      });
      start = {std::clamp(start.x + step(rng), 0, w - 1), std::clamp(start.y + step(rng), 0, h - 1)};
      INFO("round " << round << (raises_only ? " (raises only)" : " (some lowered)"));
      check_against_dijkstra(m, model, start, goal, d, [&] { return d.update(changes, start); });
      CHECK(d.last_repair_guided());
      // The field's costs are a lower bound on the current ones, and equal
      // them wherever a cost fell below what the field had.
      std::size_t above = 0, lowered_missed = 0;
      for (std::size_t i = 0; i < m.size(); ++i) {
        above += w_of[d.field_costs().cells[i]] > w_of[m.cells[i]] ? 1 : 0;
      }
      if (!raises_only)
        for (const CellChange& ch : changes)
          lowered_missed += d.field_costs().cells[ch.index] != m.cells[ch.index] &&
                                    w_of[m.cells[ch.index]] < w_of[d.field_costs().cells[ch.index]]
                                ? 1
                                : 0;
      CHECK(above == 0);
      CHECK(lowered_missed == 0);
    }
  }
}

TEST_CASE("D* Lite's guided repair answers a change off the path without an expansion") {
  Costmap m(60, 40, 0.05);
  for (int y = 0; y < 30; ++y) m.at({30, y}) = cost::kLethal;  // a wall with a gap at the top
  const CostModel model;
  DStarLite d(model);
  const Cell start{5, 5}, goal{55, 5};
  const GridPath first = d.plan(m, start, goal);
  // An obstacle far below the route over the wall, and the robot a step along.
  std::vector<CellChange> changes;
  for (int x = 10; x < 20; ++x) {
    m.at({x, 1}) = cost::kLethal;
    changes.push_back({static_cast<std::uint32_t>(m.index({x, 1})), cost::kLethal});
  }
  const Cell moved = first.cells[3];
  const GridPath p = d.update(changes, moved);
  CHECK(d.last_repair_guided());
  CHECK(d.stats().expanded == 0);
  CHECK(p.cost == Approx(cost_to_goal(m, model, goal)[m.index(moved)]).epsilon(1e-12));
  CHECK(p.cells.front() == moved);
  // Now onto the route itself: the guided search reroutes, still exact.
  changes.clear();
  const Cell on = first.cells[first.cells.size() / 2];
  for (int dx = -1; dx <= 1; ++dx) {
    m.at({on.x + dx, on.y}) = cost::kLethal;
    changes.push_back({static_cast<std::uint32_t>(m.index({on.x + dx, on.y})), cost::kLethal});
  }
  const GridPath q = d.update(changes, moved);
  CHECK(d.last_repair_guided());
  CHECK(d.stats().expanded > 0);
  CHECK(q.cost == Approx(cost_to_goal(m, model, goal)[m.index(moved)]).epsilon(1e-12));
  CHECK(path_cost(m, model, q.cells) == Approx(q.cost).epsilon(1e-12));
}

TEST_CASE("D* Lite's guided repair checks a kept path built late against the changes deferred before") {
  Costmap m(60, 40, 0.05);
  for (int y = 0; y < 30; ++y) m.at({30, y}) = cost::kLethal;  // a wall with a gap at the top
  const CostModel model;
  DStarLite d(model);
  // Planned with the guided repair off: no path kept, none of its cells flagged.
  d.set_guided_repair(false);
  const Cell start{5, 5}, goal{55, 5};
  const GridPath first = d.plan(m, start, goal);
  d.set_guided_repair(true);
  // A band across the whole map gets dearer: deferred, and answered by the
  // guided search, which keeps the path only now, with the band already on it.
  const GridPath p = d.update(raise_column(m, 45, 200), start);
  check_guided_reroute(m, model, start, goal, d, p, first.cost);
}

TEST_CASE("D* Lite's guided repair sees changes to its kept path that came with a refused request") {
  Costmap m(60, 40, 0.05);
  const CostModel model;
  DStarLite d(model);
  const Cell start{5, 20}, goal{55, 20};
  const GridPath first = d.plan(m, start, goal);
  const auto goal_index = static_cast<std::uint32_t>(m.index(goal));
  // A band across the map gets dearer, and the goal is blocked with it: refused.
  std::vector<CellChange> changes = raise_column(m, 30, 200);
  changes.push_back({goal_index, cost::kLethal});
  CHECK_THROWS_AS(d.update(changes, start), GoalOccupied);
  // The goal clears (back to what the field has): a guided search, which must
  // know the band is on the path it keeps.
  const GridPath p = d.update({{goal_index, 0}}, start);
  check_guided_reroute(m, model, start, goal, d, p, first.cost);
}

TEST_CASE("D* Lite keeps every change through a GoalOccupied, and repeats of a cell, for its field") {
  Costmap m(30, 20, 0.05);
  m.at({20, 3}) = 200;
  const CostModel model;
  DStarLite d(model);
  const Cell start{2, 10}, goal{27, 10};
  d.plan(m, start, goal);
  const auto at = [&](Cell c) { return static_cast<std::uint32_t>(m.index(c)); };
  // A cell raised and raised again (answered by the guided search each time).
  for (int k = 0; k < 3; ++k) {
    d.update({{at({5, 5}), static_cast<std::uint8_t>(100 + k)}}, start);
    CHECK(d.last_repair_guided());
  }
  // A wall across the middle arrives with the goal blocked: refused.
  std::vector<CellChange> changes;
  for (int y = 0; y < 18; ++y) changes.push_back({at({15, y}), cost::kLethal});
  changes.push_back({at(goal), cost::kLethal});
  CHECK_THROWS_AS(d.update(changes, start), GoalOccupied);
  // The goal clears (back to what the field has) and a cost drops below the
  // field's: the field gets that one; the wall and the raised cell, dearer
  // than the field has them, stay deferred, and the guided search answers.
  const Costmap before = m;
  const GridPath p = d.update({{at(goal), 0}, {at({20, 3}), 0}}, start);
  for (int y = 0; y < 18; ++y) m.at({15, y}) = cost::kLethal;
  m.at({5, 5}) = 102;
  m.at({20, 3}) = 0;
  CHECK(d.last_repair_guided());
  Costmap field_expected = before;
  field_expected.at({20, 3}) = 0;
  CHECK(d.field_costs().cells == field_expected.cells);
  CHECK(d.costs().cells == m.cells);
  CHECK(p.cost == Approx(cost_to_goal(m, model, goal)[m.index(start)]).epsilon(1e-12));
}

TEST_CASE("D* Lite's field margin settles the paths within it, and refuses a bad margin") {
  Costmap m(80, 60, 0.05);
  for (int y = 10; y < 50; ++y) m.at({40, y}) = cost::kLethal;
  const CostModel model;
  const Cell start{10, 30}, goal{70, 30};
  DStarLite plain(model), wide(model);
  wide.set_field_margin(0.2);
  const GridPath a = plain.plan(m, start, goal), b = wide.plan(m, start, goal);
  CHECK(a.cost == b.cost);
  CHECK(wide.stats().expanded > plain.stats().expanded);
  // Every vertex on a path at most 20 % dearer than the optimum (by the
  // heuristic) holds its exact cost-to-goal.
  const auto ref = cost_to_goal(m, model, goal);
  // Every free cell costs the same here, so the cost to the start is also the cost from it.
  const auto from_start = cost_to_goal(m, model, start);
  std::size_t inside = 0;
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x) {
      const std::size_t i = m.index({x, y});
      if (ref[i] == INFINITY || from_start[i] + ref[i] >= 1.2 * a.cost * 0.999) continue;
      ++inside;
      CHECK(wide.potential({x, y}) == Approx(ref[i]).epsilon(1e-12));
    }
  CHECK(inside > 0);
  CHECK_THROWS_WITH(wide.set_field_margin(-0.1), Catch::Contains("field_margin") && Catch::Contains("-0.1"));
}

TEST_CASE("D* Lite refuses a cost model it cannot represent exactly, naming the values") {
  CostModel model;
  model.neutral_cost = 50.0;
  model.cost_factor = 0.8;
  CHECK_NOTHROW(DStarLite(model));
  model.cost_factor = 0.123;  // a multiple of 1/1000
  CHECK_NOTHROW(DStarLite(model));
  model.cost_factor = M_PI;
  CHECK_THROWS_WITH(DStarLite(model), Catch::Contains("cost_factor") && Catch::Contains("3.14"));
  model.cost_factor = 0.8;
  model.neutral_cost = 1e6;  // 1e6 + 0.8·253 units per step leaves too little range
  CHECK_THROWS_WITH(DStarLite(model), Catch::Contains("too large"));
}

TEST_CASE("D* Lite keeps nothing of a search that failed: the next plan is a fresh planner's") {
  Costmap m(100, 100, 0.05);
  for (int y = 0; y < 99; ++y) m.at({50, y}) = cost::kLethal;  // a wall with a gap at the top
  const CostModel model;
  const Cell start{0, 0}, goal{99, 0};
  for (const double margin : {0.0, 0.003}) {
    DStarLite fresh(model);
    fresh.set_field_margin(margin);
    const GridPath want = fresh.plan(m, start, goal);
    const SearchStats want_stats = fresh.stats();
    DStarLite d(model);
    d.set_field_margin(margin);
    INFO("field margin " << margin);
    // Out of expansions half-way through the first search: no field to repair.
    CHECK_THROWS_AS(d.plan(m, start, goal, {want_stats.expanded / 2, 0.0}), Timeout);
    CHECK_FALSE(d.has_plan());
    CHECK_THROWS_AS(d.update({}, start), NoPath);
    // A guided repair out of expansions, then one with no path.
    d.plan(m, {96, 0}, goal);
    std::vector<CellChange> wall;
    for (int y = 0; y < 99; ++y) wall.push_back({static_cast<std::uint32_t>(m.index({98, y})), cost::kLethal});
    CHECK_THROWS_AS(d.update(wall, {96, 0}, {5, 0.0}), Timeout);
    std::vector<CellChange> box;
    for (const Cell c : {Cell{95, 0}, Cell{97, 0}, Cell{95, 1}, Cell{96, 1}, Cell{97, 1}})
      box.push_back({static_cast<std::uint32_t>(m.index(c)), cost::kLethal});
    CHECK_THROWS_AS(d.update(box, {96, 0}, {5, 0.0}), NoPath);
    // Limits are per call: the next plan has none, and is the fresh one's.
    const GridPath got = d.plan(m, start, goal);
    CHECK(got.cells == want.cells);
    CHECK(got.cost == want.cost);
    CHECK(d.stats().expanded == want_stats.expanded);
    CHECK(d.stats().updated == want_stats.updated);
  }
}
