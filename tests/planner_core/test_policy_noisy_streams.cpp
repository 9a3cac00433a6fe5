// Randomised, the policy as a planner_server runs it: a stream of inflated
// costmap snapshots, each with fresh noise below the threshold (as a costmap
// built from depth has), obstacles that appear and vanish, the robot walking
// its path and now and then a new goal. Every answer must cost exactly what a
// from-scratch Dijkstra finds on the costs the policy used, be a legal path
// there, and those costs must stay within the threshold of the snapshot.
//
// ALPHANAV_PROPERTY_SEEDS sets the number of streams (default 100; 1000 by hand).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <string>

#include "alphanav/costmap_2d/inflation.hpp"
#include "alphanav/planner_core/astar.hpp"
#include "alphanav/planner_core/replanning_policy.hpp"
#include "alphanav/planner_core/snapshot_history.hpp"

using namespace alphanav::planner_core;
using namespace alphanav::costmap_2d;

namespace {

struct Stream {
  std::mt19937 rng;
  int w, h;
  Costmap walls;  // the static world and the obstacles now present, uninflated
  Costmap clean;  // walls inflated
  Inflator inflator;

  Stream(std::uint32_t seed, int width, int height)
      : rng(seed), w(width), h(height), walls(width, height, 0.05), inflator(params(), 0.05) {
    std::uniform_int_distribution<int> xd(0, w - 1), yd(0, h - 1), len(3, 15);
    for (int k = 0; k < 6; ++k) {  // a few walls
      const int x = xd(rng), y = yd(rng), l = len(rng);
      const bool horizontal = rng() % 2 == 0;
      for (int i = 0; i < l; ++i) {
        const Cell c = horizontal ? Cell{std::min(w - 1, x + i), y} : Cell{x, std::min(h - 1, y + i)};
        walls.at(c) = cost::kLethal;
      }
    }
    inflator.inflate(walls, clean);
  }
  static InflationParams params() {
    InflationParams p;
    p.inscribed_radius = 0.1;
    p.inflation_radius = 0.35;
    p.cost_scaling_factor = 3.0;
    return p;
  }
  Cell free_cell(const CostModel& model) {
    const auto weights = model.weights();
    std::uniform_int_distribution<int> xd(0, w - 1), yd(0, h - 1);
    for (;;) {
      const Cell c{xd(rng), yd(rng)};
      if (weights[clean.at(c)] != INFINITY) return c;
    }
  }
  // An obstacle appears (a small box of lethal cells) or one vanishes.
  void change_world(Cell keep_free_a, Cell keep_free_b) {
    std::uniform_int_distribution<int> xd(0, w - 1), yd(0, h - 1), size(0, 3);
    const int x0 = xd(rng), y0 = yd(rng);
    const CellBox box{x0, y0, std::min(w - 1, x0 + size(rng)), std::min(h - 1, y0 + size(rng))};
    const bool appear = rng() % 3 != 0;
    for (int y = box.y0; y <= box.y1; ++y)
      for (int x = box.x0; x <= box.x1; ++x) walls.at({x, y}) = appear ? cost::kLethal : 0;
    // The robot and the goal stay out of obstacles (a sensor would not mark them).
    for (const Cell c : {keep_free_a, keep_free_b}) walls.at(c) = 0;
    inflator.inflate(walls, clean);
  }
  // Fresh noise on `percent` of the cells, never past `threshold`, never on
  // blocked cells (noise does not close or open a cell).
  Costmap noisy(int threshold, int percent) {
    Costmap out = clean;
    std::uniform_int_distribution<int> pick(0, 99), delta(-threshold, threshold);
    for (auto& c : out.cells)
      if (c < 240 && pick(rng) < percent) c = static_cast<std::uint8_t>(std::clamp(c + delta(rng), 0, 240));
    return out;
  }
};

}  // namespace

TEST_CASE("the D* Lite policy on noisy event streams answers as Dijkstra on the costs it used") {
  const char* env = std::getenv("ALPHANAV_PROPERTY_SEEDS");
  const std::uint32_t seeds = env ? static_cast<std::uint32_t>(std::stoul(env)) : 100;
  const CostModel model;
  std::size_t replans = 0, guided = 0, reuses = 0, unfed = 0;
  for (std::uint32_t seed = 1; seed <= seeds; ++seed) {
    Stream s(5000 + seed, 30 + static_cast<int>(seed % 5) * 8, 24 + static_cast<int>(seed % 3) * 10);
    PolicyConfig c;  // the defaults, as planner_server runs it
    c.diff_threshold = 5;
    c.catch_up_radius = seed % 4 == 0 ? -1.0 : 0.35;  // a quarter with the whole map caught up
    c.path_deviation_tolerance = 0.2;
    ReplanningPolicy policy(c);
    SnapshotHistory history;
    std::uint64_t revision = 0;
    Costmap published;
    Cell goal = s.free_cell(model);
    Cell robot = s.free_cell(model);
    INFO("seed " << seed << " catch-up radius " << c.catch_up_radius);
    for (int step = 0; step < 24; ++step) {
      INFO("step " << step);
      const int what = static_cast<int>(s.rng() % 10);
      if (step > 0 && what < 5) s.change_world(robot, goal);
      if (step > 0 && what == 9) goal = s.free_cell(model);
      const Costmap snapshot = s.noisy(c.diff_threshold, 2 + static_cast<int>(s.rng() % 4));
      const CellBox window = revision == 0 ? CellBox{} : differing_box(published, snapshot);
      history.add(++revision, window);
      published = snapshot;
      const SnapshotChange change = history.since(policy.exact_revision());
      const PolicyResult r = policy.request(snapshot, robot, goal, 0.0, &change);
      if (r.stats.reason == Reason::kError) {
        // Only when the snapshot itself has no path (an obstacle's inflation
        // reached the goal, or closed it off): the next request starts over.
        INFO(r.stats.error_message);
        CHECK(cost_to_goal(snapshot, model, goal)[snapshot.index(robot)] == INFINITY);
        CHECK(r.path.cells.empty());
        continue;
      }
      const Costmap& used = policy.used();
      // Within the threshold of the snapshot, cell by cell.
      std::size_t off = 0, differing = 0;
      for (std::size_t i = 0; i < used.size(); ++i) {
        const int d = std::abs(int{used.cells[i]} - int{snapshot.cells[i]});
        off += d > c.diff_threshold ? 1 : 0;
        differing += d != 0 ? 1 : 0;
      }
      CHECK(off == 0);
      unfed += differing;
      const double expected = cost_to_goal(used, model, goal)[used.index(robot)];
      REQUIRE(expected != INFINITY);
      CHECK(r.path.cost == Approx(expected).epsilon(1e-9));
      CHECK(path_cost(used, model, r.path.cells) == Approx(r.path.cost).epsilon(1e-9));
      CHECK(r.path.cells.front() == robot);
      CHECK(r.path.cells.back() == goal);
      replans += r.stats.reason == Reason::kReplan ? 1 : 0;
      guided += r.stats.guided ? 1 : 0;
      reuses += r.stats.reason == Reason::kReuse ? 1 : 0;
      // The robot walks a few cells along its path.
      robot = r.path.cells[std::min<std::size_t>(r.path.cells.size() - 1, 1 + s.rng() % 3)];
      if (robot == goal) goal = s.free_cell(model);
    }
  }
  // The streams exercised what they are for: repairs (most answered by the
  // guided search on a field given the lowered costs), reuses, and noise
  // the catch-up left unfed.
  CHECK(replans > seeds * 3);
  CHECK(guided > replans / 2);
  CHECK(reuses > seeds);
  CHECK(unfed > 0);
}
