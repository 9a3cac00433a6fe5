// Every planner against the Moving AI optimal lengths (every 50th scenario of
// each map). On a binary map the model's cost is neutral_cost × the octile length.
#include <catch2/catch.hpp>

#include <cmath>

#include "alphanav/map_io/map_io.hpp"
#include "alphanav/planner_core/astar.hpp"
#include "alphanav/planner_core/dstar_lite.hpp"
#include "shared_data.hpp"

using namespace alphanav::planner_core;
namespace io = alphanav::map_io;

TEST_CASE("planners match Moving AI optimal lengths") {
  const char* maps[] = {"dao/arena2.map",     "maze/maze512-1-0.map",    "random/random512-10-0.map",
                        "room/8room_000.map", "street/Berlin_0_512.map", "street/Berlin_0_1024.map"};
  for (const char* rel : maps) {
    DYNAMIC_SECTION(rel) {
      REQUIRE_SHARED(std::string("benchmarks/movingai/") + rel);
      const std::string path = shared_path(std::string("benchmarks/movingai/") + rel);
      const Costmap map = io::load_movingai_map(path);
      const auto scen = io::load_movingai_scen(path + ".scen");
      REQUIRE(!scen.empty());
      AStarPlanner astar;
      AStarPlanner dijkstra({}, false);
      DStarLite dstar;
      const std::size_t every = std::string(rel).find("1024") != std::string::npos ? 150 : 50;
      int checked = 0;
      for (std::size_t i = 0; i < scen.size(); i += every) {
        const auto& s = scen[i];
        const double tol = 1e-5 * std::max(1.0, s.optimal);
        if (s.start == s.goal) continue;
        const GridPath a = astar.plan(map, s.start, s.goal);
        INFO("scenario " << i << " optimal " << s.optimal);
        CHECK(std::abs(a.cost / 50.0 - s.optimal) <= tol);
        CHECK(std::abs(a.length_cells() - s.optimal) <= tol);
        CHECK(path_cost(map, {}, a.cells) == Approx(a.cost).epsilon(1e-12));
        const GridPath d = dstar.plan(map, s.start, s.goal);
        CHECK(std::abs(d.cost / 50.0 - s.optimal) <= tol);
        CHECK(path_cost(map, {}, d.cells) == Approx(d.cost).epsilon(1e-12));
        CHECK(d.cells.front() == s.start);
        CHECK(d.cells.back() == s.goal);
        if (i % (every * 4) == 0) {
          const GridPath k = dijkstra.plan(map, s.start, s.goal);
          CHECK(std::abs(k.cost / 50.0 - s.optimal) <= tol);
        }
        ++checked;
      }
      CHECK(checked > 5);
    }
  }
}
