// The shared "two obstacles dropped onto the path" events: our model, our
// inflation and the D* Lite repair must reproduce the optimal costs recorded
// with them (opt_cost_before / opt_cost_after) and the diff sizes.
#include <catch2/catch.hpp>

#include <cmath>

#include "alphanav/costmap_2d/inflation.hpp"
#include "alphanav/map_io/map_io.hpp"
#include "alphanav/map_io/scenarios.hpp"
#include "alphanav/planner_core/astar.hpp"
#include "alphanav/planner_core/replanning_policy.hpp"
#include "shared_data.hpp"

using namespace alphanav::planner_core;
using namespace alphanav::costmap_2d;
namespace io = alphanav::map_io;

namespace {
bool close(double got, double want) {
  return std::abs(got - want) <= std::max(0.051, 1e-5 * want);
}
}  // namespace

TEST_CASE("D* Lite reproduces the optimal costs of the shared replanning events") {
  for (const char* name : {"tb3_sandbox", "warehouse", "100by100_20"}) {
    DYNAMIC_SECTION(name) {
      REQUIRE_SHARED(std::string("benchmarks/nav2_maps/scenarios/") + name + "_events.tsv");
      const Costmap base =
          io::to_costmap(io::load_occupancy_map(shared_path(std::string("benchmarks/nav2_maps/") + name + ".yaml")));
      const auto events = io::load_replan_events(
          shared_path(std::string("benchmarks/nav2_maps/scenarios/") + name + "_events.tsv"), base.height);
      REQUIRE(events.size() >= 2);
      Inflator inflator({0.22, 0.7, 3.0}, base.resolution);
      const int pairs_to_check = std::string(name) == "tb3_sandbox" ? 20 : 6;
      int checked = 0;
      for (std::size_t i = 0; i + 1 < events.size() && checked < pairs_to_check; ++i) {
        if (events[i].ev != 1 || events[i + 1].ev != 2 || events[i + 1].id != events[i].id) continue;
        ++checked;
        INFO("pair " << events[i].id);
        Costmap source = base, costmap;
        inflator.inflate(source, costmap);
        PolicyConfig cfg;
        ReplanningPolicy policy(cfg);
        const Cell goal = events[i].goal;
        for (int k = 0; k < 2; ++k) {
          const io::ReplanEvent& e = events[i + static_cast<std::size_t>(k)];
          const Cell robot = e.robot;
          if (k == 0) {
            auto initial = policy.request(costmap, robot, goal);
            REQUIRE(initial.stats.reason == Reason::kInitial);
            CHECK(close(initial.path.cost, e.opt_cost_before));
          }
          const CellBox box = e.obstacle;
          for (int y = box.y0; y <= box.y1; ++y)
            for (int x = box.x0; x <= box.x1; ++x) source.at({x, y}) = cost::kLethal;
          const Costmap previous = costmap;
          inflator.reinflate(source, box, costmap);
          std::size_t changed = 0;
          for (std::size_t c = 0; c < costmap.size(); ++c) changed += costmap.cells[c] != previous.cells[c];
          CHECK(changed == e.changed_cells);
          auto r = policy.request(costmap, robot, goal);
          CHECK(r.stats.reason == Reason::kReplan);
          INFO(r.stats.error_message);
          CHECK(r.stats.changed_cells == e.changed_cells);
          CHECK(close(r.path.cost, e.opt_cost_after));
          CHECK(path_cost(costmap, {}, r.path.cells) == Approx(r.path.cost).epsilon(1e-9));
        }
      }
      CHECK(checked > 0);
    }
  }
}
