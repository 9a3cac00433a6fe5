// Snapshot windows: where a costmap's producer says a snapshot may differ,
// and the policy's diff restricted to them.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

#include "alphanav/planner_core/replanning_policy.hpp"
#include "alphanav/planner_core/snapshot_history.hpp"

using namespace alphanav::planner_core;

TEST_CASE("differing_box is the bounding box of the cells that differ") {
  std::mt19937 rng(5);
  for (const auto& [w, h] : {std::pair{1, 1}, std::pair{37, 23}, std::pair{300, 7}}) {
    for (int round = 0; round < 20; ++round) {
      Costmap a(w, h, 0.05), b(w, h, 0.05);
      std::uniform_int_distribution<int> px(0, w - 1), py(0, h - 1), n(0, 4);
      CellBox expected;
      for (int k = n(rng); k > 0; --k) {
        const Cell c{px(rng), py(rng)};
        b.at(c) = 99;
        expected = box_union(expected, {c.x, c.y, c.x, c.y});
      }
      const CellBox got = differing_box(a, b);
      INFO(w << "x" << h << " round " << round);
      REQUIRE(got.empty() == expected.empty());
      if (!expected.empty()) {
        CHECK(got.x0 == expected.x0);
        CHECK(got.y0 == expected.y0);
        CHECK(got.x1 == expected.x1);
        CHECK(got.y1 == expected.y1);
      }
    }
  }
  CHECK_THROWS_WITH(differing_box(Costmap(3, 4, 0.05), Costmap(4, 3, 0.05)),
                    Catch::Contains("3x4") && Catch::Contains("4x3"));
}

TEST_CASE("a snapshot history unions the windows after a base it still keeps") {
  SnapshotHistory h(3);
  CHECK_THROWS_WITH(h.since(1), Catch::Contains("no snapshot added yet"));
  h.add(1, {});
  h.add(2, {5, 5, 6, 6});
  h.add(4, {1, 8, 2, 9});
  REQUIRE(h.newest() == 4u);
  const auto c = h.since(1);
  CHECK(c.revision == 4);
  CHECK(c.base_revision == 1);
  CHECK((c.window.x0 == 1 && c.window.y0 == 5 && c.window.x1 == 6 && c.window.y1 == 9));
  CHECK(h.since(4).window.empty());
  CHECK(h.since(4).base_revision == 4);
  // A base never added, or none at all: only the newest revision is said.
  for (const auto base : {std::optional<std::uint64_t>(3), std::optional<std::uint64_t>()}) {
    const auto only = h.since(base);
    CHECK(only.revision == 4);
    CHECK(only.base_revision == 4);
  }
  CHECK(h.knows(1));
  h.add(5, {});
  CHECK_FALSE(h.knows(1));  // dropped: capacity 3
  CHECK(h.since(1).base_revision == 5);
  CHECK(h.since(2).base_revision == 2);
  CHECK_THROWS_WITH(h.add(5, {}), Catch::Contains("revision 5 does not follow 5"));
}

// The windowed diff must decide exactly as the full one: the same reason,
// changed and fed cells, path cost and used costs, over random sequences of
// snapshots that change inside random windows (noise below the threshold,
// real changes, nothing), while the robot walks its path.
TEMPLATE_TEST_CASE_SIG("a diff inside the producer's windows decides as the full diff", "", ((Algorithm A), A),
                       Algorithm::kDStarLite, Algorithm::kAStar) {
  std::mt19937 rng(17);
  for (int seed = 0; seed < 25; ++seed) {
    // The catch-up of the whole map, of the fringe (its unfed noise read again), none.
    for (const double radius : {-1.0, 0.3, 0.0}) {
      const bool catch_up = radius != 0.0;
      PolicyConfig c;
      c.algorithm = A;
      c.diff_threshold = 6;
      c.catch_up_below_threshold = catch_up;
      c.catch_up_radius = radius;
      c.path_deviation_tolerance = 0.3;
      ReplanningPolicy windowed(c), full(c);
      const int w = 90, h = 70;
      Costmap m(w, h, 0.05);
      std::uniform_int_distribution<int> px(0, w - 1), py(0, h - 1), size(0, 12), kind(0, 9), noise(-6, 6);
      const Cell goal{w - 3, h - 3};
      Cell robot{2, 2};
      SnapshotHistory history;
      std::uint64_t revision = 1;
      history.add(revision, {});
      std::size_t windowed_reads = 0, full_reads = 0;
      for (int step = 0; step < 30; ++step) {
        if (step > 0 && kind(rng) > 1) {  // 1 in 5 snapshots repeats the last
          Costmap next = m;
          const int x0 = px(rng), y0 = py(rng);
          const CellBox box{x0, y0, std::min(w - 1, x0 + size(rng)), std::min(h - 1, y0 + size(rng))};
          const int k = kind(rng);
          for (int y = box.y0; y <= box.y1; ++y)
            for (int x = box.x0; x <= box.x1; ++x) {
              if (Cell{x, y} == goal || Cell{x, y} == robot) continue;
              std::uint8_t& v = next.at({x, y});
              if (k < 5)
                v = static_cast<std::uint8_t>(std::clamp(int{v} + noise(rng), 0, 200));
              else if (k < 8)
                v = static_cast<std::uint8_t>(std::min(252, int{v} + 60));  // costs rise
              else
                v = 0;  // and fall
            }
          history.add(++revision, differing_box(m, next));
          m = std::move(next);
        }
        const auto change = history.since(windowed.exact_revision());
        const PolicyResult rw = windowed.request(m, robot, goal, 0.0, &change);
        const PolicyResult rf = full.request(m, robot, goal);
        INFO("seed " << seed << " step " << step << " catch-up radius " << radius);
        REQUIRE(rw.stats.reason == rf.stats.reason);
        CHECK(rw.stats.changed_cells == rf.stats.changed_cells);
        CHECK(rw.stats.fed_cells == rf.stats.fed_cells);
        CHECK(rw.path.cost == Approx(rf.path.cost).epsilon(1e-12));
        CHECK(windowed.used().cells == full.used().cells);
        windowed_reads += rw.stats.compared_cells;
        full_reads += rf.stats.compared_cells;
        if (rw.path.cells.size() > 3) robot = rw.path.cells[3];
        if (robot == goal) break;
      }
      // The point of the windows: most requests read only what changed
      // (with the whole map caught up: the fringe's leaves noise unfed, which
      // every later diff reads again until a change feeds it).
      CHECK(windowed_reads <= full_reads);
      if (radius < 0.0) CHECK(windowed_reads * 2 < full_reads);
    }
  }
}

TEST_CASE("a window relative to another snapshot than the used costs' is not trusted") {
  PolicyConfig c;
  c.algorithm = Algorithm::kDStarLite;
  ReplanningPolicy policy(c);
  Costmap m(50, 40, 0.05);
  const Cell goal{45, 35};
  SnapshotChange first{7, 7, {}};
  REQUIRE(policy.request(m, {1, 1}, goal, 0.0, &first).stats.reason == Reason::kInitial);
  CHECK(policy.exact_revision() == 7u);
  m.at({20, 20}) = cost::kLethal;
  // Claims: equal to revision 6 but for one far cell. The policy holds 7,
  // so it reads the whole map and finds the real change.
  SnapshotChange wrong_base{8, 6, {0, 0, 0, 0}};
  const auto r = policy.request(m, {1, 1}, goal, 0.0, &wrong_base);
  CHECK(r.stats.compared_cells == m.size());
  CHECK(r.stats.changed_cells == 1);
  CHECK(policy.exact_revision() == 8u);
  // Relative to 8 with an empty window: nothing read, the path reused.
  SnapshotChange same{9, 8, {}};
  const auto again = policy.request(m, {1, 1}, goal, 0.0, &same);
  CHECK(again.stats.reason == Reason::kReuse);
  CHECK(again.stats.compared_cells == 0);
  CHECK(policy.exact_revision() == 9u);
  // Without a change hint: the whole map, and the revision it held stays.
  CHECK(policy.request(m, {1, 1}, goal).stats.compared_cells == m.size());
  CHECK(policy.exact_revision() == 9u);
}
